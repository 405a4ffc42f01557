#include "sample_result.h"
#include "widgets/plots/penalty_chart_widget.h"

#include <QTest>

#include <cmath>

using namespace dexplan;
using namespace dexplan::ui;

namespace {

int colourDistance(const QColor& a, const QColor& b)
{
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
}

/// How many pixels of an image are (nearly) a colour.
int countColour(const QImage& image, const QColor& colour)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += colourDistance(image.pixelColor(x, y), colour) < 10 ? 1 : 0;
    return n;
}

using Part = PenaltyChartWidget::Part;

} // namespace

class TestPenaltyChartWidget : public QObject {
    Q_OBJECT
private slots:
    void emptyChart();
    void candidateBars_data();
    void candidateBars();
    void viaPointBars_data();
    void viaPointBars();
    void rendersThePartColours_data();
    void rendersThePartColours();
};

void TestPenaltyChartWidget::emptyChart()
{
    PenaltyChartWidget chart;
    QCOMPARE(chart.categoryCount(), 0);
    const QImage image = chart.renderToImage(QSize(400, 300));
    QCOMPARE(image.size(), QSize(400, 300));
    // No bars: at most the legend's swatch.
    QVERIFY(countColour(image, PenaltyChartWidget::partColor(PenaltyChartWidget::PartQ)) < 100);
}

void TestPenaltyChartWidget::candidateBars_data()
{
    QTest::addColumn<int>("topN");
    QTest::addColumn<int>("bars");
    const int valid = test::kGridX * test::kGridY - 2;
    QTest::newRow("top 3") << 3 << 3;
    QTest::newRow("top 1") << 1 << 1;
    QTest::newRow("more than there are") << 100 << valid;
}

void TestPenaltyChartWidget::candidateBars()
{
    QFETCH(int, topN);
    QFETCH(int, bars);
    PenaltyChartWidget chart;
    auto result = test::makeSampleResult();
    // Put the best last, so that the chart must order by P itself.
    std::rotate(result->candidates.begin(), result->candidates.begin() + 1, result->candidates.end());
    chart.setResult(result);
    chart.showCandidates(topN);
    QCOMPARE(chart.mode(), PenaltyChartWidget::Mode::Candidates);
    QCOMPARE(chart.categoryCount(), bars);
    double previous = -1.0;
    for (int k = 0; k < bars; ++k) {
        const int c = chart.candidateOfCategory(k);
        QVERIFY(c >= 0);
        const CandidateResult& candidate = result->candidates[std::size_t(c)];
        QVERIFY(candidate.valid());
        QCOMPARE(chart.value(PenaltyChartWidget::PartQ, k), candidate.parts.q);
        QCOMPARE(chart.value(PenaltyChartWidget::PartA, k), candidate.parts.a);
        QCOMPARE(chart.value(PenaltyChartWidget::PartFc, k), candidate.parts.fc);
        QCOMPARE(chart.value(PenaltyChartWidget::PartTau, k), candidate.parts.tau);
        QVERIFY(candidate.penalty() >= previous);
        previous = candidate.penalty();
        QVERIFY(chart.categories().at(k).startsWith(QString::fromStdString(candidate.name)));
    }
    QCOMPARE(result->candidates[std::size_t(chart.candidateOfCategory(0))].startPose, test::kOptimumPose);
}

void TestPenaltyChartWidget::viaPointBars_data()
{
    QTest::addColumn<int>("candidate");
    QTest::addColumn<int>("bars");
    QTest::newRow("best") << 0 << 3;
    QTest::newRow("second") << 1 << 3;
    QTest::newRow("rejected: no details") << -3 << 0; // counted from the end
    QTest::newRow("none") << -100 << 0;
}

void TestPenaltyChartWidget::viaPointBars()
{
    QFETCH(int, candidate);
    QFETCH(int, bars);
    PenaltyChartWidget chart;
    auto result = test::makeSampleResult();
    chart.setResult(result);
    if (candidate < 0 && candidate > -100)
        candidate += int(result->candidates.size());
    chart.showViaPoints(candidate);
    QCOMPARE(chart.mode(), PenaltyChartWidget::Mode::ViaPoints);
    QCOMPARE(chart.categoryCount(), bars);
    for (int v = 0; v < bars; ++v) {
        const PenaltyParts& parts = result->candidates[std::size_t(candidate)].via[std::size_t(v)].parts;
        QCOMPARE(chart.value(PenaltyChartWidget::PartTau, v), parts.tau);
        QCOMPARE(chart.value(PenaltyChartWidget::PartFc, v), parts.fc);
        QCOMPARE(chart.categoryCount() > 0 ? chart.candidateOfCategory(v) : 0, -1);
    }
    chart.showCandidates(5);
    QCOMPARE(chart.categoryCount(), 5);
}

void TestPenaltyChartWidget::rendersThePartColours_data()
{
    QTest::addColumn<bool>("viaPoints");
    QTest::newRow("candidates") << false;
    QTest::newRow("via points") << true;
}

void TestPenaltyChartWidget::rendersThePartColours()
{
    QFETCH(bool, viaPoints);
    PenaltyChartWidget chart;
    chart.setResult(test::makeSampleResult());
    if (viaPoints)
        chart.showViaPoints(0);
    else
        chart.showCandidates(8);
    const QImage image = chart.renderToImage(QSize(640, 400));
    QCOMPARE(image.size(), QSize(640, 400));
    // Every part is a visible slice of the bars (the legend swatches alone are far smaller).
    for (int p = 0; p < PenaltyChartWidget::kPartCount; ++p) {
        const int n = countColour(image, PenaltyChartWidget::partColor(Part(p)));
        QVERIFY2(n > 400, qPrintable(QStringLiteral("part %1: %2 pixels").arg(p).arg(n)));
    }
}

QTEST_MAIN(TestPenaltyChartWidget)
#include "tst_penalty_chart_widget.moc"

#include "core/planning/result_io.h"
#include "sample_result.h"
#include "widgets/plots/heat_map_widget.h"
#include "widgets/plots/penalty_chart_widget.h"
#include "widgets/results/candidate_table_model.h"
#include "widgets/results/result_roles.h"
#include "widgets/results/result_text.h"
#include "widgets/results/results_panel.h"
#include "widgets/results/start_pose_table_model.h"
#include "widgets/results/via_point_table_model.h"

#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

using namespace dexplan;
using namespace dexplan::ui;

class TestResultsPanel : public QObject {
    Q_OBJECT
private slots:
    void emptyPanel();
    void showsTheResult();
    void summaryNamesCountsAndReasons_data();
    void summaryNamesCountsAndReasons();
    void planarHidesSpatialColumns();
    void selectingACandidateRow();
    void selectingAStartPoseSelectsItsBestGrasp_data();
    void selectingAStartPoseSelectsItsBestGrasp();
    void heatMapClickSelectsPose();
    void viaPointSelection();
    void validOnlyFilter();
    void exports_data();
    void exports();
};

void TestResultsPanel::emptyPanel()
{
    ResultsPanel panel;
    QVERIFY(panel.summaryText().contains(QStringLiteral("No result")));
    QCOMPARE(panel.startPoseView()->model()->rowCount(), 0);
    QTemporaryDir dir;
    QVERIFY(!panel.exportResultJson(dir.filePath(QStringLiteral("r.json"))).isEmpty());
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("r.json"))));
}

void TestResultsPanel::showsTheResult()
{
    ResultsPanel panel;
    auto result = test::makeSampleResult();
    panel.setResult(result);
    QCOMPARE(panel.startPoseView()->model()->rowCount(), int(result->poses.size()));
    QCOMPARE(panel.candidateView()->model()->rowCount(), int(result->candidates.size()));
    QCOMPARE(panel.viaPointView()->model()->rowCount(), 0);
    QCOMPARE(panel.heatMap()->result(), std::shared_ptr<const PlanResult>(result));
    QCOMPARE(panel.chart()->categoryCount(), 10);
    QCOMPARE(panel.currentTab(), ResultsPanel::Tab::HeatMap); // Problem 3 opens on the map
    panel.setResult(nullptr);
    QCOMPARE(panel.candidateView()->model()->rowCount(), 0);
}

void TestResultsPanel::summaryNamesCountsAndReasons_data()
{
    QTest::addColumn<QString>("expected");
    QTest::newRow("problem") << QStringLiteral("Problem 3");
    QTest::newRow("valid poses") << QStringLiteral("10 of 12 start poses valid");
    QTest::newRow("valid candidates") << QStringLiteral("10 of 13 reported candidates valid");
    QTest::newRow("palm collisions") << ResultText::rejection(Rejection::PalmCollision) + QStringLiteral(": 1");
    QTest::newRow("torque limit") << ResultText::rejection(Rejection::TorqueLimit) + QStringLiteral(": 1");
    QTest::newRow("best") << QStringLiteral("start pose #%1").arg(test::kOptimumPose);
    QTest::newRow("elapsed") << QLocale().toString(12.5, 'f', 1) + QStringLiteral(" s");
}

void TestResultsPanel::summaryNamesCountsAndReasons()
{
    QFETCH(QString, expected);
    ResultsPanel panel;
    panel.setResult(test::makeSampleResult());
    QVERIFY2(panel.summaryText().contains(expected), qPrintable(panel.summaryText()));
    QVERIFY(!panel.summaryText().contains(QStringLiteral("partial")));
    auto partial = test::makeSampleResult();
    partial->partial = true;
    for (int k = 5; k < int(partial->poses.size()); ++k)
        partial->poses[std::size_t(k)].evaluated = false;
    panel.setResult(partial);
    QVERIFY2(panel.summaryText().contains(QStringLiteral("partial: the run was stopped after 5 of 12 start poses")),
             qPrintable(panel.summaryText()));
}

void TestResultsPanel::planarHidesSpatialColumns()
{
    ResultsPanel panel;
    auto result = test::makeSampleResult();
    panel.setResult(result);
    QVERIFY(panel.startPoseView()->isColumnHidden(StartPoseTableModel::Z));
    QVERIFY(panel.startPoseView()->isColumnHidden(StartPoseTableModel::Roll));
    QVERIFY(!panel.startPoseView()->isColumnHidden(StartPoseTableModel::Yaw));
    result = test::makeSampleResult();
    result->planar = false;
    panel.setResult(result);
    QVERIFY(!panel.startPoseView()->isColumnHidden(StartPoseTableModel::Z));
}

void TestResultsPanel::selectingACandidateRow()
{
    ResultsPanel panel;
    auto result = test::makeSampleResult();
    panel.setResult(result);
    QSignalSpy candidates(&panel, &ResultsPanel::candidateSelected);
    QSignalSpy poses(&panel, &ResultsPanel::startPoseSelected);
    // Row 1 of the view, sorted by rank: candidate 1.
    QTableView* view = panel.candidateView();
    view->setCurrentIndex(view->model()->index(1, 0));
    QCOMPARE(candidates.count(), 1);
    QCOMPARE(candidates.at(0).at(0).toInt(), 1);
    QCOMPARE(poses.count(), 1);
    QCOMPARE(poses.at(0).at(0).toInt(), result->candidates[1].startPose);
    QCOMPARE(panel.selectedCandidate(), 1);
    QCOMPARE(panel.viaPointView()->model()->rowCount(), 3);
    // Choosing it again says nothing new.
    panel.selectCandidate(1);
    QCOMPARE(candidates.count(), 1);
}

void TestResultsPanel::selectingAStartPoseSelectsItsBestGrasp_data()
{
    QTest::addColumn<int>("pose");
    QTest::addColumn<bool>("hasBest");
    QTest::newRow("optimum") << test::kOptimumPose << true;
    QTest::newRow("ordinary") << test::poseIndex(1, 2) << true;
    QTest::newRow("no valid grasp") << test::poseIndex(0, 0) << false;
}

void TestResultsPanel::selectingAStartPoseSelectsItsBestGrasp()
{
    QFETCH(int, pose);
    QFETCH(bool, hasBest);
    ResultsPanel panel;
    auto result = test::makeSampleResult();
    panel.setResult(result);
    QSignalSpy poses(&panel, &ResultsPanel::startPoseSelected);
    QSignalSpy candidates(&panel, &ResultsPanel::candidateSelected);
    panel.selectStartPose(pose);
    QCOMPARE(poses.count(), 1);
    QCOMPARE(poses.at(0).at(0).toInt(), pose);
    QCOMPARE(panel.selectedStartPose(), pose);
    QCOMPARE(panel.startPoseView()->currentIndex().data(PoseIndexRole).toInt(), pose);
    if (hasBest) {
        QCOMPARE(candidates.count(), 1);
        QCOMPARE(candidates.at(0).at(0).toInt(), result->poses[std::size_t(pose)].bestCandidate);
        QCOMPARE(panel.candidateView()->currentIndex().data(CandidateIndexRole).toInt(),
                 result->poses[std::size_t(pose)].bestCandidate);
    } else {
        QCOMPARE(candidates.count(), 0);
    }
    panel.selectStartPose(-5); // ignored
    QCOMPARE(poses.count(), 1);
}

void TestResultsPanel::heatMapClickSelectsPose()
{
    ResultsPanel panel;
    panel.setResult(test::makeSampleResult());
    QSignalSpy poses(&panel, &ResultsPanel::startPoseSelected);
    emit panel.heatMap()->poseClicked(test::poseIndex(2, 2));
    QCOMPARE(poses.count(), 1);
    QCOMPARE(poses.at(0).at(0).toInt(), test::poseIndex(2, 2));
}

void TestResultsPanel::viaPointSelection()
{
    ResultsPanel panel;
    panel.setResult(test::makeSampleResult());
    QSignalSpy via(&panel, &ResultsPanel::viaPointSelected);
    panel.selectCandidate(2);
    panel.selectViaPoint(1);
    QCOMPARE(via.count(), 1);
    QCOMPARE(via.at(0).at(0).toInt(), 2);
    QCOMPARE(via.at(0).at(1).toInt(), 1);
    panel.selectViaPoint(7); // there are three
    QCOMPARE(via.count(), 1);
    // From the chart, in via point mode.
    panel.chart()->showViaPoints(2);
    emit panel.chart()->viaPointClicked(2, 2);
    QCOMPARE(via.count(), 2);
    QCOMPARE(via.at(1).at(1).toInt(), 2);
}

void TestResultsPanel::validOnlyFilter()
{
    ResultsPanel panel;
    panel.setResult(test::makeSampleResult());
    panel.setValidCandidatesOnly(true);
    QCOMPARE(panel.candidateView()->model()->rowCount(), 10);
    panel.setValidCandidatesOnly(false);
    QCOMPARE(panel.candidateView()->model()->rowCount(), 13);
}

void TestResultsPanel::exports_data()
{
    QTest::addColumn<QString>("kind");
    QTest::newRow("result JSON") << QStringLiteral("json");
    QTest::newRow("start poses CSV") << QStringLiteral("csv");
    QTest::newRow("heat map PNG") << QStringLiteral("heatmap");
    QTest::newRow("chart PNG") << QStringLiteral("chart");
}

void TestResultsPanel::exports()
{
    QFETCH(QString, kind);
    ResultsPanel panel;
    auto result = test::makeSampleResult();
    panel.setResult(result);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("out.") + kind);
    QString error;
    if (kind == QLatin1String("json"))
        error = panel.exportResultJson(path);
    else if (kind == QLatin1String("csv"))
        error = panel.exportStartPosesCsv(path);
    else if (kind == QLatin1String("heatmap"))
        error = panel.exportHeatMapPng(path, QSize(500, 400));
    else
        error = panel.exportChartPng(path, QSize(500, 400));
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    if (kind == QLatin1String("json")) {
        QCOMPARE(bytes, QByteArray::fromStdString(resultToJson(*result)));
    } else if (kind == QLatin1String("csv")) {
        QCOMPARE(bytes, QByteArray::fromStdString(startPosesToCsv(*result)));
    } else {
        const QImage image = QImage::fromData(bytes, "PNG");
        QCOMPARE(image.size(), QSize(500, 400));
    }
    // A folder that does not exist gives a message naming the file, and no crash.
    const QString bad = dir.filePath(QStringLiteral("missing/folder/out.") + kind);
    const QString message = kind == QLatin1String("json") ? panel.exportResultJson(bad)
                            : kind == QLatin1String("csv") ? panel.exportStartPosesCsv(bad)
                            : kind == QLatin1String("heatmap") ? panel.exportHeatMapPng(bad)
                                                                : panel.exportChartPng(bad);
    QVERIFY(message.contains(QStringLiteral("out.") + kind));
}

QTEST_MAIN(TestResultsPanel)
#include "tst_results_panel.moc"

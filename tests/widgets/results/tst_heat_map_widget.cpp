#include "sample_result.h"
#include "widgets/plots/heat_map_widget.h"

#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace dexplan;
using namespace dexplan::ui;

namespace {

/// A spatial result: 2 × 2 × 2 positions and two orientations (yaw 0 and 90°).
std::shared_ptr<PlanResult> makeSpatialResult()
{
    auto r = std::make_shared<PlanResult>();
    r->problem = 2;
    r->planar = false;
    r->fingers = {"thumb", "index", "middle"};
    for (int ix = 0; ix < 2; ++ix)
        for (int iy = 0; iy < 2; ++iy)
            for (int iz = 0; iz < 2; ++iz)
                for (int io = 0; io < 2; ++io) {
                    StartPoseResult p;
                    p.position = Vec3(0.02 + 0.005 * ix, 0.04 + 0.005 * iy, 0.17 + 0.005 * iz);
                    p.rpy = Vec3(0, 0, io * std::numbers::pi / 2);
                    // Orientation 1 is better everywhere but at (1, 1, 1), where it has no valid grasp.
                    p.bestPenalty = 1.0 + ix + 2 * iy + 4 * iz + (io == 1 ? -0.5 : 0.0);
                    if (ix == 1 && iy == 1 && iz == 1 && io == 1)
                        p.bestPenalty = std::numeric_limits<double>::infinity();
                    p.set = std::isfinite(p.bestPenalty) ? PoseSet::XFinal : PoseSet::XFeas;
                    p.evaluated = true;
                    r->poses.push_back(p);
                }
    return r;
}

int spatialPose(int ix, int iy, int iz, int io) { return ((ix * 2 + iy) * 2 + iz) * 2 + io; }

QColor pixel(const QImage& image, QPointF p)
{
    return image.pixelColor(int(p.x()), int(p.y()));
}

/// A point inside a cell away from its centre (where the optimum marker is drawn).
QPointF nearCorner(const QRectF& r)
{
    return r.topLeft() + QPointF(4, 4);
}

bool isGrey(const QColor& c)
{
    return c.red() == c.green() && c.green() == c.blue();
}

int colourDistance(const QColor& a, const QColor& b)
{
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
}

} // namespace

class TestHeatMapWidget : public QObject {
    Q_OBJECT
private slots:
    void colourMapEnds();
    void emptyResultRenders();
    void cellColoursFollowTheBar_data();
    void cellColoursFollowTheBar();
    void invalidCellsAreHatchedGrey();
    void colourBarRunsFromBestAtTheBottom();
    void cellsSitOnTheirPositions();
    void spatialSlicesAndOrientations_data();
    void spatialSlicesAndOrientations();
    void clickEmitsPose();
    void posesNotEvaluatedAreBlank();
};

void TestHeatMapWidget::colourMapEnds()
{
    QVERIFY(HeatMapWidget::colorAt(0.0) != HeatMapWidget::colorAt(1.0));
    QCOMPARE(HeatMapWidget::colorAt(-1.0), HeatMapWidget::colorAt(0.0));
    QCOMPARE(HeatMapWidget::colorAt(2.0), HeatMapWidget::colorAt(1.0));
    // Brightest is best: lightness falls along the bar.
    QVERIFY(HeatMapWidget::colorAt(0.0).lightness() > HeatMapWidget::colorAt(0.5).lightness());
    QVERIFY(HeatMapWidget::colorAt(0.5).lightness() > HeatMapWidget::colorAt(1.0).lightness());
}

void TestHeatMapWidget::emptyResultRenders()
{
    HeatMapWidget widget;
    const QImage image = widget.renderToImage(QSize(320, 240));
    QCOMPARE(image.size(), QSize(320, 240));
    // Nothing from the colour map is drawn without a result.
    const QColor best = HeatMapWidget::colorAt(0.0);
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            QVERIFY(colourDistance(image.pixelColor(x, y), best) > 30);
    QCOMPARE(widget.poseAt(QPointF(160, 120), QSize(320, 240)), -1);
}

void TestHeatMapWidget::cellColoursFollowTheBar_data()
{
    QTest::addColumn<QSize>("size");
    QTest::newRow("landscape") << QSize(640, 480);
    QTest::newRow("square") << QSize(420, 420);
    QTest::newRow("wide") << QSize(900, 300);
}

void TestHeatMapWidget::cellColoursFollowTheBar()
{
    QFETCH(QSize, size);
    HeatMapWidget widget;
    auto result = test::makeSampleResult();
    widget.setResult(result);
    QCOMPARE(widget.minPenalty(), test::kOptimumPenalty);
    QCOMPARE(widget.maxPenalty(), test::cellPenalty(3, 1));
    const QImage image = widget.renderToImage(size);
    QCOMPARE(image.size(), size);

    // The lowest P has the best colour, the highest the worst.
    const QRectF optimum = widget.cellRectForPose(test::kOptimumPose, size);
    QVERIFY(!optimum.isEmpty());
    QCOMPARE(pixel(image, nearCorner(optimum)), HeatMapWidget::colorAt(0.0));
    const QRectF worst = widget.cellRectForPose(test::poseIndex(3, 1), size);
    QCOMPARE(pixel(image, nearCorner(worst)), HeatMapWidget::colorAt(1.0));
    // Every valid cell has its own value's colour.
    for (int ix = 0; ix < test::kGridX; ++ix) {
        for (int iy = 0; iy < test::kGridY; ++iy) {
            const double p = test::cellPenalty(ix, iy);
            if (!std::isfinite(p))
                continue;
            const QRectF r = widget.cellRectForPose(test::poseIndex(ix, iy), size);
            QCOMPARE(pixel(image, nearCorner(r)), widget.colorForPenalty(p));
            QCOMPARE(pixel(image, r.bottomRight() - QPointF(4, 4)), widget.colorForPenalty(p));
        }
    }
}

void TestHeatMapWidget::invalidCellsAreHatchedGrey()
{
    HeatMapWidget widget;
    widget.setResult(test::makeSampleResult());
    const QSize size(640, 480);
    const QImage image = widget.renderToImage(size);
    const QRectF r = widget.cellRectForPose(test::poseIndex(0, 0), size);
    QVERIFY(!r.isEmpty());
    QSet<QRgb> seen;
    for (int y = int(r.top()) + 2; y < int(r.bottom()) - 2; ++y) {
        for (int x = int(r.left()) + 2; x < int(r.right()) - 2; ++x) {
            const QColor c = image.pixelColor(x, y);
            QVERIFY2(isGrey(c), qPrintable(c.name()));
            seen.insert(c.rgb());
        }
    }
    QVERIFY(seen.size() >= 2); // the fill and the hatch lines
}

void TestHeatMapWidget::colourBarRunsFromBestAtTheBottom()
{
    HeatMapWidget widget;
    widget.setResult(test::makeSampleResult());
    const QSize size(640, 480);
    const QImage image = widget.renderToImage(size);
    const QRectF bar = widget.colorBarRect(size);
    QVERIFY(bar.height() > 50);
    const double x = bar.center().x();
    QVERIFY(colourDistance(pixel(image, QPointF(x, bar.bottom() - 2)), HeatMapWidget::colorAt(0.0)) < 12);
    QVERIFY(colourDistance(pixel(image, QPointF(x, bar.top() + 1)), HeatMapWidget::colorAt(1.0)) < 12);
    const QColor middle = pixel(image, QPointF(x, bar.center().y()));
    QVERIFY(colourDistance(middle, HeatMapWidget::colorAt(0.5)) < 12);
}

void TestHeatMapWidget::cellsSitOnTheirPositions()
{
    HeatMapWidget widget;
    widget.setResult(test::makeSampleResult());
    const QSize size(640, 480);
    // x grows to the right, y grows upwards.
    const QRectF a = widget.cellRectForPose(test::poseIndex(0, 0), size);
    const QRectF b = widget.cellRectForPose(test::poseIndex(1, 0), size);
    const QRectF c = widget.cellRectForPose(test::poseIndex(0, 1), size);
    QVERIFY(b.center().x() > a.center().x());
    QCOMPARE(b.center().y(), a.center().y());
    QVERIFY(c.center().y() < a.center().y());
    // Equal metres are equal pixels: steps 0.25 m in x and 0.5 m in y.
    QVERIFY(std::abs(c.height() - 2 * a.width()) <= 2.0);
    for (int k = 0; k < test::kGridX * test::kGridY; ++k)
        QCOMPARE(widget.poseAt(widget.cellRectForPose(k, size).center(), size), k);
}

void TestHeatMapWidget::spatialSlicesAndOrientations_data()
{
    QTest::addColumn<int>("horizontal");
    QTest::addColumn<int>("vertical");
    QTest::addColumn<int>("slice");
    QTest::addColumn<int>("orientation");
    QTest::addColumn<int>("pose");        // the pose whose cell to look at
    QTest::addColumn<int>("shownPose");   // the pose that cell shows, -1 if not in view
    QTest::newRow("x-y, z low, best: orientation 1 wins") << 0 << 1 << 0 << -1 << spatialPose(0, 0, 0, 0) << spatialPose(0, 0, 0, 1);
    QTest::newRow("x-y, z high, best: the invalid orientation loses")
        << 0 << 1 << 1 << -1 << spatialPose(1, 1, 1, 1) << spatialPose(1, 1, 1, 0);
    QTest::newRow("x-y, z high, orientation 1 only: invalid")
        << 0 << 1 << 1 << 1 << spatialPose(1, 1, 1, 1) << spatialPose(1, 1, 1, 1);
    QTest::newRow("x-y, orientation 0 only") << 0 << 1 << 0 << 0 << spatialPose(1, 0, 0, 0) << spatialPose(1, 0, 0, 0);
    QTest::newRow("x-y, other slice: not in view") << 0 << 1 << 1 << -1 << spatialPose(0, 0, 0, 1) << -1;
    QTest::newRow("y-z, x high") << 1 << 2 << 1 << -1 << spatialPose(1, 0, 1, 0) << spatialPose(1, 0, 1, 1);
}

void TestHeatMapWidget::spatialSlicesAndOrientations()
{
    QFETCH(int, horizontal);
    QFETCH(int, vertical);
    QFETCH(int, slice);
    QFETCH(int, orientation);
    QFETCH(int, pose);
    QFETCH(int, shownPose);
    HeatMapWidget widget;
    auto result = makeSpatialResult();
    widget.setResult(result);
    QCOMPARE(widget.orientationCount(), 2);
    widget.setAxes(horizontal, vertical);
    QCOMPARE(widget.sliceCount(), 2);
    widget.setSlice(slice);
    widget.setOrientation(orientation);
    const QSize size(600, 450);
    const QRectF r = widget.cellRectForPose(pose, size);
    if (shownPose < 0) {
        QVERIFY(r.isEmpty() || widget.poseAt(r.center(), size) != pose);
        return;
    }
    QVERIFY(!r.isEmpty());
    QCOMPARE(widget.poseAt(r.center(), size), shownPose);
    const QImage image = widget.renderToImage(size);
    const double p = result->poses[std::size_t(shownPose)].bestPenalty;
    if (std::isfinite(p))
        QCOMPARE(pixel(image, nearCorner(r)), widget.colorForPenalty(p));
    else
        QVERIFY(isGrey(pixel(image, nearCorner(r))));
}

void TestHeatMapWidget::clickEmitsPose()
{
    HeatMapWidget widget;
    widget.setResult(test::makeSampleResult());
    widget.resize(640, 480);
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
    auto* canvas = widget.findChild<QWidget*>(QStringLiteral("heatMapCanvas"));
    QVERIFY(canvas);
    QSignalSpy spy(&widget, &HeatMapWidget::poseClicked);
    const int target = test::poseIndex(1, 2);
    const QRectF r = widget.cellRectForPose(target, canvas->size());
    QTest::mouseClick(canvas, Qt::LeftButton, {}, r.center().toPoint());
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).toInt(), target);
}

void TestHeatMapWidget::posesNotEvaluatedAreBlank()
{
    auto result = test::makeSampleResult();
    // A stopped run: the last column of x was never reached.
    for (int iy = 0; iy < test::kGridY; ++iy) {
        StartPoseResult& p = result->poses[std::size_t(test::poseIndex(3, iy))];
        p.evaluated = false;
        p.bestPenalty = std::numeric_limits<double>::infinity();
        p.set = PoseSet::X;
    }
    HeatMapWidget widget;
    widget.setResult(result);
    const QSize size(640, 480);
    const QImage image = widget.renderToImage(size);
    for (int iy = 0; iy < test::kGridY; ++iy) {
        const QRectF r = widget.cellRectForPose(test::poseIndex(3, iy), size);
        QVERIFY(!r.isEmpty()); // the grid still has its place
        QCOMPARE(widget.poseAt(r.center(), size), -1);
        QCOMPARE(pixel(image, nearCorner(r)), QColor(Qt::white));
    }
    // An evaluated pose without a valid grasp is still hatched.
    QVERIFY(isGrey(pixel(image, nearCorner(widget.cellRectForPose(test::poseIndex(0, 0), size)))));
    QVERIFY(pixel(image, nearCorner(widget.cellRectForPose(test::poseIndex(0, 0), size))) != QColor(Qt::white));
}

QTEST_MAIN(TestHeatMapWidget)
#include "tst_heat_map_widget.moc"

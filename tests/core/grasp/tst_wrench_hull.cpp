#include "core/grasp/wrench_hull.h"

#include "core/grasp/grasp_quality.h"

#include "brute_force_hull.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

using namespace dexplan;
using detail::HullOutcome;

class TestWrenchHull : public QObject {
    Q_OBJECT
private slots:
    void knownPolytopes_data();
    void knownPolytopes();
    void degenerateInput_data();
    void degenerateInput();
    void mergingPassWhenExactPassFails();
};

namespace {

std::vector<double> cube(double shiftX)
{
    std::vector<double> points;
    for (int i = 0; i < 8; ++i) {
        points.push_back((i & 1 ? 1.0 : -1.0) + shiftX);
        points.push_back(i & 2 ? 1.0 : -1.0);
        points.push_back(i & 4 ? 1.0 : -1.0);
    }
    return points;
}

} // namespace

void TestWrenchHull::knownPolytopes_data()
{
    QTest::addColumn<std::vector<double>>("points");
    QTest::addColumn<int>("dim");
    QTest::addColumn<double>("distance");
    // [−1, 1]³: every face at distance 1; its coplanar vertices need no merging to get that right.
    QTest::newRow("cube") << cube(0.0) << 3 << 1.0;
    // Shifted to [1, 3] × [−1, 1]²: the face x = 1 has the origin 1 outside.
    QTest::newRow("cube, origin outside") << cube(2.0) << 3 << -1.0;
    // The 6-d cross-polytope ±e_k: facets Σ ±x_k = 1, at distance 1/√6.
    std::vector<double> cross;
    for (int k = 0; k < 6; ++k) {
        for (double s : {1.0, -1.0}) {
            for (int j = 0; j < 6; ++j)
                cross.push_back(j == k ? s : 0.0);
        }
    }
    QTest::newRow("cross-polytope 6-d") << cross << 6 << 1 / std::sqrt(6.0);
}

void TestWrenchHull::knownPolytopes()
{
    QFETCH(std::vector<double>, points);
    QFETCH(int, dim);
    QFETCH(double, distance);
    const auto hull = detail::hullOriginDistance(points.data(), dim, static_cast<int>(points.size()) / dim, 1e-9);
    QCOMPARE(hull.outcome, HullOutcome::Built);
    QVERIFY(std::abs(hull.minDistance - distance) < 1e-12);
    QVERIFY(hull.facets > 0);
}

void TestWrenchHull::degenerateInput_data()
{
    QTest::addColumn<std::vector<double>>("points");
    QTest::addColumn<int>("dim");
    QTest::newRow("flat square") << std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0.5, 0.5, 0} << 3;
    QTest::newRow("too few") << std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0} << 3;
    QTest::newRow("one point repeated") << std::vector<double>(3 * 6, 0.25) << 3;
}

void TestWrenchHull::degenerateInput()
{
    // Qhull's errors (flat simplex, too few points) come back as Degenerate, silently.
    QFETCH(std::vector<double>, points);
    QFETCH(int, dim);
    const auto hull = detail::hullOriginDistance(points.data(), dim, static_cast<int>(points.size()) / dim, 1e-9);
    QCOMPARE(hull.outcome, HullOutcome::Degenerate);
    QCOMPARE(hull.minDistance, 0.0);
}

void TestWrenchHull::mergingPassWhenExactPassFails()
{
    // Four fingers 90° apart on an equator, μ 0.4, six edges: a symmetric wrench set on which
    // Qhull 2020.2 without merging meets a precision error (found by a search over μ), so the
    // merging pass must decide, and agree with the plain facet enumeration.
    std::vector<Contact> contacts;
    for (int i = 0; i < 4; ++i) {
        const double a = std::numbers::pi / 2 * i;
        const Vec3 p(std::cos(a), std::sin(a), 0);
        contacts.push_back({p, -p});
    }
    FrictionModel model;
    model.mu = 0.4;
    model.edges = 6;
    const Eigen::MatrixXd W = primitiveWrenches(contacts, model);
    const auto hull = detail::hullOriginDistance(W.data(), 6, static_cast<int>(W.cols()), 1e-9);
    QCOMPARE(hull.outcome, HullOutcome::Built);
    QVERIFY(hull.merged);
    const double expected = test::bruteForceSignedDistance(W);
    QVERIFY2(std::abs(hull.minDistance - expected) < 1e-9,
             qPrintable(QString("hull %1, brute force %2").arg(hull.minDistance, 0, 'g', 17).arg(expected, 0, 'g', 17)));
    const GraspQuality q = graspQuality(contacts, model);
    QCOMPARE(q.status, QualityStatus::ForceClosure);
    QCOMPARE(q.epsilon, hull.minDistance);
}

QTEST_APPLESS_MAIN(TestWrenchHull)
#include "tst_wrench_hull.moc"

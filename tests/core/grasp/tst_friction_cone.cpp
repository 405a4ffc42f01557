#include "core/grasp/contact.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace dexplan;

Q_DECLARE_METATYPE(Vec3)

class TestFrictionCone : public QObject {
    Q_OBJECT
private slots:
    void tangentAxisRule_data();
    void tangentAxisRule();
    void edgesOfNormalAlongX();
    void edgesLieOnTheCone_data();
    void edgesLieOnTheCone();
    void planarEdgesInOrder_data();
    void planarEdgesInOrder();
    void edgeCounts();
    void normalIsNormalised();
};

void TestFrictionCone::tangentAxisRule_data()
{
    // n, the axis a (0 = x, 1 = y, 2 = z) that the rule must pick, and t1 = unit(n × a),
    // t2 = n × t1 worked out by hand.
    QTest::addColumn<Vec3>("n");
    QTest::addColumn<Vec3>("t1");
    QTest::addColumn<Vec3>("t2");
    // n = x: y and z tie at 0, y comes first. t1 = x × y = z, t2 = x × z = −y.
    QTest::newRow("x, tie y-z") << Vec3(1, 0, 0) << Vec3(0, 0, 1) << Vec3(0, -1, 0);
    // n = y: x and z tie, x first. t1 = y × x = −z, t2 = y × −z = −x.
    QTest::newRow("y, tie x-z") << Vec3(0, 1, 0) << Vec3(0, 0, -1) << Vec3(-1, 0, 0);
    // n = z: x and y tie, x first. t1 = z × x = y, t2 = z × y = −x.
    QTest::newRow("z, tie x-y") << Vec3(0, 0, 1) << Vec3(0, 1, 0) << Vec3(-1, 0, 0);
    // All three tie: x. n × x = (0, 1, −1)/√3, t2 = (−2, 1, 1)/√6.
    const double s3 = std::sqrt(3.0);
    QTest::newRow("diagonal, tie x-y-z")
        << Vec3(1 / s3, 1 / s3, 1 / s3) << Vec3(0, 1, -1).normalized() << Vec3(-2, 1, 1).normalized();
    // Smallest |n·a| is x (0): t1 = n × x = (0, −0.8, −0.6), t2 = (−1, 0, 0).
    QTest::newRow("x smallest") << Vec3(0, 0.6, -0.8) << Vec3(0, -0.8, -0.6) << Vec3(-1, 0, 0);
    // Smallest is y (0): t1 = n × y = (0.6, 0, 0.8), t2 = (0, −1, 0).
    QTest::newRow("y smallest") << Vec3(0.8, 0, -0.6) << Vec3(0.6, 0, 0.8) << Vec3(0, -1, 0);
    // Smallest is z (0.36 < 0.48 < 0.8): n × z = (ny, −nx, 0) = (−0.8, −0.48, 0), t2 = n × t1.
    QTest::newRow("z smallest")
        << Vec3(0.48, -0.8, 0.36) << Vec3(-0.8, -0.48, 0).normalized()
        << Vec3(0.48, -0.8, 0.36).cross(Vec3(-0.8, -0.48, 0).normalized());
}

void TestFrictionCone::tangentAxisRule()
{
    QFETCH(Vec3, n);
    QFETCH(Vec3, t1);
    QFETCH(Vec3, t2);
    FrictionModel model;
    model.mu = 0.3;
    model.edges = 8;
    const auto edges = frictionConeEdges(n, model);
    QCOMPARE(edges.size(), std::size_t(8));
    for (int l = 0; l < 8; ++l) {
        const double phi = 2 * std::numbers::pi * l / 8;
        const Vec3 expected = (n + model.mu * (std::cos(phi) * t1 + std::sin(phi) * t2)).normalized();
        QVERIFY2((edges[static_cast<std::size_t>(l)] - expected).norm() < 1e-15,
                 qPrintable(QString("edge %1").arg(l)));
    }
}

void TestFrictionCone::edgesOfNormalAlongX()
{
    // Written out: t1 = z, t2 = −y, so edge 0 = unit(x + μz), edge 2 (φ = π/2) = unit(x − μy),
    // edge 4 (φ = π) = unit(x − μz), edge 6 (φ = 3π/2) = unit(x + μy).
    FrictionModel model;
    model.mu = 0.5;
    const auto edges = frictionConeEdges(Vec3::UnitX(), model);
    const double k = 1 / std::sqrt(1.25);
    QVERIFY((edges[0] - Vec3(k, 0, 0.5 * k)).norm() < 1e-15);
    QVERIFY((edges[2] - Vec3(k, -0.5 * k, 0)).norm() < 1e-15);
    QVERIFY((edges[4] - Vec3(k, 0, -0.5 * k)).norm() < 1e-15);
    QVERIFY((edges[6] - Vec3(k, 0.5 * k, 0)).norm() < 1e-15);
}

void TestFrictionCone::edgesLieOnTheCone_data()
{
    QTest::addColumn<Vec3>("n");
    QTest::addColumn<double>("mu");
    QTest::addColumn<int>("edges");
    QTest::newRow("μ 0.5, s 8") << Vec3(0.2, -0.9, 0.3).normalized() << 0.5 << 8;
    QTest::newRow("μ 1.2, s 5") << Vec3(-1, 2, 2).normalized() << 1.2 << 5;
    QTest::newRow("μ 0.1, s 16") << Vec3(0, 0, -1) << 0.1 << 16;
}

void TestFrictionCone::edgesLieOnTheCone()
{
    QFETCH(Vec3, n);
    QFETCH(double, mu);
    QFETCH(int, edges);
    FrictionModel model;
    model.mu = mu;
    model.edges = edges;
    const auto e = frictionConeEdges(n, model);
    QCOMPARE(static_cast<int>(e.size()), edges);
    const double halfAngle = std::atan(mu);
    for (std::size_t l = 0; l < e.size(); ++l) {
        QVERIFY(std::abs(e[l].norm() - 1) < 1e-15);
        QVERIFY(std::abs(std::acos(std::clamp(e[l].dot(n), -1.0, 1.0)) - halfAngle) < 1e-9);
        // Consecutive edges are 2π/s apart around n.
        const Vec3 a = e[l] - e[l].dot(n) * n;
        const Vec3 b = e[(l + 1) % e.size()] - e[(l + 1) % e.size()].dot(n) * n;
        const double turn = std::atan2(n.dot(a.cross(b)), a.dot(b));
        QVERIFY(std::abs(turn - 2 * std::numbers::pi / edges) < 1e-9);
    }
}

void TestFrictionCone::planarEdgesInOrder_data()
{
    QTest::addColumn<Vec3>("n");
    QTest::addColumn<Vec3>("plus");
    QTest::addColumn<Vec3>("minus");
    // t = ẑ × n: for n = x it is y, for n = y it is −x, for n = −x it is −y.
    QTest::newRow("+x") << Vec3(1, 0, 0) << Vec3(1, 0.4, 0).normalized() << Vec3(1, -0.4, 0).normalized();
    QTest::newRow("+y") << Vec3(0, 1, 0) << Vec3(-0.4, 1, 0).normalized() << Vec3(0.4, 1, 0).normalized();
    QTest::newRow("-x") << Vec3(-1, 0, 0) << Vec3(-1, -0.4, 0).normalized() << Vec3(-1, 0.4, 0).normalized();
}

void TestFrictionCone::planarEdgesInOrder()
{
    QFETCH(Vec3, n);
    QFETCH(Vec3, plus);
    QFETCH(Vec3, minus);
    FrictionModel model;
    model.mu = 0.4;
    model.edges = 8; // ignored in the plane
    model.planar = true;
    const auto edges = frictionConeEdges(n, model);
    QCOMPARE(edges.size(), std::size_t(2));
    QVERIFY((edges[0] - plus).norm() < 1e-15);
    QVERIFY((edges[1] - minus).norm() < 1e-15);
}

void TestFrictionCone::edgeCounts()
{
    FrictionModel model;
    model.edges = 6;
    QCOMPARE(frictionConeEdgeCount(model), 6);
    model.edges = 0;
    QCOMPARE(frictionConeEdgeCount(model), 0);
    QVERIFY(frictionConeEdges(Vec3::UnitZ(), model).empty());
    model.planar = true;
    QCOMPARE(frictionConeEdgeCount(model), 2);
}

void TestFrictionCone::normalIsNormalised()
{
    FrictionModel model;
    const auto unit = frictionConeEdges(Vec3(0, 0.6, -0.8), model);
    const auto scaled = frictionConeEdges(Vec3(0, 3, -4), model);
    for (std::size_t l = 0; l < unit.size(); ++l)
        QVERIFY((unit[l] - scaled[l]).norm() < 1e-15);
}

QTEST_APPLESS_MAIN(TestFrictionCone)
#include "tst_friction_cone.moc"

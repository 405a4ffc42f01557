#include "core/geometry/pose.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace dexplan;

class TestPose : public QObject {
    Q_OBJECT
private slots:
    void rpyRoundTrip_data();
    void rpyRoundTrip();
    void rpyIsFixedAxesXyz();
    void interpolationIncludesEnds();
    void interpolationIsEvenAlongPath();
    void skewIsCrossProduct();
};

void TestPose::rpyRoundTrip_data()
{
    QTest::addColumn<double>("roll");
    QTest::addColumn<double>("pitch");
    QTest::addColumn<double>("yaw");
    QTest::newRow("zero") << 0.0 << 0.0 << 0.0;
    QTest::newRow("mixed") << 0.3 << -0.7 << 2.1;
    QTest::newRow("negative yaw") << -1.2 << 0.4 << -2.9;
}

void TestPose::rpyRoundTrip()
{
    QFETCH(double, roll);
    QFETCH(double, pitch);
    QFETCH(double, yaw);
    const Vec3 rpy(roll, pitch, yaw);
    QVERIFY((rpyFromRotation(rotationFromRpy(rpy)) - rpy).norm() < 1e-12);
}

void TestPose::rpyIsFixedAxesXyz()
{
    // Roll of 90° then yaw of 90°: the x axis ends up along y, the y axis along z.
    const Mat3 R = rotationFromRpy(Vec3(std::numbers::pi / 2, 0, std::numbers::pi / 2));
    QVERIFY((R * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-12);
    QVERIFY((R * Vec3::UnitY() - Vec3::UnitZ()).norm() < 1e-12);
}

void TestPose::interpolationIncludesEnds()
{
    Motion down;
    down.dp = Vec3(0, -0.5, 0);
    Motion side;
    side.dp = Vec3(0.5, -0.5, 0);
    const auto via = interpolateMotion({down, side}, 5, 0.0);
    QCOMPARE(via.size(), std::size_t(5));
    QVERIFY(via.front().dp.norm() < 1e-15);
    QVERIFY((via.back().dp - side.dp).norm() < 1e-15);
    // The corner of the L is the middle via point (both legs are 0.5 long).
    QVERIFY((via[2].dp - down.dp).norm() < 1e-12);
}

void TestPose::interpolationIsEvenAlongPath()
{
    Motion turn;
    turn.dR = Eigen::AngleAxisd(0.2, Vec3::UnitY()).toRotationMatrix();
    const auto via = interpolateMotion({turn}, 3, 1.0);
    QCOMPARE(Eigen::AngleAxisd(via[1].dR).angle(), 0.1);
}

void TestPose::skewIsCrossProduct()
{
    const Vec3 a(1, -2, 3), b(0.5, 4, -1);
    QVERIFY((skew(a) * b - a.cross(b)).norm() < 1e-14);
}

QTEST_APPLESS_MAIN(TestPose)
#include "tst_pose.moc"

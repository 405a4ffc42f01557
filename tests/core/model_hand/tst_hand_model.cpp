#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"
#include "core/model/hand_urdf.h"

#include <QTest>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

using namespace dexplan;

namespace {

const std::string kSamples = DEXPLAN_SAMPLES_DIR "/hands/";
const std::string kData = DEXPLAN_TEST_DATA_DIR "/hands/";
constexpr double kPi = std::numbers::pi;

HandModel loadOrDie(const std::string& path)
{
    auto h = HandModel::load(path);
    if (!h)
        qFatal("%s", h.error().toString().c_str());
    return std::move(*h);
}

} // namespace

class TestHandModel : public QObject {
    Q_OBJECT
private slots:
    void planarHandStructure();
    void planarHandPointsUpAndCloses_data();
    void planarHandPointsUpAndCloses();
    void planarHandGeometry();
    void problem3HandDiffersOnlyInTheTip();
    void dlrHandStructure();
    void dlrHandTouchesTheProblem2Sphere();
    void packageUrisScaleContinuousAndPrismatic();
    void rigidChildrenAreMergedIntoTheirChainLink();
    void contentHashFollowsTheFiles();
    void badUrdfs_data();
    void badUrdfs();
    void meshUriResolution();
};

void TestHandModel::planarHandStructure()
{
    const HandModel h = loadOrDie(kSamples + "planar2d/planar2d.profile.json");
    QCOMPARE(h.name(), std::string("planar2d"));
    QVERIFY(h.planar());
    QCOMPARE(h.fingers().size(), std::size_t(2));
    QCOMPARE(h.fingerIndex("left"), 0);
    QCOMPARE(h.fingerIndex("right"), 1);
    QCOMPARE(h.fingerIndex("thumb"), -1);
    for (const Finger& f : h.fingers()) {
        QCOMPARE(f.dofCount(), 2);
        QCOMPARE(f.baseLink, std::string("palm"));
        QVERIFY((f.lower() - Eigen::Vector2d(0, 0)).norm() < 1e-12);
        QVERIFY((f.upper() - Eigen::Vector2d(kPi, kPi)).norm() < 1e-12);
        QVERIFY((f.effort() - Eigen::Vector2d(1, 1)).norm() < 1e-15);
        QCOMPARE(f.tipRadius, 0.001);
        QVERIFY(std::abs(f.contactAngle - kPi) < 1e-12);
    }
    // Base joints 1 apart at x = ∓0.5 on the palm's top face.
    const Vec3 left = linkPoses(h.fingers()[0], Eigen::Vector2d(0, 0)).front().translation();
    const Vec3 right = linkPoses(h.fingers()[1], Eigen::Vector2d(0, 0)).front().translation();
    QVERIFY((left - Vec3(-0.5, 0, 0)).norm() < 1e-12);
    QVERIFY((right - Vec3(0.5, 0, 0)).norm() < 1e-12);
}

void TestHandModel::planarHandPointsUpAndCloses_data()
{
    QTest::addColumn<int>("finger");
    QTest::addColumn<double>("baseX");
    QTest::newRow("left") << 0 << -0.5;
    QTest::newRow("right") << 1 << 0.5;
}

void TestHandModel::planarHandPointsUpAndCloses()
{
    QFETCH(int, finger);
    QFETCH(double, baseX);
    const HandModel h = loadOrDie(kSamples + "planar2d_r01/planar2d_r01.profile.json");
    const Finger& f = h.fingers()[static_cast<std::size_t>(finger)];
    // q = (90°, 0): straight up.
    const FingertipState up = fingertip(f, Eigen::Vector2d(kPi / 2, 0));
    QVERIFY((up.center - Vec3(baseX, 2, 0)).norm() < 1e-12);
    // The pad faces the other finger, and bending q2 moves the tip toward it.
    const double inward = -baseX / std::abs(baseX);
    QVERIFY((up.padNormal - Vec3(inward, 0, 0)).norm() < 1e-12);
    const Vec3 bent = fingertip(f, Eigen::Vector2d(kPi / 2, 0.3)).center;
    QVERIFY((bent.x() - baseX) * inward > 0.2);
    // q1 = 0 lays the finger flat outward, q1 = 180° flat inward.
    QVERIFY((fingertip(f, Eigen::Vector2d(0, 0)).center - Vec3(baseX - 2 * inward, 0, 0)).norm() < 1e-12);
    QVERIFY((fingertip(f, Eigen::Vector2d(kPi, 0)).center - Vec3(baseX + 2 * inward, 0, 0)).norm() < 1e-9);
    QCOMPARE(f.tipRadius, 0.01);
    QVERIFY(std::abs(f.contactAngle - kPi / 2) < 1e-12);
}

void TestHandModel::planarHandGeometry()
{
    const HandModel h = loadOrDie(kSamples + "planar2d/planar2d.profile.json");
    QCOMPARE(h.bodies().size(), std::size_t(5));
    const LinkBody& palm = h.bodies()[0];
    QCOMPARE(palm.link, std::string("palm"));
    QCOMPARE(palm.finger, -1);
    QCOMPARE(palm.collision.size(), std::size_t(1));
    const Shape& box = palm.collision.front();
    QCOMPARE(box.kind, ShapeKind::Box);
    // x from -1 to 1, top face at y = 0.
    QVERIFY(std::abs(box.X_LS.translation().x()) < 1e-15);
    QVERIFY(std::abs(box.size.x() - 2.0) < 1e-15);
    QVERIFY(std::abs(box.X_LS.translation().y() + box.size.y() / 2) < 1e-15);
    // Finger links are thin but not flat, and the distal box stops short of the tip sphere.
    for (const LinkBody& b : h.bodies()) {
        if (b.finger < 0)
            continue;
        QCOMPARE(b.collision.size(), std::size_t(1));
        const Shape& s = b.collision.front();
        QVERIFY(s.size.y() > 0 && s.size.y() < 2 * h.fingers()[0].tipRadius);
        QVERIFY(s.size.z() > 0.0);
        if (b.chainIndex == 1) {
            const double end = s.X_LS.translation().x() + s.size.x() / 2;
            QVERIFY(end < 1.0 - 2 * h.fingers()[0].tipRadius);
            QVERIFY(end > 0.9);
        }
    }
}

void TestHandModel::problem3HandDiffersOnlyInTheTip()
{
    const HandModel a = loadOrDie(kSamples + "planar2d/planar2d.profile.json");
    const HandModel b = loadOrDie(kSamples + "planar2d_r01/planar2d_r01.profile.json");
    QVERIFY(a.contentHash() != b.contentHash());
    const Eigen::Vector2d q(1.1, 0.7);
    for (std::size_t i = 0; i < 2; ++i)
        QVERIFY((fingertip(a.fingers()[i], q).center - fingertip(b.fingers()[i], q).center).norm() < 1e-15);
}

void TestHandModel::dlrHandStructure()
{
    const HandModel h = loadOrDie(kSamples + "dlr_hit2/dlr_hit2.profile.json");
    QVERIFY(!h.planar());
    const char* names[] = {"thumb", "index", "middle", "ring", "little"};
    QCOMPARE(h.fingers().size(), std::size_t(5));
    for (std::size_t i = 0; i < 5; ++i) {
        const Finger& f = h.fingers()[i];
        QCOMPARE(f.name, std::string(names[i]));
        QCOMPARE(f.dofCount(), 3);
        QCOMPARE(f.jointCount(), 4);
        QVERIFY((f.lower() - Eigen::Vector3d(-20, 0, 0) * kPi / 180).norm() < 1e-6);
        QVERIFY((f.upper() - Eigen::Vector3d(20, 85, 65) * kPi / 180).norm() < 1e-6);
        QVERIFY((f.effort() - Eigen::Vector3d::Constant(2.4)).norm() < 1e-15);
        QCOMPARE(f.tipRadius, 0.011);
        // The distal joint follows the middle one 1:1.
        const Eigen::VectorXd v = jointValues(f, Eigen::Vector3d(0.1, 0.4, 0.7));
        QCOMPARE(v.size(), Eigen::Index(4));
        QCOMPARE(v[3], 0.7);
        QCOMPARE(v[2], 0.7);
        // Straight, the fingertip centre is 0.105 m from the flexion axis.
        const Vec3 base = linkPoses(f, Eigen::Vector3d::Zero())[1].translation();
        QVERIFY(std::abs((fingertip(f, Eigen::Vector3d::Zero()).center - base).norm() - 0.105) < 1e-12);
    }
    // Four fingers in a row, bases at z ≈ 0.11–0.12; the thumb sits lower, on the palm's side beyond the index.
    for (std::size_t i = 1; i < 5; ++i) {
        const Vec3 base = linkPoses(h.fingers()[i], Eigen::Vector3d::Zero())[0].translation();
        QVERIFY(base.z() > 0.105 && base.z() < 0.125);
        QVERIFY(std::abs(base.y()) < 1e-12);
    }
    const Vec3 thumbBase = linkPoses(h.fingers()[0], Eigen::Vector3d::Zero())[0].translation();
    QVERIFY(thumbBase.z() < 0.105 && thumbBase.x() > 0.09);
}

void TestHandModel::dlrHandTouchesTheProblem2Sphere()
{
    // A sphere of radius 0.02 in the middle of the paper's Problem 2 start box can be touched by thumb,
    // index and middle fingertips (r = 0.011) within the joint limits: a tripod in the sphere's x–z
    // plane, 120° apart, the thumb from below.
    const HandModel h = loadOrDie(kSamples + "dlr_hit2/dlr_hit2.profile.json");
    const Vec3 S(0.05, 0.05, 0.18);
    const double reach = 0.02 + 0.011;
    const struct {
        const char* finger;
        Vec3 d; // from the sphere centre to the contact
    } contacts[] = {{"thumb", Vec3(0, 0, -1)}, {"index", Vec3(0.8660254, 0, 0.5)}, {"middle", Vec3(-0.8660254, 0, 0.5)}};
    Vec3 sum = Vec3::Zero();
    for (const auto& c : contacts) {
        const Finger& f = h.fingers()[static_cast<std::size_t>(h.fingerIndex(c.finger))];
        const Vec3 d = c.d.normalized();
        const IkResult r = solveFingertipIk(f, S + reach * d, f.middle());
        QVERIFY2(r.converged, c.finger);
        QVERIFY(((r.q - f.lower()).array() >= 0).all() && ((f.upper() - r.q).array() >= 0).all());
        // The pad faces the sphere well within the usable contact angle.
        const double beta = std::acos(fingertip(f, r.q).padNormal.dot(-d));
        QVERIFY2(beta < f.contactAngle, c.finger);
        sum += d;
    }
    QVERIFY(sum.norm() < 1e-6); // the contacts surround the sphere
}

void TestHandModel::packageUrisScaleContinuousAndPrismatic()
{
    const HandModel h = loadOrDie(kData + "pkg/tiny_pkg.profile.json");
    QCOMPARE(h.rootLink(), std::string("world"));
    const Finger& f = h.fingers().front();
    QCOMPARE(f.dofCount(), 2);
    QCOMPARE(f.chain[0].type, JointType::Revolute);
    QCOMPARE(f.dofs[0].lower, -kPi); // continuous: ±π
    QCOMPARE(f.dofs[0].upper, kPi);
    QCOMPARE(f.dofs[0].effort, 0.5);
    QCOMPARE(f.chain[1].type, JointType::Prismatic);
    QCOMPARE(f.dofs[1].upper, 0.03);
    // The wrist is held at its reference value 0.5 rad about y.
    const Pose X_HB = f.X_HB;
    QVERIFY((X_HB.translation() - Vec3(0, 0, 0.1)).norm() < 1e-15);
    QVERIFY(std::abs(Eigen::AngleAxisd(X_HB.linear()).angle() - 0.5) < 1e-12);
    // package:// found through package.xml; scale applied per axis.
    const LinkBody& palm = h.bodies()[0];
    QCOMPARE(palm.link, std::string("palm"));
    QCOMPARE(palm.collision.front().kind, ShapeKind::Mesh);
    const Eigen::AlignedBox3d b = palm.collision.front().mesh->bounds();
    QVERIFY((b.sizes() - Vec3(0.04, 0.04, 0.01)).norm() < 1e-7); // STL stores floats
    QVERIFY(palm.collision.front().source.ends_with("tiny_description/meshes/cube.stl"));
    // Visual colour from an inline material.
    const auto tip = std::find_if(h.bodies().begin(), h.bodies().end(), [](const LinkBody& l) { return l.link == "tip"; });
    QVERIFY(tip != h.bodies().end());
    QVERIFY((tip->visual.front().color - Vec3(1, 0, 0)).norm() < 1e-6);
    // The prismatic joint moves the tip along the proximal link's z.
    const Vec3 c0 = fingertip(f, Eigen::Vector2d(0, 0)).center;
    const Vec3 c1 = fingertip(f, Eigen::Vector2d(0, 0.02)).center;
    QVERIFY(std::abs((c1 - c0).norm() - 0.02) < 1e-12);
}

void TestHandModel::rigidChildrenAreMergedIntoTheirChainLink()
{
    const HandModel h = loadOrDie(kData + "pkg/tiny_pkg.profile.json");
    const auto proximal =
        std::find_if(h.bodies().begin(), h.bodies().end(), [](const LinkBody& l) { return l.link == "proximal"; });
    QVERIFY(proximal != h.bodies().end());
    QCOMPARE(proximal->finger, 0);
    QCOMPARE(proximal->chainIndex, 0);
    QCOMPARE(proximal->collision.size(), std::size_t(2)); // its cube and the fixed sensor's sphere
    const Shape& sensor = proximal->collision[1];
    QCOMPARE(sensor.kind, ShapeKind::Sphere);
    QVERIFY((sensor.X_LS.translation() - Vec3(0.005, 0, 0.04)).norm() < 1e-15);
    QVERIFY(std::none_of(h.bodies().begin(), h.bodies().end(), [](const LinkBody& l) { return l.link == "sensor"; }));
}

void TestHandModel::contentHashFollowsTheFiles()
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "dexplan_tst_hand_hash";
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(kData + "ok.urdf", dir / "ok.urdf");
    fs::copy_file(kData + "ok.profile.json", dir / "ok.profile.json");
    const std::string first = loadOrDie((dir / "ok.profile.json").string()).contentHash();
    QCOMPARE(first.size(), std::size_t(16));
    QCOMPARE(loadOrDie((dir / "ok.profile.json").string()).contentHash(), first);
    {
        std::ofstream out(dir / "ok.urdf", std::ios::app);
        out << "<!-- changed -->\n";
    }
    const std::string second = loadOrDie((dir / "ok.profile.json").string()).contentHash();
    QVERIFY(second != first);
    {
        std::ofstream out(dir / "ok.profile.json", std::ios::app);
        out << "\n";
    }
    QVERIFY(loadOrDie((dir / "ok.profile.json").string()).contentHash() != second);
    fs::remove_all(dir);
}

void TestHandModel::badUrdfs_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("place");
    QTest::addColumn<QString>("message");
    QTest::newRow("malformed XML") << "malformed" << "line 7" << "malformed XML";
    QTest::newRow("missing link") << "missing_link" << "joint 'j2' (line 15)" << "child link 'tip' is not defined";
    QTest::newRow("loop") << "loop" << "joint 'j3'" << "a URDF must be a tree";
    QTest::newRow("lower above upper") << "lower_above_upper" << "joint 'j2'" << "lower limit 1.2 is above upper limit 0.2";
    QTest::newRow("zero effort") << "zero_effort" << "joint 'j1'" << "effort limit must be > 0 (N·m or N), found 0";
    QTest::newRow("negative effort") << "negative_effort" << "joint 'j2'" << "found -2";
    QTest::newRow("missing mesh") << "missing_mesh" << "link 'tip'" << "mesh 'meshes/not_there.stl' not found";
    QTest::newRow("unknown mimic master") << "unknown_mimic" << "joint 'j2'" << "mimics joint 'j9', which is not in the URDF";
}

void TestHandModel::badUrdfs()
{
    QFETCH(QString, name);
    QFETCH(QString, place);
    QFETCH(QString, message);
    const auto h = HandModel::load(kData + name.toStdString() + ".profile.json");
    QVERIFY(!h.has_value());
    QCOMPARE(QString::fromStdString(h.error().file), QString::fromStdString(kData + name.toStdString() + ".urdf"));
    QVERIFY2(QString::fromStdString(h.error().place).startsWith(place), h.error().toString().c_str());
    QVERIFY2(QString::fromStdString(h.error().message).contains(message), h.error().toString().c_str());
}

void TestHandModel::meshUriResolution()
{
    namespace fs = std::filesystem;
    const fs::path urdfDir = kData + "pkg/tiny_description/urdf";
    const auto rel = detail::resolveMeshUri("../meshes/cube.stl", urdfDir, {});
    QVERIFY(rel.has_value());
    QVERIFY(fs::is_regular_file(*rel));
    const auto file = detail::resolveMeshUri("file://" + rel->string(), "/elsewhere", {});
    QVERIFY(file.has_value());
    QCOMPARE(*file, *rel);
    const auto pkg = detail::resolveMeshUri("package://tiny_description/meshes/cube.stl", urdfDir, {});
    QVERIFY(pkg.has_value());
    QCOMPARE(fs::canonical(*pkg), fs::canonical(*rel));
    // Found through the extra search paths when not above the URDF.
    const std::vector<fs::path> paths{kData + "pkg"};
    const auto viaPath = detail::resolveMeshUri("package://tiny_description/meshes/cube.stl", "/", paths);
    QVERIFY(viaPath.has_value());
    QCOMPARE(fs::canonical(*viaPath), fs::canonical(*rel));
    const auto missing = detail::resolveMeshUri("package://no_such_package/m.stl", urdfDir, {});
    QVERIFY(!missing.has_value());
    QVERIFY(QString::fromStdString(missing.error().message).contains("package 'no_such_package'"));
    QVERIFY(!detail::resolveMeshUri("http://example.org/m.stl", urdfDir, {}).has_value());
}

QTEST_APPLESS_MAIN(TestHandModel)
#include "tst_hand_model.moc"

#include "core/model/task.h"
#include "core/model/task_io.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <sstream>

using namespace dexplan;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;
const fs::path kSamples = fs::path(DEXPLAN_SAMPLES_DIR).lexically_normal();
const fs::path kTasks = kSamples / "tasks";
const fs::path kTestTasks = fs::path(DEXPLAN_TEST_DATA_DIR).lexically_normal() / "tasks";

std::string slurp(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

Task readOrFail(const fs::path& file)
{
    const Expected<Task> task = readTask(file);
    if (!task)
        qFatal("%s", task.error().toString().c_str());
    return *task;
}

double deg(double d)
{
    return degToRad(d);
}

// A task touching every optional field, built in code.
Task everything(const fs::path& folder)
{
    Task t;
    t.name = "everything";
    t.description = "Quotes \" and backslashes \\ and a\nnewline, tab\t, and ü";
    t.handProfile = folder / "hands/h.profile.json";
    t.packagePaths = {folder / "packages", fs::path("/opt/robots/share")};
    t.fingers = {"a", "b", "c"};
    t.object.kind = ObjectKind::Mesh;
    t.object.mesh = folder / "../objects/thing.stl";
    t.object.mesh = t.object.mesh.lexically_normal();
    t.object.scale = Vec3(0.001, 0.001, 0.002);
    t.object.mass = 0.25;
    t.object.density = 800.0;
    t.object.centerOfMass = Vec3(0.001, -0.002, 0.0125);
    t.object.spacing = 0.003;
    t.object.maxPoints = 5000;
    Motion lift;
    lift.dp = Vec3(0.0, 0.0, 0.02);
    Motion turn;
    turn.dp = Vec3(0.01, -0.005, 0.02);
    turn.dR = rotationFromRpy(Vec3(deg(10), deg(-20), deg(30)));
    t.waypoints = {lift, turn};
    t.viaPoints = 17;
    t.forceExt = Vec3(0.1, 0.2, -0.3);
    t.torqueExt = Vec3(0.0, 0.01, 0.0);
    t.addWeight = true;
    t.gravity = 9.80665;
    t.mu = 0.35;
    t.coneEdges = 12;
    t.torqueScale = 0.04;
    t.lambdaQ = 7.5;
    t.lambdaA = 12.0;
    t.forceModel = ForceModel::Friction;
    t.problem = 1;
    t.startPoses = {makePose(Vec3(0.05, 0.06, 0.18), Vec3(deg(5), deg(-15), deg(170))), makePose(Vec3(0.0, 0.0, 0.2))};
    CandidateGrasp g;
    g.name = "tripod";
    g.contacts = {{"a", Vec3(0.01, 0.0, 0.0), Vec3(-1.0, 0.0, 0.0)},
                  {"b", Vec3(-0.005, 0.008, 0.0), std::nullopt},
                  {"c", Vec3(-0.005, -0.008, 0.0), Vec3(0.6, 0.8, 0.0)}};
    t.grasps = {g};
    t.mapResolution = 0.0015;
    t.topK = 7;
    t.collisionTolerance = 2e-5;
    return t;
}

} // namespace

class TestTaskIo : public QObject {
    Q_OBJECT
private slots:
    void samplesAreCanonical_data();
    void samplesAreCanonical();
    void samplesMakeTheirObjects_data();
    void samplesMakeTheirObjects();
    void paperProblem1();
    void paperProblem2();
    void paperProblem3();
    void ycbSampleReachesSharedData();
    void minimalFileGetsDefaults();
    void everythingRoundTrips();
    void problemKindsRoundTrip_data();
    void problemKindsRoundTrip();
    void arbitraryRotationsSurvive();
    void pathsAreRelativeToTheFile();
    void writeIsAtomic();
    void writeToMissingFolderFails();
    void readMissingFile();
    void formatNumber_data();
    void formatNumber();
    void degreesRoundTrip();
    void gridCounts_data();
    void gridCounts();
    void regionPoseOrder();
    void externalForceAddsWeight();
};

void TestTaskIo::samplesAreCanonical_data()
{
    QTest::addColumn<QString>("file");
    for (const char* name : {"paper_problem1_2d.json", "paper_problem2_dlr.json", "paper_problem3_2d.json",
                             "dlr_problem3_sphere.json", "dlr_problem3_ycb.json"})
        QTest::newRow(name) << QString::fromStdString((kTasks / name).string());
}

void TestTaskIo::samplesAreCanonical()
{
    QFETCH(QString, file);
    const fs::path path = file.toStdString();
    const Task task = readOrFail(path);
    // write(read(file)) is the file, byte for byte; read(write(task)) is the task.
    const std::string text = taskToJson(task, path);
    QCOMPARE(QString::fromStdString(text), QString::fromStdString(slurp(path)));
    const Expected<Task> again = parseTask(text, path);
    QVERIFY(again);
    QVERIFY(*again == task);
}

void TestTaskIo::samplesMakeTheirObjects_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("planar");
    QTest::newRow("problem 1 2d") << "paper_problem1_2d.json" << true;
    QTest::newRow("problem 2 dlr") << "paper_problem2_dlr.json" << false;
    QTest::newRow("problem 3 2d") << "paper_problem3_2d.json" << true;
    QTest::newRow("problem 3 sphere") << "dlr_problem3_sphere.json" << false;
}

void TestTaskIo::samplesMakeTheirObjects()
{
    QFETCH(QString, file);
    QFETCH(bool, planar);
    const Task task = readOrFail(kTasks / file.toStdString());
    QCOMPARE(task.planar(), planar);
    const auto object = ObjectModel::create(task.object);
    QVERIFY2(object, object ? "" : object.error().toString().c_str());
    QCOMPARE(object->planar(), planar);
    QVERIFY(object->shell().size() >= 50);
    QVERIFY(!object->shell().capped);
    // Grasp contacts lie on the object's surface, normals into it.
    for (const CandidateGrasp& g : task.grasps)
        for (const CandidateContact& c : g.contacts) {
            QVERIFY(object->bounds().exteriorDistance(c.point) < 1e-12);
            QVERIFY(c.normal);
            QVERIFY(c.normal->dot(c.point) < 0.0);
        }
}

void TestTaskIo::paperProblem1()
{
    const Task t = readOrFail(kTasks / "paper_problem1_2d.json");
    QCOMPARE(t.problem, 1);
    QCOMPARE(t.handProfile, kSamples / "hands/planar2d/planar2d.profile.json");
    QCOMPARE(t.fingers, (std::vector<std::string>{"left", "right"}));
    QVERIFY(t.planar());
    QCOMPARE(t.coneEdges, 2);
    QCOMPARE(t.object.kind, ObjectKind::Rectangle);
    QVERIFY(t.object.size.isApprox(Vec3(0.5, 1.0, 0.05), 0.0));
    QCOMPARE(t.waypoints.size(), std::size_t(1));
    QVERIFY(t.waypoints[0].dp == Vec3(0.0, -0.25, 0.0));
    QVERIFY(t.waypoints[0].dR == Mat3::Identity());
    QVERIFY(t.forceExt == Vec3(0.0, -0.5, 0.0));
    QCOMPARE(t.startPoses.size(), std::size_t(9));
    QCOMPARE(t.startPoseCount(), std::size_t(9));
    // Positions (0, 0.5), (0, 1), (0, 1.5), each at 0, 45 and 90 degrees about z.
    for (std::size_t i = 0; i < 9; ++i) {
        const Pose& X = t.startPoses[i];
        QVERIFY(X.translation().isApprox(Vec3(0.0, 0.5 * double(i / 3 + 1), 0.0), 0.0));
        const Eigen::AngleAxisd aa(X.linear());
        QVERIFY(std::abs(aa.angle() - deg(45.0 * double(i % 3))) < 1e-12);
        if (i % 3)
            QVERIFY(aa.axis().isApprox(Vec3::UnitZ(), 1e-12));
    }
    QVERIFY(!t.enumerateGrasps);
    QCOMPARE(t.grasps.size(), std::size_t(8));
    for (std::size_t i = 0; i < 8; ++i) {
        QCOMPARE(t.grasps[i].name, std::string(1, char('A' + i)));
        QCOMPARE(t.grasps[i].contacts.size(), std::size_t(2));
        QCOMPARE(t.grasps[i].contacts[0].finger, std::string("left"));
        QCOMPARE(t.grasps[i].contacts[1].finger, std::string("right"));
    }
}

void TestTaskIo::paperProblem2()
{
    const Task t = readOrFail(kTasks / "paper_problem2_dlr.json");
    QCOMPARE(t.problem, 2);
    QVERIFY(!t.planar());
    QCOMPARE(t.fingers, (std::vector<std::string>{"thumb", "index", "middle"}));
    QCOMPARE(t.object.kind, ObjectKind::Sphere);
    QCOMPARE(t.object.radius, 0.02);
    QCOMPARE(t.object.mass, 0.08);
    QVERIFY(t.forceExt == Vec3(0.0, 0.0, -0.8));
    // 11.5 degrees about the object's own y axis.
    const Eigen::AngleAxisd aa(t.waypoints.at(0).dR);
    QVERIFY(std::abs(aa.angle() - deg(11.5)) < 1e-12);
    QVERIFY(aa.axis().isApprox(Vec3::UnitY(), 1e-12));
    // x: 11 samples from 0.024 to 0.074, y: 6 from 0.04 to 0.065, z: 4 from 0.173 to 0.188; 7³ orientations.
    QCOMPARE(regionPositionCount(t.region), std::size_t(11 * 6 * 4));
    QCOMPARE(regionOrientationCount(t.region), std::size_t(343));
    QCOMPARE(t.startPoseCount(), std::size_t(264 * 343));
    QCOMPARE(t.grasps.size(), std::size_t(1));
    QCOMPARE(t.grasps[0].contacts.size(), std::size_t(3));
}

void TestTaskIo::paperProblem3()
{
    const Task t = readOrFail(kTasks / "paper_problem3_2d.json");
    QCOMPARE(t.problem, 3);
    QCOMPARE(t.handProfile, kSamples / "hands/planar2d_r01/planar2d_r01.profile.json");
    QVERIFY(t.enumerateGrasps);
    QCOMPARE(t.waypoints.size(), std::size_t(2));
    QVERIFY(t.waypoints[1].dp == Vec3(0.5, -0.5, 0.0));
    QVERIFY(t.forceExt == Vec3(0.0, -0.75, 0.0));
    QCOMPARE(regionPositionCount(t.region), std::size_t(61 * 51));
    QCOMPARE(regionOrientationCount(t.region), std::size_t(1));
    const std::vector<Pose> poses = regionPoses(t.region);
    QCOMPARE(poses.size(), std::size_t(3111));
    QVERIFY(poses.front().translation().isApprox(Vec3(-1.5, 0.0, 0.0), 0.0));
    QVERIFY((poses.back().translation() - Vec3(1.5, 2.5, 0.0)).norm() < 1e-12);
}

void TestTaskIo::ycbSampleReachesSharedData()
{
    const Task t = readOrFail(kTasks / "dlr_problem3_ycb.json");
    const fs::path expected =
        (fs::path(DEXPLAN_SHARED_DATA_DIR) / "objects/ycb_eleramp/pybullet_object_models/ycb_objects/YcbTennisBall/collision_vhacd.obj")
            .lexically_normal();
    QCOMPARE(t.object.mesh, expected);
    QVERIFY(t.addWeight);
    if (!fs::exists(expected))
        QSKIP("the shared data folder is absent");
    const auto object = ObjectModel::create(t.object);
    QVERIFY2(object, object ? "" : object.error().toString().c_str());
    QCOMPARE(object->mass(), 0.058);
    QVERIFY(t.externalForce(object->mass()).isApprox(Vec3(0.0, 0.0, -0.058 * 9.81), 1e-15));
}

void TestTaskIo::minimalFileGetsDefaults()
{
    const fs::path file = kTestTasks / "valid_minimal.json";
    const Task t = readOrFail(file);
    QCOMPARE(t.object.density, 1000.0);
    QCOMPARE(t.object.spacing, 0.01);
    QCOMPARE(t.object.maxPoints, std::size_t(20000));
    QVERIFY(!t.object.centerOfMass);
    QCOMPARE(t.coneEdges, 8);
    QCOMPARE(t.lambdaQ, 10.0);
    QCOMPARE(t.lambdaA, 10.0);
    QCOMPARE(t.topK, 20);
    QCOMPARE(t.mapResolution, 0.002);
    QCOMPARE(t.collisionTolerance, 1e-4);
    QCOMPARE(t.gravity, 9.81);
    QVERIFY(!t.addWeight);
    QVERIFY(!t.torqueScale);
    QVERIFY(t.waypoints.at(0).dR == Mat3::Identity());
    QVERIFY(t.region.rpyStep == Vec3::Zero());
    QVERIFY(!t.grasps.at(0).contacts.at(0).normal);
    // Not canonical, so its text changes, but what it says survives a round trip.
    const std::string text = taskToJson(t, file);
    QVERIFY(text != slurp(file));
    const Expected<Task> again = parseTask(text, file);
    QVERIFY(again && *again == t);
}

void TestTaskIo::everythingRoundTrips()
{
    const fs::path file = kTestTasks / "everything.json";
    const Task t = everything(kTestTasks);
    const std::string text = taskToJson(t, file);
    const Expected<Task> back = parseTask(text, file);
    QVERIFY2(back, back ? "" : back.error().toString().c_str());
    QVERIFY(*back == t);
    QCOMPARE(QString::fromStdString(taskToJson(*back, file)), QString::fromStdString(text));
    QVERIFY(text.find("\"drpy_deg\": [10, -20, 30]") != std::string::npos);
    QVERIFY(text.find("\"rpy_deg\": [5, -15, 170]") != std::string::npos);
    QVERIFY(text.find("\"scale\": [0.001, 0.001, 0.002]") != std::string::npos);
}

void TestTaskIo::problemKindsRoundTrip_data()
{
    QTest::addColumn<int>("problem");
    QTest::addColumn<bool>("enumerate");
    QTest::addColumn<bool>("automatic");
    QTest::newRow("1 given") << 1 << false << false;
    QTest::newRow("1 enumerated") << 1 << true << false;
    QTest::newRow("2 box") << 2 << false << false;
    QTest::newRow("2 automatic") << 2 << false << true;
    QTest::newRow("3 box") << 3 << true << false;
}

void TestTaskIo::problemKindsRoundTrip()
{
    QFETCH(int, problem);
    QFETCH(bool, enumerate);
    QFETCH(bool, automatic);
    const fs::path file = kTestTasks / "kinds.json";
    Task t = everything(kTestTasks);
    t.object = ObjectSpec{};
    t.object.kind = ObjectKind::Cylinder;
    t.object.radius = 0.02;
    t.object.length = 0.1;
    t.problem = problem;
    t.enumerateGrasps = enumerate;
    t.graspStride = enumerate ? 3 : 1;
    if (problem == 1 && enumerate)
        t.grasps.clear();
    if (problem != 1) {
        t.startPoses.clear();
        t.region.automatic = automatic;
        if (!automatic) {
            t.region.min = Vec3(0.01, 0.02, 0.15);
            t.region.max = Vec3(0.05, 0.04, 0.2);
        }
        t.region.step = Vec3(0.01, 0.005, 0.025);
        t.region.rpyMin = Vec3(deg(-20), 0.0, deg(-45));
        t.region.rpyMax = Vec3(deg(20), 0.0, deg(45));
        t.region.rpyStep = Vec3(deg(10), 0.0, deg(15));
        t.region.orientation = Vec3(0.0, deg(90), 0.0);
        if (problem == 3)
            t.grasps.clear();
    }
    const Expected<Task> back = parseTask(taskToJson(t, file), file);
    QVERIFY2(back, back ? "" : back.error().toString().c_str());
    QVERIFY(*back == t);
}

void TestTaskIo::arbitraryRotationsSurvive()
{
    // Rotations that are no whole number of degrees still come back within rounding.
    const fs::path file = kTestTasks / "rotations.json";
    Task t = everything(kTestTasks);
    t.waypoints[1].dR = Eigen::AngleAxisd(0.123456789, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
    t.startPoses[0].linear() = Eigen::AngleAxisd(-2.5, Vec3(-1.0, 0.5, 0.25).normalized()).toRotationMatrix();
    const Expected<Task> back = parseTask(taskToJson(t, file), file);
    QVERIFY(back);
    QVERIFY(back->waypoints[1].dR.isApprox(t.waypoints[1].dR, 1e-15));
    QVERIFY(back->startPoses[0].linear().isApprox(t.startPoses[0].linear(), 1e-15));
}

void TestTaskIo::pathsAreRelativeToTheFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const fs::path root = fs::path(dir.path().toStdString());
    // In one tree: written relative to the task file's folder.
    Task t = everything(root / "project");
    t.handProfile = root / "project/hands/h.profile.json";
    t.object.mesh = root / "shared/objects/thing.stl";
    const fs::path file = root / "project/tasks/t.json";
    const std::string text = taskToJson(t, file);
    QVERIFY(text.find("\"profile\": \"../hands/h.profile.json\"") != std::string::npos);
    QVERIFY(text.find("\"file\": \"../../shared/objects/thing.stl\"") != std::string::npos);
    // Across trees (nothing shared below the root): absolute.
    QVERIFY(text.find("\"/opt/robots/share\"") != std::string::npos);

    // A sample written elsewhere still names the same files.
    const Task original = readOrFail(kTasks / "paper_problem1_2d.json");
    const fs::path copy = root / "sub/copy.json";
    fs::create_directories(copy.parent_path());
    QVERIFY(writeTask(original, copy));
    const Task moved = readOrFail(copy);
    QCOMPARE(moved.handProfile, original.handProfile);
    QVERIFY(moved == original);
}

void TestTaskIo::writeIsAtomic()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const fs::path file = fs::path(dir.path().toStdString()) / "task.json";
    {
        std::ofstream old(file);
        old << "old contents";
    }
    const Task t = everything(file.parent_path());
    QVERIFY(writeTask(t, file));
    QCOMPARE(QString::fromStdString(slurp(file)), QString::fromStdString(taskToJson(t, file)));
    // Only the task file is left: the temporary file was renamed onto it.
    int entries = 0;
    for (const auto& e : fs::directory_iterator(file.parent_path())) {
        Q_UNUSED(e);
        ++entries;
    }
    QCOMPARE(entries, 1);
    const Task back = readOrFail(file);
    QVERIFY(back == t);
}

void TestTaskIo::writeToMissingFolderFails()
{
    QTemporaryDir dir;
    const fs::path file = fs::path(dir.path().toStdString()) / "no/such/folder/task.json";
    const Expected<void> written = writeTask(everything(file.parent_path()), file);
    QVERIFY(!written);
    QCOMPARE(written.error().file, file.string());
    QVERIFY(written.error().message.starts_with("cannot write the task file"));
}

void TestTaskIo::readMissingFile()
{
    const fs::path file = kTestTasks / "does_not_exist.json";
    const Expected<Task> t = readTask(file);
    QVERIFY(!t);
    QCOMPARE(t.error().toString(), file.string() + ": task file not found");
}

void TestTaskIo::formatNumber_data()
{
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("text");
    QTest::newRow("zero") << 0.0 << "0";
    QTest::newRow("negative zero") << -0.0 << "0";
    QTest::newRow("integer") << 20000.0 << "20000";
    QTest::newRow("tenth") << 0.1 << "0.1";
    QTest::newRow("small") << 1e-4 << "0.0001";
    QTest::newRow("tiny") << 2.5e-9 << "2.5e-09";
    QTest::newRow("large") << 1e20 << "1e+20";
    QTest::newRow("third") << 1.0 / 3.0 << "0.3333333333333333";
}

void TestTaskIo::formatNumber()
{
    QFETCH(double, value);
    QFETCH(QString, text);
    QCOMPARE(QString::fromStdString(dexplan::formatNumber(value)), text);
    QCOMPARE(std::stod(text.toStdString()), value);
}

void TestTaskIo::degreesRoundTrip()
{
    // Whole and decimal degrees are written as such...
    QCOMPARE(formatDegrees(degToRad(45.0)), std::string("45"));
    QCOMPARE(formatDegrees(degToRad(11.5)), std::string("11.5"));
    QCOMPARE(formatDegrees(degToRad(-30.0)), std::string("-30"));
    QCOMPARE(formatDegrees(degToRad(0.1)), std::string("0.1"));
    QCOMPARE(formatDegrees(kPi), std::string("180"));
    // ...and every angle's text converts back to exactly the same radians.
    std::uint64_t state = 12345;
    int exact = 0;
    for (int i = 0; i < 2000; ++i) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const double rad = (static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5) * 2.0 * kPi;
        const double back = degToRad(std::stod(formatDegrees(rad)));
        exact += back == rad ? 1 : 0;
        QVERIFY(std::abs(back - rad) <= 4e-16 * std::abs(rad));
    }
    // Multiplying by π/180 misses some doubles, so not every angle has an exact text, but most do
    // (and every angle read from a file does: its degrees are one).
    QVERIFY2(exact >= 1700, qPrintable(QString::number(exact)));
    for (int d = -180; d <= 180; ++d)
        QCOMPARE(formatDegrees(degToRad(d)), std::to_string(d));
}

void TestTaskIo::gridCounts_data()
{
    QTest::addColumn<double>("lo");
    QTest::addColumn<double>("hi");
    QTest::addColumn<double>("step");
    QTest::addColumn<int>("count");
    QTest::newRow("paper x") << 0.024 << 0.074 << 0.005 << 11;
    QTest::newRow("paper y") << 0.04 << 0.067 << 0.005 << 6;
    QTest::newRow("paper z") << 0.173 << 0.19 << 0.005 << 4;
    QTest::newRow("degrees") << degToRad(-30) << degToRad(30) << degToRad(10) << 7;
    QTest::newRow("one value") << 0.5 << 0.5 << 0.1 << 1;
    QTest::newRow("step 0") << 0.0 << 0.0 << 0.0 << 1;
    QTest::newRow("workspace") << -1.5 << 1.5 << 0.05 << 61;
}

void TestTaskIo::gridCounts()
{
    QFETCH(double, lo);
    QFETCH(double, hi);
    QFETCH(double, step);
    QFETCH(int, count);
    QCOMPARE(int(gridCount(lo, hi, step)), count);
}

void TestTaskIo::regionPoseOrder()
{
    StartRegion r;
    r.min = Vec3(0.0, 0.0, 0.0);
    r.max = Vec3(0.1, 0.2, 0.0);
    r.step = Vec3(0.1, 0.1, 0.1);
    r.rpyMax = Vec3(0.0, 0.0, deg(90));
    r.rpyStep = Vec3(0.0, 0.0, deg(90));
    r.orientation = Vec3(deg(90), 0.0, 0.0);
    const std::vector<Pose> poses = regionPoses(r);
    QCOMPARE(poses.size(), std::size_t(2 * 3 * 2));
    // Orientations fastest, then x, then y.
    QVERIFY(poses[0].translation().isZero(0.0));
    QVERIFY(poses[1].translation().isZero(0.0));
    QVERIFY(poses[2].translation().isApprox(Vec3(0.1, 0.0, 0.0), 0.0));
    QVERIFY(poses[4].translation().isApprox(Vec3(0.0, 0.1, 0.0), 0.0));
    // R = R(orientation) R(rpy): the sampled yaw is about the object's own z, already rolled onto −y.
    QVERIFY(poses[0].linear().isApprox(rotationFromRpy(Vec3(deg(90), 0, 0)), 1e-15));
    QVERIFY((poses[1].linear() * Vec3::UnitX() - Vec3::UnitZ()).norm() < 1e-15);
    // An automatic region takes its box from the caller.
    r.automatic = true;
    QVERIFY(regionPoses(r).empty());
    const Eigen::AlignedBox3d box(Vec3(1, 1, 1), Vec3(1.1, 1, 1));
    QCOMPARE(regionPoses(r, &box).size(), std::size_t(2 * 2));
}

void TestTaskIo::externalForceAddsWeight()
{
    Task t;
    t.forceExt = Vec3(0.1, 0.0, 0.0);
    QVERIFY(t.externalForce(2.0) == t.forceExt);
    t.addWeight = true;
    t.gravity = 10.0;
    QVERIFY(t.externalForce(2.0).isApprox(Vec3(0.1, 0.0, -20.0), 0.0));
    t.declaredPlanar = true;
    QVERIFY(t.externalForce(2.0).isApprox(Vec3(0.1, -20.0, 0.0), 0.0));
}

QTEST_APPLESS_MAIN(TestTaskIo)
#include "tst_task_io.moc"

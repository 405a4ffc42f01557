#include "core/model/object_model.h"
#include "widgets/editors/task_document.h"
#include "widgets/scene/coin_nodes.h"
#include "widgets/scene/task_scene.h"

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoCone.h>
#include <Inventor/nodes/SoPointSet.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>

#include <QSignalSpy>
#include <QTest>

#include <cmath>

using namespace dexplan;
using namespace dexplan::ui;

namespace {

const char* const kTask = DEXPLAN_SAMPLES_DIR "/tasks/paper_problem1_2d.json";

int countTagged(SoNode* root, const std::string& prefix, int upTo = 1000)
{
    int n = 0;
    for (int i = 0; i < upTo; ++i) {
        SoSearchAction search;
        search.setName(SbName(coinName(prefix + std::to_string(i)).c_str()));
        search.apply(root);
        if (!search.getPath())
            break;
        ++n;
    }
    return n;
}

std::optional<SbBox3f> boundsOf(SoNode* root, const std::string& tag)
{
    SoSearchAction search;
    search.setName(SbName(coinName(tag).c_str()));
    search.apply(root);
    SoPath* path = search.getPath();
    if (!path)
        return std::nullopt;
    SoGetBoundingBoxAction bbox(SbViewportRegion(100, 100));
    bbox.apply(path);
    return bbox.getBoundingBox();
}

// Bounding box of what is shown (switches respected) of all nodes of a type.
int visibleCount(SoNode* root, SoType type)
{
    SoSearchAction search;
    search.setType(type);
    search.setInterest(SoSearchAction::ALL);
    search.setSearchingAll(false); // only what traversal reaches: switched-off layers are skipped
    search.apply(root);
    return search.getPaths().getLength();
}

} // namespace

class TestTaskScene : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void viaPointsAndWaypointsFollowTheTask_data();
    void viaPointsAndWaypointsFollowTheTask();
    void frictionConesHaveHalfAngleAtanMu_data();
    void frictionConesHaveHalfAngleAtanMu();
    void forceArrowScalesWithTheForce();
    void layersSwitchOnAndOff();
    void resultMarkersOnePerPosition();
    void candidateViewPosesObjectAtVia();

private:
    TaskDocument m_document;
};

void TestTaskScene::initTestCase()
{
    QVERIFY(m_document.open(kTask).has_value());
    QVERIFY2(m_document.hand() && m_document.object(), qPrintable(m_document.modelErrors()));
}

void TestTaskScene::viaPointsAndWaypointsFollowTheTask_data()
{
    QTest::addColumn<int>("viaPoints");
    QTest::addColumn<int>("waypoints");
    QTest::newRow("sample: 10 via, 1 waypoint") << 10 << 1;
    QTest::newRow("3 via, 2 waypoints") << 3 << 2;
    QTest::newRow("25 via, 3 waypoints") << 25 << 3;
}

void TestTaskScene::viaPointsAndWaypointsFollowTheTask()
{
    QFETCH(int, viaPoints);
    QFETCH(int, waypoints);
    Task task = m_document.task();
    task.viaPoints = viaPoints;
    task.waypoints.clear();
    for (int i = 1; i <= waypoints; ++i) {
        Motion w;
        w.dp = Vec3(0.1 * i, -0.2 * i, 0.0);
        task.waypoints.push_back(w);
    }
    TaskScene scene;
    scene.setModels(m_document.sharedHand(), m_document.sharedObject());
    scene.setTask(task);
    const Pose X = makePose(Vec3(0.05, 1.0, 0.0));
    scene.setObjectPose(X);
    QCOMPARE(countTagged(scene.root(), "via_"), viaPoints);
    QCOMPARE(countTagged(scene.root(), "waypoint_"), waypoints);
    for (int i = 0; i < waypoints; ++i) {
        const auto box = boundsOf(scene.root(), "waypoint_" + std::to_string(i));
        QVERIFY(box.has_value());
        const Vec3 expected = X.translation() + task.waypoints[std::size_t(i)].dp;
        QVERIFY2((fromSb(box->getCenter()) - expected).norm() < 1e-5,
                 qPrintable(QStringLiteral("waypoint %1").arg(i)));
    }
    // The last via point is the last waypoint.
    const auto last = boundsOf(scene.root(), "via_" + std::to_string(viaPoints - 1));
    QVERIFY((fromSb(last->getCenter()) - (X.translation() + task.waypoints.back().dp)).norm() < 1e-5);
}

void TestTaskScene::frictionConesHaveHalfAngleAtanMu_data()
{
    QTest::addColumn<double>("mu");
    QTest::newRow("0.5") << 0.5;
    QTest::newRow("0.2") << 0.2;
    QTest::newRow("1.0") << 1.0;
}

void TestTaskScene::frictionConesHaveHalfAngleAtanMu()
{
    QFETCH(double, mu);
    Task task = m_document.task();
    task.mu = mu;
    TaskScene scene;
    scene.setModels(m_document.sharedHand(), m_document.sharedObject());
    scene.setTask(task);
    const Pose X = makePose(Vec3(0, 1, 0));
    scene.setObjectPose(X);
    scene.setSelectedGrasp(0); // A: left at (-0.25, 0) pushing +x, right at (0.25, 0) pushing −x
    SoSearchAction search;
    search.setType(SoCone::getClassTypeId());
    search.setInterest(SoSearchAction::ALL);
    search.apply(scene.root());
    // Force arrow head plus one friction cone per contact.
    std::vector<SoPath*> cones;
    for (int i = 0; i < search.getPaths().getLength(); ++i) {
        auto* cone = static_cast<SoCone*>(search.getPaths()[i]->getTail());
        if (cone->parts.getValue() == SoCone::SIDES)
            cones.push_back(search.getPaths()[i]);
    }
    QCOMPARE(int(cones.size()), 2);
    for (SoPath* path : cones) {
        auto* cone = static_cast<SoCone*>(path->getTail());
        QVERIFY(std::abs(cone->bottomRadius.getValue() / cone->height.getValue() - mu) < 1e-5);
        SoGetBoundingBoxAction bbox(SbViewportRegion(100, 100));
        bbox.apply(path);
        const SbBox3f box = bbox.getBoundingBox();
        // Outside the object (|x| >= 0.25), touching it at the contact.
        const bool left = box.getCenter()[0] < 0;
        if (left)
            QVERIFY(std::abs(box.getMax()[0] + 0.25f) < 1e-4f);
        else
            QVERIFY(std::abs(box.getMin()[0] - 0.25f) < 1e-4f);
        QVERIFY(std::abs(box.getCenter()[1] - 1.0f) < 1e-4f);
    }
}

void TestTaskScene::forceArrowScalesWithTheForce()
{
    Task task = m_document.task();
    TaskScene scene;
    scene.setModels(m_document.sharedHand(), m_document.sharedObject());
    scene.setTask(task);
    scene.setObjectPose(makePose(Vec3(0, 1, 0)));
    const double scale = scene.forceScale();
    QVERIFY(scale > 0);
    auto arrow = boundsOf(scene.root(), "force");
    QVERIFY(arrow.has_value());
    // f = (0, −0.5): the arrow points down from the CM.
    QVERIFY(std::abs(arrow->getMax()[1] - 1.0f) < 1e-3f);
    QVERIFY(std::abs(arrow->getMin()[1] - float(1.0 - 0.5 * scale)) < 1e-3f);
    task.forceExt = Vec3(0, -1.0, 0);
    scene.setTask(task); // the scale stays, the arrow doubles
    QCOMPARE(scene.forceScale(), scale);
    arrow = boundsOf(scene.root(), "force");
    QVERIFY(std::abs(arrow->getMin()[1] - float(1.0 - 1.0 * scale)) < 1e-3f);
}

void TestTaskScene::layersSwitchOnAndOff()
{
    TaskScene scene;
    scene.setModels(m_document.sharedHand(), m_document.sharedObject());
    scene.setTask(m_document.task());
    scene.setSelectedGrasp(0);
    SceneLayers layers;
    layers.frictionCones = true;
    layers.pointShell = false;
    scene.setLayers(layers);
    const int withCones = visibleCount(scene.root(), SoCone::getClassTypeId());
    const int pointSets = visibleCount(scene.root(), SoPointSet::getClassTypeId());
    layers.frictionCones = false;
    layers.pointShell = true;
    scene.setLayers(layers);
    QCOMPARE(visibleCount(scene.root(), SoCone::getClassTypeId()), withCones - 2);
    QCOMPARE(visibleCount(scene.root(), SoPointSet::getClassTypeId()), pointSets + 1);
}

void TestTaskScene::resultMarkersOnePerPosition()
{
    TaskScene scene;
    scene.setModels(m_document.sharedHand(), m_document.sharedObject());
    PlanResult result;
    result.problem = 2;
    for (int i = 0; i < 6; ++i) {
        StartPoseResult pose;
        pose.X_HO = makePose(Vec3(0.1 * (i % 3), 1.0, 0), Vec3(0, 0, 0.1 * (i / 3)));
        pose.gridIndex = {i % 3, 0, 0};
        pose.bestPenalty = i == 4 ? 0.5 : (i == 1 ? 3.0 : std::numeric_limits<double>::infinity());
        result.poses.push_back(pose);
    }
    scene.setResultMarkers(&result);
    // Three positions; position 1 is best at pose 4 (0.5 < 3.0); positions 0 and 2 have no valid pose.
    QCOMPARE(scene.markerPose(0), 0);
    QCOMPARE(scene.markerPose(1), 4);
    QCOMPARE(scene.markerPose(2), 2);
    QCOMPARE(scene.markerPose(3), -1);
    scene.setResultMarkers(nullptr);
    QCOMPARE(scene.markerPose(0), -1);
}

void TestTaskScene::candidateViewPosesObjectAtVia()
{
    TaskScene scene;
    scene.setModels(m_document.sharedHand(), m_document.sharedObject());
    scene.setTask(m_document.task());
    CandidateResult candidate;
    for (int t = 0; t < 3; ++t) {
        ViaPointResult via;
        via.X_HO = makePose(Vec3(0, 1.0 - 0.1 * t, 0));
        candidate.via.push_back(via);
    }
    scene.showCandidate(&candidate, 2);
    const auto object = boundsOf(scene.root(), "object");
    QVERIFY(object.has_value());
    QVERIFY(std::abs(object->getCenter()[1] - 0.8f) < 1e-4f);
    scene.showCandidate(nullptr, 0);
    scene.setObjectPose(makePose(Vec3(0, 1.5, 0)));
    QVERIFY(std::abs(boundsOf(scene.root(), "object")->getCenter()[1] - 1.5f) < 1e-4f);
}

QTEST_GUILESS_MAIN(TestTaskScene)
#include "tst_task_scene.moc"

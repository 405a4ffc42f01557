#include "core/model/task.h"
#include "widgets/editors/task_commands.h"
#include "widgets/editors/task_document.h"

#include <QDir>
#include <QFile>
#include <QTest>
#include <QUndoStack>

#include <functional>
#include <numbers>

using namespace dexplan;
using namespace dexplan::ui;

namespace {

const char* const kTask = DEXPLAN_SAMPLES_DIR "/tasks/paper_problem1_2d.json";

using Factory = std::function<QUndoCommand*(TaskDocument*)>;
// What the command must have changed, checked after redo.
using Check = std::function<bool(const Task&)>;

struct Case {
    Factory make;
    Check changed;
};

std::vector<std::pair<const char*, Case>> cases()
{
    Motion w;
    w.dp = Vec3(0.1, -0.2, 0.0);
    w.dR = rotationFromRpy(Vec3(0, 0, 0.3));
    StartRegion region;
    region.min = Vec3(-0.5, 0.5, 0);
    region.max = Vec3(0.5, 1.5, 0);
    region.step = Vec3(0.1, 0.1, 0.1);
    region.rpyMin = Vec3(0, 0, -0.5);
    region.rpyMax = Vec3(0, 0, 0.5);
    region.rpyStep = Vec3(0, 0, 0.25);
    CandidateGrasp grasp{"Z", {{"left", Vec3(-0.25, 0.3, 0), Vec3(1, 0, 0)}, {"right", Vec3(0.25, 0.3, 0), std::nullopt}}};
    ObjectSpec object;
    object.kind = ObjectKind::Rectangle;
    object.size = Vec3(0.4, 0.8, 0.05);
    object.mass = 0.07;
    return {
        {"add waypoint at end", {[=](TaskDocument* d) { return new AddWaypointCommand(d, 1, w); },
                                 [=](const Task& t) { return t.waypoints.size() == 2 && t.waypoints[1].dp == w.dp; }}},
        {"add waypoint at front", {[=](TaskDocument* d) { return new AddWaypointCommand(d, 0, w); },
                                   [=](const Task& t) { return t.waypoints.size() == 2 && t.waypoints[0].dR == w.dR; }}},
        {"remove waypoint", {[](TaskDocument* d) { return new RemoveWaypointCommand(d, 0); },
                             [](const Task& t) { return t.waypoints.empty(); }}},
        {"move waypoint", {[=](TaskDocument* d) { return new SetWaypointCommand(d, 0, w); },
                           [=](const Task& t) { return t.waypoints[0].dp == w.dp && t.waypoints[0].dR == w.dR; }}},
        {"via points", {[](TaskDocument* d) { return new SetViaPointsCommand(d, 25); },
                        [](const Task& t) { return t.viaPoints == 25; }}},
        {"load", {[](TaskDocument* d) { return new SetLoadCommand(d, Load{Vec3(0.1, -0.7, 0), Vec3(0, 0, 0.01), true}); },
                  [](const Task& t) { return t.forceExt == Vec3(0.1, -0.7, 0) && t.torqueExt.z() == 0.01 && t.addWeight; }}},
        {"problem", {[](TaskDocument* d) { return new SetProblemCommand(d, 3); },
                     [](const Task& t) { return t.problem == 3; }}},
        {"fingers", {[](TaskDocument* d) { return new SetFingersCommand(d, {"right", "left"}); },
                     [](const Task& t) { return t.fingers == std::vector<std::string>{"right", "left"}; }}},
        {"friction", {[](TaskDocument* d) { return new SetFrictionCommand(d, Friction{0.8, 4}); },
                      [](const Task& t) { return t.mu == 0.8 && t.coneEdges == 4; }}},
        {"force model", {[](TaskDocument* d) { return new SetForceModelCommand(d, ForceModel::Friction); },
                         [](const Task& t) { return t.forceModel == ForceModel::Friction; }}},
        {"penalty parameters", {[](TaskDocument* d) { return new SetPenaltyParametersCommand(d, {5.0, 20.0, 0.3}); },
                                [](const Task& t) { return t.lambdaQ == 5.0 && t.lambdaA == 20.0 && t.torqueScale == 0.3; }}},
        {"planner settings", {[](TaskDocument* d) { return new SetPlannerSettingsCommand(d, {0.02, 7, 1e-3}); },
                              [](const Task& t) { return t.mapResolution == 0.02 && t.topK == 7 && t.collisionTolerance == 1e-3; }}},
        {"start region", {[=](TaskDocument* d) { return new SetStartRegionCommand(d, region); },
                          [=](const Task& t) { return t.region == region; }}},
        {"add start pose", {[](TaskDocument* d) { return new AddStartPoseCommand(d, makePose(Vec3(0.1, 2, 0))); },
                            [](const Task& t) { return t.startPoses.size() == 10 && t.startPoses.back().translation().y() == 2; }}},
        {"remove start pose", {[](TaskDocument* d) { return new RemoveStartPoseCommand(d, 4); },
                               [](const Task& t) { return t.startPoses.size() == 8; }}},
        {"change start pose", {[](TaskDocument* d) { return new SetStartPoseCommand(d, 2, makePose(Vec3(0.3, 1, 0), Vec3(0, 0, 1))); },
                               [](const Task& t) { return t.startPoses[2].translation().x() == 0.3; }}},
        {"add grasp", {[=](TaskDocument* d) { return new AddGraspCommand(d, grasp); },
                       [=](const Task& t) { return t.grasps.size() == 9 && t.grasps.back() == grasp; }}},
        {"remove grasp", {[](TaskDocument* d) { return new RemoveGraspCommand(d, 0); },
                          [](const Task& t) { return t.grasps.size() == 7 && t.grasps[0].name == "B"; }}},
        {"set grasp contact", {[](TaskDocument* d) {
                                   return new SetGraspCommand(d, 1, withContact(d->task().grasps[1],
                                                                                {"right", Vec3(0.25, 0.4, 0), Vec3(-1, 0, 0)}));
                               },
                               [](const Task& t) { return t.grasps[1].contacts[1].point.y() == 0.4; }}},
        {"grasp enumeration", {[](TaskDocument* d) { return new SetGraspEnumerationCommand(d, {true, 3}); },
                               [](const Task& t) { return t.enumerateGrasps && t.graspStride == 3; }}},
        {"task info", {[](TaskDocument* d) { return new SetTaskInfoCommand(d, {"renamed", "new words"}); },
                       [](const Task& t) { return t.name == "renamed" && t.description == "new words"; }}},
        {"object", {[=](TaskDocument* d) { return new SetObjectCommand(d, object); },
                    [=](const Task& t) { return t.object == object; }}},
        {"hand", {[](TaskDocument* d) {
                      return new SetHandCommand(d, {DEXPLAN_SAMPLES_DIR "/hands/planar2d_r01/planar2d_r01.profile.json",
                                                    {"left", "right"}, true});
                  },
                  [](const Task& t) { return t.handProfile.filename() == "planar2d_r01.profile.json"; }}},
    };
}

} // namespace

class TestTaskCommands : public QObject {
    Q_OBJECT
private slots:
    void doUndoRedoRestoreTheExactTask_data();
    void doUndoRedoRestoreTheExactTask();
    void spinBoxEditsMergeIntoOneStep();
    void mergingBackToTheStartIsNoStep();
    void objectAndHandEditsReloadModels();
    void modifiedFollowsTheCleanState();
};

void TestTaskCommands::doUndoRedoRestoreTheExactTask_data()
{
    QTest::addColumn<int>("index");
    const auto all = cases();
    for (std::size_t i = 0; i < all.size(); ++i)
        QTest::newRow(all[i].first) << int(i);
}

void TestTaskCommands::doUndoRedoRestoreTheExactTask()
{
    QFETCH(int, index);
    const Case c = cases()[std::size_t(index)].second;
    TaskDocument document;
    QVERIFY(document.open(kTask).has_value());
    const Task original = document.task();
    QVERIFY(!document.isModified());

    document.undoStack()->push(c.make(&document));
    const Task after = document.task();
    QVERIFY(!(after == original));
    QVERIFY(c.changed(after));
    QVERIFY(document.isModified());

    document.undoStack()->undo();
    QVERIFY(document.task() == original);
    QVERIFY(!document.isModified());

    document.undoStack()->redo();
    QVERIFY(document.task() == after);
    document.undoStack()->undo();
    QVERIFY(document.task() == original);
}

void TestTaskCommands::spinBoxEditsMergeIntoOneStep()
{
    TaskDocument document;
    QVERIFY(document.open(kTask).has_value());
    const Task original = document.task();
    document.undoStack()->push(new SetFrictionCommand(&document, {0.6, 2}));
    document.undoStack()->push(new SetFrictionCommand(&document, {0.7, 2}));
    document.undoStack()->push(new SetFrictionCommand(&document, {0.9, 2}));
    QCOMPARE(document.undoStack()->count(), 1);
    QCOMPARE(document.task().mu, 0.9);
    document.undoStack()->undo();
    QVERIFY(document.task() == original);
    // A different kind of edit in between starts a new step.
    document.undoStack()->push(new SetFrictionCommand(&document, {0.6, 2}));
    document.undoStack()->push(new SetViaPointsCommand(&document, 12));
    document.undoStack()->push(new SetFrictionCommand(&document, {0.7, 2}));
    QCOMPARE(document.undoStack()->count(), 3);
}

void TestTaskCommands::mergingBackToTheStartIsNoStep()
{
    TaskDocument document;
    QVERIFY(document.open(kTask).has_value());
    document.undoStack()->push(new SetViaPointsCommand(&document, 11));
    document.undoStack()->push(new SetViaPointsCommand(&document, 10)); // the file's value
    QCOMPARE(document.undoStack()->count(), 0);
    QVERIFY(!document.isModified());
}

void TestTaskCommands::objectAndHandEditsReloadModels()
{
    TaskDocument document;
    QVERIFY(document.open(kTask).has_value());
    QVERIFY2(document.hand() && document.object(), qPrintable(document.modelErrors()));
    QCOMPARE(document.object()->mass(), 0.05);
    ObjectSpec spec = document.task().object;
    spec.mass = 0.2;
    document.undoStack()->push(new SetObjectCommand(&document, spec));
    QCOMPARE(document.object()->mass(), 0.2);
    document.undoStack()->undo();
    QCOMPARE(document.object()->mass(), 0.05);

    // A missing profile: no hand, and an error that names the file.
    document.undoStack()->push(new SetHandCommand(&document, {"/nonexistent/hand.profile.json", {"a"}, false}));
    QVERIFY(!document.hand());
    QVERIFY(document.modelErrors().contains(QStringLiteral("hand.profile.json")));
    document.undoStack()->undo();
    QVERIFY(document.hand());
    QVERIFY(document.modelErrors().isEmpty());
}

void TestTaskCommands::modifiedFollowsTheCleanState()
{
    TaskDocument document;
    QVERIFY(document.open(kTask).has_value());
    QVERIFY(!document.isModified());
    document.undoStack()->push(new SetProblemCommand(&document, 2));
    QVERIFY(document.isModified());
    document.undoStack()->undo();
    QVERIFY(!document.isModified());
    document.undoStack()->redo();
    document.undoStack()->undo();
    document.undoStack()->push(new SetFrictionCommand(&document, {0.35, 2}));
    QVERIFY(document.isModified());
    const QString file = QDir::temp().filePath(QStringLiteral("dexplan_tst_task_commands.json"));
    QVERIFY(document.save(file.toStdString()).has_value());
    QVERIFY(!document.isModified());
    QCOMPARE(QString::fromStdString(document.filePath().string()), file);
    auto back = readTask(file.toStdString());
    QVERIFY(back.has_value());
    QVERIFY(*back == document.task());
    QFile::remove(file);
}

QTEST_GUILESS_MAIN(TestTaskCommands)
#include "tst_task_commands.moc"

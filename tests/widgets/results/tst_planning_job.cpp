#include "core/model/task.h"
#include "core/planning/planner.h"
#include "widgets/jobs/planning_job.h"
#include "widgets/results/via_point_table_model.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QPointer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <memory>

using namespace dexplan;
using namespace dexplan::ui;

namespace {

const QString kProblem1 = QStringLiteral(DEXPLAN_SAMPLES_DIR "/tasks/paper_problem1_2d.json");
const QString kProblem3 = QStringLiteral(DEXPLAN_SAMPLES_DIR "/tasks/paper_problem3_2d.json");

/// Reads a sample task, or explains why not.
std::optional<Task> sampleTask(const QString& file, QString* why)
{
    if (!QFileInfo::exists(file)) {
        *why = QStringLiteral("sample task missing: ") + file;
        return std::nullopt;
    }
    auto task = readTask(file.toStdString());
    if (!task) {
        *why = QString::fromStdString(task.error().toString());
        return std::nullopt;
    }
    return *task;
}

/// The Problem 1 sample turned into a Problem 2 search over a large start region: long enough
/// (many seconds) to be cancelled or destroyed in the middle.
Task longTask(const Task& problem1)
{
    Task t = problem1;
    t.problem = 2;
    t.startPoses.clear();
    t.grasps.resize(std::min<std::size_t>(t.grasps.size(), 5));
    t.region.automatic = false;
    t.region.min = Vec3(-1.0, 0.3, 0.0);
    t.region.max = Vec3(1.0, 2.3, 0.0);
    t.region.step = Vec3(0.05, 0.05, 0.05);
    t.region.rpyMin = Vec3(0, 0, -1.5);
    t.region.rpyMax = Vec3(0, 0, 1.5);
    t.region.rpyStep = Vec3(0, 0, 0.1);
    t.viaPoints = 40;
    return t;
}

/// Waits until the job has emitted one of its final signals.
bool waitForEnd(PlanningJob& job, int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    while (job.isRunning() && timer.elapsed() < timeoutMs)
        QTest::qWait(10);
    return !job.isRunning();
}

} // namespace

class TestPlanningJob : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void runsSampleTask_data();
    void runsSampleTask();
    void runsLoadedTask();
    void refusesSecondStart();
    void cancelIsQuickAndPartial();
    void failingTaskReportsError_data();
    void failingTaskReportsError();
    void hugeSearchRefusedBeforeTheMaps_data();
    void hugeSearchRefusedBeforeTheMaps();
    void destroyingRunningJobIsSafe();
    void stageNamesAreReadable_data();
    void stageNamesAreReadable();
};

void TestPlanningJob::initTestCase()
{
    // Keep the map cache of the tests out of the user's cache folder.
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(PlanningJob::defaultCacheDir().endsWith(QStringLiteral("/maps")));
}

void TestPlanningJob::runsSampleTask_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("problem");
    QTest::newRow("paper problem 1, 2-D") << kProblem1 << 1;
}

void TestPlanningJob::runsSampleTask()
{
    QFETCH(QString, file);
    QFETCH(int, problem);
    QString why;
    const auto task = sampleTask(file, &why);
    if (!task)
        QSKIP(qPrintable(why));
    PlanningJob job;
    QStringList events;
    std::shared_ptr<const PlanResult> result;
    connect(&job, &PlanningJob::progress, this, [&](const QString& stage, double fraction, double) {
        QVERIFY(!stage.isEmpty());
        QVERIFY(fraction >= 0.0 && fraction <= 1.0);
        events << QStringLiteral("progress");
    });
    connect(&job, &PlanningJob::finished, this, [&](std::shared_ptr<const PlanResult> r) {
        events << QStringLiteral("finished");
        result = std::move(r);
    });
    connect(&job, &PlanningJob::failed, this, [&](const QString& m) { events << QStringLiteral("failed: ") + m; });
    connect(&job, &PlanningJob::cancelled, this, [&](auto) { events << QStringLiteral("cancelled"); });
    QVERIFY(job.start(*task));
    QVERIFY(job.isRunning());
    QVERIFY(waitForEnd(job, 240'000));
    QVERIFY2(!events.isEmpty() && events.last() == QStringLiteral("finished"), qPrintable(events.join(QLatin1Char('\n'))));
    QCOMPARE(events.count(QStringLiteral("finished")), 1);
    QVERIFY(events.count(QStringLiteral("progress")) >= 1);
    QCOMPARE(events.first(), QStringLiteral("progress"));
    QVERIFY(result);
    QCOMPARE(result->problem, problem);
    QVERIFY(!result->partial);
    QCOMPARE(result->poses.size(), task->startPoses.size());
    QVERIFY(!result->candidates.empty());
    QVERIFY(!job.isRunning());
    // The loaded task comes with the result: the hand's torque limits (1 N·m per joint) for the tables.
    QVERIFY(job.loadedTask());
    const auto limits = ViaPointTableModel::torqueLimitsOf(*job.loadedTask()->hand, job.loadedTask()->fingers);
    QCOMPARE(limits.size(), task->fingers.size());
    for (const auto& finger : limits)
        QCOMPARE(finger, std::vector<double>({1.0, 1.0}));
}

void TestPlanningJob::runsLoadedTask()
{
    if (!QFileInfo::exists(kProblem1))
        QSKIP("sample task missing");
    auto loaded = loadTask(kProblem1.toStdString());
    QVERIFY2(loaded, loaded ? "" : loaded.error().toString().c_str());
    auto shared = std::make_shared<const LoadedTask>(std::move(*loaded));
    PlanningJob job;
    QSignalSpy finished(&job, &PlanningJob::finished);
    QSignalSpy failed(&job, &PlanningJob::failed);
    QVERIFY(!job.start(std::shared_ptr<const LoadedTask>()));
    QVERIFY(job.start(shared));
    QVERIFY(waitForEnd(job, 240'000));
    QCOMPARE(failed.count(), 0);
    QCOMPARE(finished.count(), 1);
    const auto result = finished.at(0).at(0).value<std::shared_ptr<const PlanResult>>();
    QVERIFY(result);
    QCOMPARE(result->poses.size(), shared->task->startPoses.size());
}

void TestPlanningJob::refusesSecondStart()
{
    QString why;
    const auto task = sampleTask(kProblem1, &why);
    if (!task)
        QSKIP(qPrintable(why));
    PlanningJob job;
    QSignalSpy finished(&job, &PlanningJob::finished);
    QSignalSpy cancelled(&job, &PlanningJob::cancelled);
    QVERIFY(job.start(longTask(*task)));
    QVERIFY(!job.start(*task));
    job.cancel();
    QVERIFY(waitForEnd(job, 10'000));
    QCOMPARE(finished.count() + cancelled.count(), 1);
    // Once ended, it starts again.
    QVERIFY(job.start(*task));
    QVERIFY(waitForEnd(job, 240'000));
    QCOMPARE(finished.count() + cancelled.count(), 2);
}

void TestPlanningJob::cancelIsQuickAndPartial()
{
    QString why;
    const auto task = sampleTask(kProblem1, &why);
    if (!task)
        QSKIP(qPrintable(why));
    PlanningJob job;
    QSignalSpy progress(&job, &PlanningJob::progress);
    QSignalSpy finished(&job, &PlanningJob::finished);
    QSignalSpy cancelled(&job, &PlanningJob::cancelled);
    QSignalSpy failed(&job, &PlanningJob::failed);
    QVERIFY(job.start(longTask(*task)));
    // Let it get into planning.
    QElapsedTimer untilPlanning;
    untilPlanning.start();
    while (untilPlanning.elapsed() < 60'000 && job.isRunning()
           && (progress.isEmpty() || progress.last().at(0).toString() != PlanningJob::stageText(QStringLiteral("planning"))))
        QTest::qWait(10);
    QTest::qWait(200);
    QVERIFY2(job.isRunning(), qPrintable(QStringLiteral("the long task ended before it could be cancelled: %1")
                                             .arg(failed.isEmpty() ? QStringLiteral("finished") : failed.at(0).at(0).toString())));
    QElapsedTimer timer;
    timer.start();
    job.cancel();
    QVERIFY(cancelled.wait(1000) || cancelled.count() == 1);
    QVERIFY2(timer.elapsed() < 1000, qPrintable(QString::number(timer.elapsed())));
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(finished.count(), 0);
    QCOMPARE(failed.count(), 0);
    QVERIFY(!job.isRunning());
    const auto partial = cancelled.at(0).at(0).value<std::shared_ptr<const PlanResult>>();
    QVERIFY(partial);
    QVERIFY(partial->partial);
    QCOMPARE(partial->problem, 2);
}

void TestPlanningJob::failingTaskReportsError_data()
{
    QTest::addColumn<QString>("breakWhat");
    QTest::addColumn<QString>("expectedInMessage");
    QTest::newRow("missing hand profile") << QStringLiteral("hand") << QStringLiteral("no_such_hand.profile.json");
    QTest::newRow("unknown finger") << QStringLiteral("finger") << QStringLiteral("pinky");
}

void TestPlanningJob::failingTaskReportsError()
{
    QFETCH(QString, breakWhat);
    QFETCH(QString, expectedInMessage);
    QString why;
    auto task = sampleTask(kProblem1, &why);
    if (!task)
        QSKIP(qPrintable(why));
    if (breakWhat == QLatin1String("hand"))
        task->handProfile = task->handProfile.parent_path() / "no_such_hand.profile.json";
    else
        task->fingers = {"left", "pinky"};
    PlanningJob job;
    QSignalSpy finished(&job, &PlanningJob::finished);
    QSignalSpy failed(&job, &PlanningJob::failed);
    QVERIFY(job.start(*task));
    QVERIFY(failed.wait(30'000));
    QCOMPARE(failed.count(), 1);
    QCOMPARE(finished.count(), 0);
    const QString message = failed.at(0).at(0).toString();
    QVERIFY2(message.contains(expectedInMessage), qPrintable(message));
    QVERIFY2(message.size() > expectedInMessage.size() + 10, qPrintable(message)); // says what is wrong
    QVERIFY(!job.isRunning());
}

void TestPlanningJob::hugeSearchRefusedBeforeTheMaps_data()
{
    QTest::addColumn<double>("mapResolution");
    QTest::addColumn<double>("step");
    QTest::addColumn<QString>("expected"); // the message after the task file's name
    QTest::newRow("1 µm map resolution") << 1e-6 << 0.5
                                         << QStringLiteral(": planner.map_resolution: a map resolution of 1e-06 m gives");
    QTest::newRow("automatic region with a 10 µm step")
        << 0.002 << 1e-5 << QStringLiteral(": problem.region: the automatic region gives a search of about");
}

void TestPlanningJob::hugeSearchRefusedBeforeTheMaps()
{
    // As the command line refuses them: at once, before any map is built, naming the file and the field.
    QFETCH(double, mapResolution);
    QFETCH(double, step);
    QFETCH(QString, expected);
    QString why;
    auto task = sampleTask(kProblem3, &why);
    if (!task)
        QSKIP(qPrintable(why));
    task->region.automatic = true;
    task->region.step = Vec3(step, step, 0.0);
    task->mapResolution = mapResolution;
    const std::filesystem::path file = "/tasks/unsaved_edit.json";
    PlanningJob job;
    QSignalSpy progress(&job, &PlanningJob::progress);
    QSignalSpy failed(&job, &PlanningJob::failed);
    QSignalSpy finished(&job, &PlanningJob::finished);
    QElapsedTimer timer;
    timer.start();
    QVERIFY(job.start(*task, file));
    QVERIFY(failed.wait(30'000));
    QVERIFY2(timer.elapsed() < 10'000, qPrintable(QString::number(timer.elapsed())));
    QCOMPARE(finished.count(), 0);
    const QString message = failed.at(0).at(0).toString();
    QVERIFY2(message.startsWith(QString::fromStdString(file.string()) + expected), qPrintable(message));
    for (const QList<QVariant>& p : progress)
        QVERIFY2(p.at(0).toString() != PlanningJob::stageText(QStringLiteral("maps")), "maps were built first");
}

void TestPlanningJob::destroyingRunningJobIsSafe()
{
    QString why;
    const auto task = sampleTask(kProblem1, &why);
    if (!task)
        QSKIP(qPrintable(why));
    auto* job = new PlanningJob;
    QPointer<PlanningJob> guard(job);
    int signalsDuringDelete = 0;
    QVERIFY(job->start(longTask(*task)));
    QTest::qWait(300);
    QVERIFY(job->isRunning());
    connect(job, &PlanningJob::finished, this, [&] { ++signalsDuringDelete; });
    connect(job, &PlanningJob::cancelled, this, [&] { ++signalsDuringDelete; });
    connect(job, &PlanningJob::failed, this, [&] { ++signalsDuringDelete; });
    QElapsedTimer timer;
    timer.start();
    delete job; // cancels and waits for the worker
    QVERIFY(guard.isNull());
    QVERIFY2(timer.elapsed() < 2000, qPrintable(QString::number(timer.elapsed())));
    QCOMPARE(signalsDuringDelete, 0); // a dying job tells no one
    QTest::qWait(200); // events the worker posted to the dead job must be dropped, not delivered
    // The worker thread is gone too: a new job runs at once.
    PlanningJob next;
    QSignalSpy failed(&next, &PlanningJob::failed);
    Task broken = *task;
    broken.fingers = {"pinky"};
    QVERIFY(next.start(broken));
    QVERIFY(failed.wait(30'000));
}

void TestPlanningJob::stageNamesAreReadable_data()
{
    QTest::addColumn<QString>("stage");
    QTest::addColumn<QString>("text");
    QTest::newRow("planning") << QStringLiteral("planning") << QStringLiteral("Planning");
    QTest::newRow("loading") << QStringLiteral("loading") << QStringLiteral("Loading the hand and the object");
    QTest::newRow("unknown, capitalised") << QStringLiteral("reachability map") << QStringLiteral("Reachability map");
    QTest::newRow("empty") << QString() << QString();
}

void TestPlanningJob::stageNamesAreReadable()
{
    QFETCH(QString, stage);
    QFETCH(QString, text);
    QCOMPARE(PlanningJob::stageText(stage), text);
}

QTEST_MAIN(TestPlanningJob)
#include "tst_planning_job.moc"

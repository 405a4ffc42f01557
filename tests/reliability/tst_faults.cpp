// Faults: runs stopped at random moments (map building and each of the three problems), map caches
// that are damaged or cannot be written (through dexplan-cli, which must still succeed), and
// results that must not depend on the thread count, the run or where the maps came from.

#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "core/model/task.h"
#include "core/planning/planner.h"
#include "core/planning/result_io.h"
#include "tests/reliability/cli_runner.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <random>
#include <thread>
#include <unistd.h>

using namespace dexplan;
using reliability::CliRun;
using reliability::runCli;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

const fs::path kTasks = fs::path(DEXPLAN_SAMPLES_DIR) / "tasks";

#ifdef DEXPLAN_TEST_SANITIZED
constexpr int kRoundScale = 5;          // sanitized builds run 5 times fewer rounds
constexpr double kStopLatencyLimit = 5.0;
#else
constexpr int kRoundScale = 1;
constexpr double kStopLatencyLimit = 1.0; // s from cancel() to the planner's return
#endif

/// A sample task made small enough to run many times.
Task smallTask(const std::string& name)
{
    auto read = readTask(kTasks / name);
    if (!read)
        qFatal("%s", read.error().toString().c_str());
    Task t = *read;
    if (t.problem == 1) {
        // The three start poses at y = 1 (each with the eight grasps A-H).
        std::vector<Pose> poses;
        for (const Pose& X : t.startPoses)
            if (std::abs(X.translation().y() - 1.0) < 1e-9)
                poses.push_back(X);
        t.startPoses = poses;
    } else if (t.problem == 2) {
        // A 3 × 2 × 2 block of the paper's box, two orientations about z.
        t.region.max = t.region.min + Vec3(2.0 * t.region.step.x(), t.region.step.y(), t.region.step.z());
        t.region.rpyMin = Vec3(0, 0, -10 * M_PI / 180);
        t.region.rpyMax = Vec3::Zero();
        t.region.rpyStep = Vec3(0, 0, 10 * M_PI / 180);
        t.mapResolution = std::max(t.mapResolution, 0.004);
    } else if (t.planar()) {
        t.region.step = Vec3(0.25, 0.25, 0.05);
        t.object.spacing = std::max(t.object.spacing, 0.05);
        t.viaPoints = std::min(t.viaPoints, 6);
    }
    return t;
}

struct Prepared {
    LoadedTask loaded;
    std::shared_ptr<const HandMaps> maps;
};

Prepared prepare(const Task& task)
{
    auto loaded = loadTask(task);
    if (!loaded)
        qFatal("%s", loaded.error().toString().c_str());
    Prepared p{std::move(*loaded), nullptr};
    auto maps = prepareMaps(p.loaded, PlanOptions{}, StopCondition{}, {});
    if (!maps)
        qFatal("%s", maps.error().toString().c_str());
    p.maps = *maps;
    return p;
}

/// What is inconsistent in a (possibly partial) result; empty if nothing.
QString inconsistency(const PlanResult& r, bool stopRequested)
{
    if (r.partial && !stopRequested)
        return "marked partial, but nothing asked it to stop";
    const long long candidates = static_cast<long long>(r.candidates.size());
    long long evaluated = 0;
    for (std::size_t i = 0; i < r.poses.size(); ++i) {
        const StartPoseResult& p = r.poses[i];
        const QString at = QString("start pose %1: ").arg(p.index);
        if (!p.evaluated) {
            if (!r.partial)
                return at + "not evaluated in a complete result";
            // Blank, whether the stop came before it or part-way through it.
            if (p.set != PoseSet::X || p.bestCandidate != -1 || std::isfinite(p.bestPenalty) || p.validCandidates != 0
                || p.evaluatedCandidates != 0 || p.rejection != Rejection::None || p.rejectedAtVia != -1
                || !p.detail.empty())
                return at + QString("not evaluated, yet set %1, best candidate %2, best P %3, %4 of %5 candidates valid, "
                                    "rejection %6 at via %7 (%8)")
                                .arg(poseSetId(p.set))
                                .arg(p.bestCandidate)
                                .arg(p.bestPenalty)
                                .arg(p.validCandidates)
                                .arg(p.evaluatedCandidates)
                                .arg(rejectionId(p.rejection))
                                .arg(p.rejectedAtVia)
                                .arg(QString::fromStdString(p.detail));
            continue;
        }
        evaluated += p.evaluatedCandidates;
        const bool final = p.set == PoseSet::XFinal;
        if (final != (p.bestCandidate >= 0) || final != (p.validCandidates > 0))
            return at + QString("set %1 with best candidate %2 and %3 valid candidates")
                            .arg(poseSetId(p.set))
                            .arg(p.bestCandidate)
                            .arg(p.validCandidates);
        if (p.validCandidates > p.evaluatedCandidates)
            return at + "more valid candidates than evaluated ones";
        if (p.bestCandidate >= candidates)
            return at + "best candidate out of range";
        if (final) {
            const CandidateResult& c = r.candidates[static_cast<std::size_t>(p.bestCandidate)];
            if (c.startPose != static_cast<int>(i) || !c.valid() || c.penalty() != p.bestPenalty)
                return at + "its best candidate belongs to another pose, is invalid or has another P";
        } else if (std::isfinite(p.bestPenalty)) {
            return at + "a best P without a valid candidate";
        }
    }
    for (const CandidateResult& c : r.candidates) {
        if (c.startPose < 0 || c.startPose >= static_cast<int>(r.poses.size()))
            return "a candidate of no start pose";
        if (!r.poses[static_cast<std::size_t>(c.startPose)].evaluated)
            return QString("a candidate of start pose %1, which was not evaluated").arg(c.startPose);
    }
    // The run's counts are those of its evaluated poses: each evaluated candidate once, by its reason.
    long long byReason = 0;
    for (const long long n : r.rejections)
        byReason += n;
    if (r.evaluations != evaluated || byReason != evaluated)
        return QString("%1 candidates evaluated, %2 counted by reason, but the evaluated poses have %3")
            .arg(r.evaluations)
            .arg(byReason)
            .arg(evaluated);
    if (r.bestPose >= 0) {
        const double best = r.poses[static_cast<std::size_t>(r.bestPose)].bestPenalty;
        for (const StartPoseResult& p : r.poses)
            if (p.bestPenalty < best)
                return "the best pose is not the one with the lowest P";
    }
    return {};
}

/// A progress sink that checks what it is told: fractions in [0, 1], done <= total.
struct CheckedProgress {
    std::mutex mutex;
    QString problem;
    ProgressSink sink()
    {
        return [this](const Progress& p) {
            std::lock_guard lock(mutex);
            if (problem.isEmpty() && (!(p.fraction >= 0.0 && p.fraction <= 1.0) || (p.total > 0 && p.done > p.total)))
                problem = QString("progress %1: fraction %2, %3 of %4")
                              .arg(QString::fromStdString(p.stage))
                              .arg(p.fraction)
                              .arg(p.done)
                              .arg(p.total);
        };
    }
};

/// Cancels a stop condition after a delay, from its own thread, and says when it did.
class Canceller {
public:
    Canceller(const StopCondition& stop, std::chrono::microseconds delay)
        : m_thread([this, stop, delay] {
              std::this_thread::sleep_for(delay);
              m_at.store(Clock::now().time_since_epoch().count());
              stop.cancel();
          })
    {
    }
    /// Waits for the cancel; the seconds from it to `returned` (negative if the work returned first).
    double latency(Clock::time_point returned)
    {
        m_thread.join();
        return std::chrono::duration<double>(returned - Clock::time_point(Clock::duration(m_at.load()))).count();
    }

private:
    std::atomic<Clock::rep> m_at{0};
    std::jthread m_thread;
};

QByteArray readBytes(const QString& file)
{
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeBytes(const QString& file, const QByteArray& bytes)
{
    QFile f(file);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(file));
}

/// FNV-1a, 64 bits: the map cache's checksum, so that a test can damage a file and keep it valid.
quint64 fnv1a(const char* data, qsizetype n)
{
    quint64 h = 1469598103934665603ull;
    for (qsizetype i = 0; i < n; ++i)
        h = (h ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
    return h;
}

void resealCache(QByteArray& bytes)
{
    const quint64 sum = fnv1a(bytes.constData(), bytes.size() - 8);
    std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
}

/// A sample task file reduced as smallTask() does, written with absolute paths into dir.
QString writeSmallTaskFile(const QString& sample, const QString& dir, double mapResolution = 0.0)
{
    QJsonObject t = QJsonDocument::fromJson(readBytes(QString::fromStdString((kTasks / sample.toStdString()).string()))).object();
    QJsonObject hand = t["hand"].toObject();
    hand["profile"] = QDir::cleanPath(QString::fromStdString(kTasks.string()) + "/" + hand["profile"].toString());
    t["hand"] = hand;
    QJsonObject problem = t["problem"].toObject();
    QJsonObject planner = t["planner"].toObject();
    if (problem["type"].toInt() == 1) {
        QJsonArray poses;
        for (const QJsonValue& p : problem["start_poses"].toArray())
            if (p.toObject()["position"].toArray()[1].toDouble() == 1.0)
                poses.append(p);
        problem["start_poses"] = poses;
    } else if (problem["type"].toInt() == 2) {
        QJsonObject region = problem["region"].toObject();
        const QJsonArray min = region["min"].toArray(), step = region["step"].toArray();
        region["max"] = QJsonArray{min[0].toDouble() + 2 * step[0].toDouble(), min[1].toDouble() + step[1].toDouble(),
                                   min[2].toDouble() + step[2].toDouble()};
        region["rpy_min_deg"] = QJsonArray{0, 0, -10};
        region["rpy_max_deg"] = QJsonArray{0, 0, 0};
        region["rpy_step_deg"] = QJsonArray{0, 0, 10};
        problem["region"] = region;
        planner["map_resolution"] = std::max(planner["map_resolution"].toDouble(), 0.004);
    } else {
        QJsonObject region = problem["region"].toObject();
        region["step"] = QJsonArray{0.25, 0.25, 0.05};
        problem["region"] = region;
        QJsonObject object = t["object"].toObject();
        object["spacing"] = std::max(object["spacing"].toDouble(), 0.05);
        t["object"] = object;
        QJsonObject motion = t["motion"].toObject();
        motion["via_points"] = std::min(motion["via_points"].toInt(), 6);
        t["motion"] = motion;
    }
    if (mapResolution > 0.0)
        planner["map_resolution"] = mapResolution;
    t["problem"] = problem;
    t["planner"] = planner;
    const QString file = dir + "/" + QString(sample).replace(".json", mapResolution > 0 ? "_other_maps.json" : "_small.json");
    writeBytes(file, QJsonDocument(t).toJson());
    return file;
}

QStringList warningLines(const QByteArray& err)
{
    QStringList lines;
    for (const QByteArray& line : err.split('\n'))
        if (line.startsWith("warning: "))
            lines << QString::fromUtf8(line.mid(9));
    return lines;
}

} // namespace

class TestFaults : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void cancelAtRandomMoments_data();
    void cancelAtRandomMoments();
    void cancelMapBuilding();
    void cacheFaultsThroughTheCli_data();
    void cacheFaultsThroughTheCli();
    void identicalFilesAcrossThreadsRunsAndCaches_data();
    void identicalFilesAcrossThreadsRunsAndCaches();
    void cleanupTestCase();

private:
    QTemporaryDir m_dir;
    QString m_cacheTask;      ///< the small Problem 1 task the cache faults run
    QByteArray m_cacheResult; ///< its result file without a cache
    QByteArray m_goodCache;   ///< its map cache file
    QString m_cacheName;      ///< the cache file's name
    QByteArray m_otherCache;  ///< a valid cache file of other map settings
    int m_rounds = 0;
    double m_worstLatency = 0.0;
};

void TestFaults::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_cacheTask = writeSmallTaskFile("paper_problem1_2d.json", m_dir.path());
    const QString result = m_dir.filePath("reference.json");
    const CliRun r = runCli({"plan", m_cacheTask, "-o", result, "--no-cache", "--no-timings", "-q"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    m_cacheResult = readBytes(result);
    QVERIFY(!m_cacheResult.isEmpty());
    // A good cache entry, and a valid one of other settings.
    const QString cache = m_dir.filePath("good-cache");
    QCOMPARE(runCli({"plan", m_cacheTask, "-o", result, "--cache", cache, "--no-timings", "-q"}).exitCode, 0);
    const QStringList entries = QDir(cache).entryList({"maps-*.bin"}, QDir::Files);
    QCOMPARE(entries.size(), 1);
    m_cacheName = entries.first();
    m_goodCache = readBytes(cache + "/" + m_cacheName);
    const QString otherTask = writeSmallTaskFile("paper_problem1_2d.json", m_dir.path(), 0.02);
    const QString other = m_dir.filePath("other-cache");
    QCOMPARE(runCli({"plan", otherTask, "-o", result, "--cache", other, "--no-timings", "-q"}).exitCode, 0);
    const QStringList otherEntries = QDir(other).entryList({"maps-*.bin"}, QDir::Files);
    QCOMPARE(otherEntries.size(), 1);
    QVERIFY(otherEntries.first() != m_cacheName);
    m_otherCache = readBytes(other + "/" + otherEntries.first());
}

void TestFaults::cancelAtRandomMoments_data()
{
    QTest::addColumn<QString>("task");
    QTest::addColumn<int>("rounds");
    QTest::addColumn<int>("threads");
    QTest::newRow("problem 1, 1 thread") << "paper_problem1_2d.json" << 35 / kRoundScale << 1;
    QTest::newRow("problem 1, 2 threads") << "paper_problem1_2d.json" << 35 / kRoundScale << 2;
    QTest::newRow("problem 2, 2 threads") << "paper_problem2_dlr.json" << 50 / kRoundScale << 2;
    QTest::newRow("problem 3, 2 threads") << "paper_problem3_2d.json" << 40 / kRoundScale << 2;
}

void TestFaults::cancelAtRandomMoments()
{
    QFETCH(QString, task);
    QFETCH(int, rounds);
    QFETCH(int, threads);
    const Prepared p = prepare(smallTask(task.toStdString()));
    PlanOptions options;
    options.threads = threads;
    // How long a whole run takes (the median of three); the stops fall anywhere in it, and a little after.
    std::vector<std::chrono::microseconds> times;
    Expected<PlanResult> whole = fail("", "", "not run");
    for (int k = 0; k < 3; ++k) {
        const auto t0 = Clock::now();
        whole = plan(p.loaded, *p.maps, options, StopCondition{}, {});
        times.push_back(std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0));
        QVERIFY(whole.has_value());
    }
    std::sort(times.begin(), times.end());
    const auto duration = times[1];
    QVERIFY2(inconsistency(*whole, false).isEmpty(), qPrintable(inconsistency(*whole, false)));
    QVERIFY(!whole->partial);

    std::mt19937 rng(20130506u + static_cast<unsigned>(rounds * 7 + threads));
    std::uniform_int_distribution<long long> delay(0, duration.count() * 12 / 10);
    int partial = 0;
    for (int round = 0; round < rounds; ++round) {
        StopCondition stop;
        CheckedProgress progress;
        Canceller canceller(stop, std::chrono::microseconds(delay(rng)));
        auto r = plan(p.loaded, *p.maps, options, stop, progress.sink());
        const double latency = canceller.latency(Clock::now());
        const QString at = QString("round %1: ").arg(round);
        QVERIFY2(r.has_value(), qPrintable(at + QString::fromStdString(r ? "" : r.error().toString())));
        QVERIFY2(progress.problem.isEmpty(), qPrintable(at + progress.problem));
        const QString wrong = inconsistency(*r, true);
        QVERIFY2(wrong.isEmpty(), qPrintable(at + wrong));
        QCOMPARE(r->poses.size(), whole->poses.size());
        if (r->partial) {
            ++partial;
            QVERIFY2(latency < kStopLatencyLimit, qPrintable(at + QString("returned %1 s after the stop").arg(latency)));
            m_worstLatency = std::max(m_worstLatency, latency);
        } else {
            // Not stopped in time: the whole result, exactly.
            QCOMPARE(resultToJson(*r, false), resultToJson(*whole, false));
        }
        ++m_rounds;
    }
    qInfo("%d of %d rounds stopped part-way; a whole run takes %.3f s", partial, rounds, duration.count() * 1e-6);
    QVERIFY2(partial > 0, "no round was stopped part-way: the delays do not fit the run");
}

void TestFaults::cancelMapBuilding()
{
    const Task task = smallTask("paper_problem2_dlr.json");
    auto loaded = loadTask(task);
    QVERIFY(loaded.has_value());
    const MapSettings settings{std::max(task.mapResolution, 0.006), 0, 2'000'000};
    const auto t0 = Clock::now();
    auto whole = buildHandMaps(*loaded->hand, loaded->fingers, settings, 2, StopCondition{}, {});
    QVERIFY(whole.has_value());
    const auto duration = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0);
    std::mt19937 rng(1906u);
    std::uniform_int_distribution<long long> delay(0, duration.count() * 12 / 10);
    const int rounds = 40 / kRoundScale;
    int stopped = 0;
    for (int round = 0; round < rounds; ++round) {
        StopCondition stop;
        CheckedProgress progress;
        Canceller canceller(stop, std::chrono::microseconds(delay(rng)));
        auto maps = buildHandMaps(*loaded->hand, loaded->fingers, settings, 2, stop, progress.sink());
        const double latency = canceller.latency(Clock::now());
        const QString at = QString("round %1: ").arg(round);
        QVERIFY2(progress.problem.isEmpty(), qPrintable(at + progress.problem));
        if (!maps) {
            ++stopped;
            QCOMPARE(QString::fromStdString(maps.error().message), QString("map building was cancelled"));
            QVERIFY2(latency < kStopLatencyLimit, qPrintable(at + QString("returned %1 s after the stop").arg(latency)));
            m_worstLatency = std::max(m_worstLatency, latency);
        } else {
            // Finished first: the same maps as the uninterrupted build.
            QCOMPARE(maps->key(), whole->key());
            for (std::size_t f = 0; f < whole->fingers().size(); ++f) {
                QCOMPARE(maps->fingers()[f].voxelCount(), whole->fingers()[f].voxelCount());
                QCOMPARE(maps->fingers()[f].sampleCount(), whole->fingers()[f].sampleCount());
            }
        }
        ++m_rounds;
    }
    qInfo("%d of %d map builds stopped; a whole build takes %.3f s", stopped, rounds, duration.count() * 1e-6);
    QVERIFY(stopped > 0);
}

void TestFaults::cacheFaultsThroughTheCli_data()
{
    QTest::addColumn<QString>("fault");
    QTest::addColumn<QString>("warning"); // {file}: the cache entry, {dir}: the cache folder
    QTest::addColumn<bool>("rebuilt");    // the next run reads a good entry
    const QString rebuilding = "{file}: map cache not used (%1); rebuilding";
    QTest::newRow("a byte flipped") << "flip" << rebuilding.arg("checksum mismatch (corrupt or truncated)") << true;
    QTest::newRow("cut in half") << "truncate" << rebuilding.arg("checksum mismatch (corrupt or truncated)") << true;
    QTest::newRow("empty") << "empty" << rebuilding.arg("truncated") << true;
    QTest::newRow("stale (another key)") << "stale" << rebuilding.arg("built for another hand or settings") << true;
    QTest::newRow("newer format (checksum valid)") << "version" << rebuilding.arg("cache format version 7 (expected 1)") << true;
    QTest::newRow("huge grid (checksum valid)") << "huge-grid" << rebuilding.arg("grid larger than the file") << true;
    QTest::newRow("entry is a folder") << "entry-folder" << "{file}: cannot write the map cache (Is a directory)" << false;
    QTest::newRow("folder is a regular file") << "folder-file"
                                              << "{dir}: cannot write the map cache; maps will be rebuilt next time" << false;
    QTest::newRow("folder under /dev/null") << "dev-null"
                                            << "/dev/null/x: cannot write the map cache; maps will be rebuilt next time" << false;
    QTest::newRow("folder without permissions") << "chmod-000"
                                                << "{dir}: cannot write the map cache; maps will be rebuilt next time" << false;
}

void TestFaults::cacheFaultsThroughTheCli()
{
    QFETCH(QString, fault);
    QFETCH(QString, warning);
    QFETCH(bool, rebuilt);
    QString dir = m_dir.filePath("cache-" + fault);
    QVERIFY(QDir().mkpath(dir));
    const QString file = dir + "/" + m_cacheName;
    QByteArray bytes = m_goodCache;
    if (fault == "flip") {
        bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
    } else if (fault == "truncate") {
        bytes.truncate(bytes.size() / 2);
    } else if (fault == "empty") {
        bytes.clear();
    } else if (fault == "stale") {
        bytes = m_otherCache;
    } else if (fault == "version") {
        const quint32 version = 7;
        std::memcpy(bytes.data() + 8, &version, 4);
        resealCache(bytes);
    } else if (fault == "huge-grid") {
        // The first finger's grid: 2^20 × 2^20 × 2^20 voxels, and the cell count to match.
        quint64 keyLength = 0;
        std::memcpy(&keyLength, bytes.constData() + 12, 8);
        qsizetype at = 12 + 8 + static_cast<qsizetype>(keyLength) + 8 + 4 + 4 + 8;
        quint64 nameLength = 0;
        std::memcpy(&nameLength, bytes.constData() + at, 8);
        at += 8 + static_cast<qsizetype>(nameLength) + 1 + 8 + 24;
        const qint32 dims[3] = {1 << 20, 1 << 20, 1 << 20};
        const quint64 cells = quint64(1) << 60;
        std::memcpy(bytes.data() + at, dims, sizeof dims);
        std::memcpy(bytes.data() + at + 12, &cells, 8);
        resealCache(bytes);
    }
    if (fault == "entry-folder") {
        QVERIFY(QDir().mkpath(file));
    } else if (fault == "folder-file") {
        QVERIFY(QDir(dir).removeRecursively());
        writeBytes(dir, "not a folder");
    } else if (fault == "dev-null") {
        dir = "/dev/null/x";
    } else if (fault == "chmod-000") {
        if (::geteuid() == 0)
            QSKIP("root writes into a folder without permissions; the folder under /dev/null covers this");
        QVERIFY(QFile::setPermissions(dir, QFileDevice::Permissions()));
    } else {
        writeBytes(file, bytes);
    }

    const QString result = m_dir.filePath("result-" + fault + ".json");
    const CliRun r = runCli({"plan", m_cacheTask, "-o", result, "--cache", dir, "--no-timings"});
    if (fault == "chmod-000")
        QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    QVERIFY2(r.exitCode == 0, qPrintable(QString("exit %1: %2").arg(r.exitCode).arg(QString::fromUtf8(r.err))));
    const QString expected = QString(warning).replace("{file}", file).replace("{dir}", dir);
    const QStringList warnings = warningLines(r.err);
    QVERIFY2(!warnings.isEmpty() && warnings.count(expected) == warnings.size(),
             qPrintable("expected the warning\n  " + expected + "\nfound\n  " + warnings.join("\n  ")));
    // The same result as without a cache; the result file keeps the warning.
    auto got = parseResult(readBytes(result).toStdString(), result.toStdString());
    QVERIFY(got.has_value());
    QCOMPARE(got->warnings, std::vector<std::string>{expected.toStdString()});
    got->warnings.clear();
    QCOMPARE(QByteArray::fromStdString(resultToJson(*got, false)), m_cacheResult);
    QCOMPARE(warnings.size(), 1);
    if (rebuilt) {
        QCOMPARE(readBytes(file), m_goodCache);
        const CliRun again = runCli({"plan", m_cacheTask, "-o", result, "--cache", dir, "--no-timings"});
        QCOMPARE(again.exitCode, 0);
        QCOMPARE(warningLines(again.err), QStringList());
        QCOMPARE(readBytes(result), m_cacheResult);
    }
}

void TestFaults::identicalFilesAcrossThreadsRunsAndCaches_data()
{
    QTest::addColumn<QString>("task");
    QTest::newRow("problem 1") << "paper_problem1_2d.json";
    QTest::newRow("problem 2") << "paper_problem2_dlr.json";
    QTest::newRow("problem 3") << "paper_problem3_2d.json";
}

void TestFaults::identicalFilesAcrossThreadsRunsAndCaches()
{
    // Separate processes: 1 and 2 threads without a cache, then 2 threads building a cache and
    // 1 thread reading it. Every result file must be the same, byte for byte.
    QFETCH(QString, task);
    const QString file = writeSmallTaskFile(task, m_dir.path());
    const QString cache = m_dir.filePath("determinism-cache-" + task);
    const QStringList runs[] = {{"--threads", "1", "--no-cache"},
                                {"--threads", "2", "--no-cache"},
                                {"--threads", "2", "--cache", cache},
                                {"--threads", "1", "--cache", cache}};
    QByteArray first;
    int k = 0;
    for (const QStringList& extra : runs) {
        const QString out = m_dir.filePath(QString("determinism-%1-%2").arg(k++).arg(task));
        const CliRun r = runCli(QStringList{"plan", file, "-o", out, "--no-timings", "-q"} + extra);
        QVERIFY2(r.exitCode == 0 || r.exitCode == 6, r.err.constData());
        const QByteArray bytes = readBytes(out);
        QVERIFY(bytes.contains("\"format\": \"dexplan-result\""));
        if (first.isEmpty())
            first = bytes;
        QVERIFY2(bytes == first, qPrintable(extra.join(' ') + " gave another file than the first run"));
        // Through the library too: the file reads back to the same text.
        auto back = parseResult(bytes.toStdString(), out.toStdString());
        QVERIFY(back.has_value());
        QCOMPARE(QByteArray::fromStdString(resultToJson(*back, false)), bytes);
    }
}

void TestFaults::cleanupTestCase()
{
    qInfo("%d cancelled rounds survived; worst stop latency %.4f s", m_rounds, m_worstLatency);
}

QTEST_GUILESS_MAIN(TestFaults)
#include "tst_faults.moc"

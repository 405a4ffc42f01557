#include "core/kinematics/finger_kinematics.h"
#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"

#include <QTest>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>

using namespace dexplan;
namespace fs = std::filesystem;

namespace {

HandModel loadHand(const std::string& name)
{
    auto h = HandModel::load(DEXPLAN_SAMPLES_DIR "/hands/" + name + "/" + name + ".profile.json");
    if (!h)
        qFatal("%s", h.error().toString().c_str());
    return std::move(*h);
}

Eigen::VectorXd randomQ(const Finger& f, std::mt19937& rng)
{
    Eigen::VectorXd q(f.dofCount());
    for (int i = 0; i < f.dofCount(); ++i)
        q[i] = std::uniform_real_distribution<double>(f.lower()[i], f.upper()[i])(rng);
    return q;
}

/// Joint values on the range boundary: the fingertip's extreme positions, where sampling gaps show first.
Eigen::VectorXd cornerQ(const Finger& f, std::mt19937& rng)
{
    Eigen::VectorXd q = randomQ(f, rng);
    for (int i = 0; i < f.dofCount(); ++i)
        if (rng() % 2)
            q[i] = rng() % 2 ? f.lower()[i] : f.upper()[i];
    return q;
}

std::string readAll(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

fs::path freshDir(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("dexplan_tst_maps_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct Setup {
    std::string hand;
    std::vector<int> fingers;
    MapSettings settings;
};

Setup setupFor(const QString& row)
{
    if (row == "planar2d")
        return {"planar2d", {0, 1}, MapSettings{0.01, 0, 2'000'000}};
    return {"dlr_hit2", {0, 1, 2}, MapSettings{0.002, 0, 2'000'000}};
}

} // namespace

class TestWorkspaceMap : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void fkSamplesAreReachable_data();
    void fkSamplesAreReachable();
    void farPointsAreNotReachable_data();
    void farPointsAreNotReachable();
    void nearestSeedsIkToConvergence_data();
    void nearestSeedsIkToConvergence();
    void planarMapIsFlat();
    void cacheRoundTripEqualsFreshBuild();
    void badCacheFilesAreRebuilt_data();
    void badCacheFilesAreRebuilt();
    void unwritableCacheWarns();
    void cancelReturnsPromptly();
    void progressReachesTheEnd();
    void rejectsBadSettings();

private:
    std::map<QString, std::shared_ptr<HandModel>> m_hands;
    std::map<QString, std::shared_ptr<HandMaps>> m_maps;
    const HandModel& hand(const QString& row);
    const HandMaps& maps(const QString& row);
};

const HandModel& TestWorkspaceMap::hand(const QString& row)
{
    if (!m_hands.contains(row))
        m_hands[row] = std::make_shared<HandModel>(loadHand(setupFor(row).hand));
    return *m_hands[row];
}

const HandMaps& TestWorkspaceMap::maps(const QString& row)
{
    if (!m_maps.contains(row)) {
        const Setup s = setupFor(row);
        const auto t0 = std::chrono::steady_clock::now();
        auto built = buildHandMaps(hand(row), s.fingers, s.settings, 0, StopCondition(), {});
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!built)
            qFatal("%s", built.error().toString().c_str());
        qInfo("%s: maps of %zu fingers at %g mm built in %.2f s", qPrintable(row), s.fingers.size(),
              s.settings.voxelSize * 1000, seconds);
        m_maps[row] = std::make_shared<HandMaps>(std::move(*built));
    }
    return *m_maps[row];
}

void TestWorkspaceMap::initTestCase()
{
    maps("planar2d");
    maps("dlr_hit2");
}

void TestWorkspaceMap::fkSamplesAreReachable_data()
{
    QTest::addColumn<QString>("row");
    QTest::newRow("planar2d") << "planar2d";
    QTest::newRow("dlr_hit2") << "dlr_hit2";
}

void TestWorkspaceMap::fkSamplesAreReachable()
{
    QFETCH(QString, row);
    const Setup s = setupFor(row);
    const HandMaps& m = maps(row);
    QCOMPARE(m.fingers().size(), s.fingers.size());
    std::mt19937 rng(42);
    for (std::size_t i = 0; i < s.fingers.size(); ++i) {
        const Finger& f = hand(row).fingers()[static_cast<std::size_t>(s.fingers[i])];
        const FingerMap& map = m.fingers()[i];
        QCOMPARE(map.finger(), f.name);
        QVERIFY(map.voxelCount() > 0 && map.sampleCount() > 0);
        for (int trial = 0; trial < 4000; ++trial) {
            const Eigen::VectorXd q = trial % 2 ? randomQ(f, rng) : cornerQ(f, rng);
            const Vec3 c = fingertipCenter(f, q);
            QVERIFY2(map.reachable(c), (f.name + " q " + std::to_string(q[0]) + " " + std::to_string(q[1])).c_str());
            QVERIFY(map.bounds().contains(m.fingers()[i].planar() ? Vec3(c.x(), c.y(), 0) : c));
        }
    }
}

void TestWorkspaceMap::farPointsAreNotReachable_data()
{
    fkSamplesAreReachable_data();
}

void TestWorkspaceMap::farPointsAreNotReachable()
{
    QFETCH(QString, row);
    const Setup s = setupFor(row);
    const HandMaps& m = maps(row);
    for (std::size_t i = 0; i < s.fingers.size(); ++i) {
        const Finger& f = hand(row).fingers()[static_cast<std::size_t>(s.fingers[i])];
        const FingerMap& map = m.fingers()[i];
        const Vec3 base = f.X_HB.translation();
        const double scale = row == "planar2d" ? 10.0 : 1.0;
        QVERIFY(!map.reachable(base + scale * Vec3(1, 1, 1)));
        QVERIFY(!map.reachable(base - scale * Vec3(1, 0.5, 0.2)));
        // The voxels cover about the reachable set, not its bounding box: a marked fraction well below 1.
        const Eigen::AlignedBox3d b = map.bounds();
        const double v = map.voxelSize();
        const double cells = map.planar() ? b.sizes().x() * b.sizes().y() / (v * v) : b.volume() / (v * v * v);
        QVERIFY(static_cast<double>(map.voxelCount()) < 0.9 * cells);
    }
    // The left fingertip cannot pass to the left of its base below the palm (q1 ≥ 0, q2 ≥ 0 bend inward).
    if (row == "planar2d")
        QVERIFY(!m.fingers()[0].reachable(Vec3(-1.5, -0.5, 0)));
}

void TestWorkspaceMap::nearestSeedsIkToConvergence_data()
{
    fkSamplesAreReachable_data();
}

void TestWorkspaceMap::nearestSeedsIkToConvergence()
{
    QFETCH(QString, row);
    const Setup s = setupFor(row);
    const HandMaps& m = maps(row);
    std::mt19937 rng(9);
    for (std::size_t i = 0; i < s.fingers.size(); ++i) {
        const Finger& f = hand(row).fingers()[static_cast<std::size_t>(s.fingers[i])];
        const FingerMap& map = m.fingers()[i];
        for (int trial = 0; trial < 300; ++trial) {
            const Vec3 target = fingertipCenter(f, randomQ(f, rng));
            const FeasibilitySample* seed = map.nearest(target);
            QVERIFY(seed != nullptr);
            // The nearest sample is close: within a few voxels.
            QVERIFY((seed->center - target).norm() < 3 * map.voxelSize());
            QVERIFY((fingertipCenter(f, seed->q) - seed->center).norm() < 1e-12);
            const IkResult r = solveFingertipIk(f, target, seed->q);
            QVERIFY2(r.converged, (f.name + ": " + std::to_string(r.error)).c_str());
        }
    }
}

void TestWorkspaceMap::planarMapIsFlat()
{
    const FingerMap& map = maps("planar2d").fingers()[0];
    QVERIFY(map.planar());
    const Vec3 c = fingertipCenter(hand("planar2d").fingers()[0], Eigen::Vector2d(1.0, 1.0));
    // A 2-D grid: z plays no part.
    QVERIFY(map.reachable(c + Vec3(0, 0, 0.3)));
    for (const Vec3& v : map.voxelCenters())
        QCOMPARE(v.z(), 0.0);
}

void TestWorkspaceMap::cacheRoundTripEqualsFreshBuild()
{
    const fs::path dir = freshDir("roundtrip");
    const HandModel& h = hand("planar2d");
    const Setup s = setupFor("planar2d");
    std::vector<std::string> warnings;
    auto first = loadOrBuildHandMaps(h, s.fingers, s.settings, dir, 0, StopCondition(), {}, &warnings);
    QVERIFY(first.has_value());
    QVERIFY(!first->fromCache());
    QVERIFY(warnings.empty());
    QCOMPARE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1L);
    auto second = loadOrBuildHandMaps(h, s.fingers, s.settings, dir, 0, StopCondition(), {}, &warnings);
    QVERIFY(second.has_value());
    QVERIFY(second->fromCache());
    QVERIFY(warnings.empty());
    const HandMaps& fresh = maps("planar2d");
    QCOMPARE(second->key(), fresh.key());
    std::mt19937 rng(1);
    for (std::size_t i = 0; i < fresh.fingers().size(); ++i) {
        const FingerMap& a = fresh.fingers()[i];
        const FingerMap& b = second->fingers()[i];
        QCOMPARE(b.finger(), a.finger());
        QCOMPARE(b.voxelCount(), a.voxelCount());
        QCOMPARE(b.sampleCount(), a.sampleCount());
        QVERIFY(b.bounds().isApprox(a.bounds()));
        for (int trial = 0; trial < 2000; ++trial) {
            const Vec3 p(std::uniform_real_distribution<double>(-3, 3)(rng), std::uniform_real_distribution<double>(-1, 3)(rng), 0);
            QCOMPARE(b.reachable(p), a.reachable(p));
            QCOMPARE(b.nearest(p)->q, a.nearest(p)->q);
            QCOMPARE(b.nearest(p)->padNormal, a.nearest(p)->padNormal);
        }
    }
    // Other settings or other fingers use another entry.
    MapSettings coarser = s.settings;
    coarser.voxelSize = 0.02;
    auto third = loadOrBuildHandMaps(h, s.fingers, coarser, dir, 0, StopCondition(), {}, &warnings);
    QVERIFY(third.has_value() && !third->fromCache());
    const std::vector<int> one{1};
    auto fourth = loadOrBuildHandMaps(h, one, s.settings, dir, 0, StopCondition(), {}, &warnings);
    QVERIFY(fourth.has_value() && !fourth->fromCache());
    QCOMPARE(fourth->fingers().front().finger(), std::string("right"));
    QCOMPARE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3L);
    fs::remove_all(dir);
}

void TestWorkspaceMap::badCacheFilesAreRebuilt_data()
{
    QTest::addColumn<QString>("damage");
    QTest::newRow("truncated") << "truncated";
    QTest::newRow("flipped byte") << "flip";
    QTest::newRow("empty") << "empty";
    QTest::newRow("stale (another key)") << "stale";
    QTest::newRow("not a cache") << "garbage";
}

void TestWorkspaceMap::badCacheFilesAreRebuilt()
{
    QFETCH(QString, damage);
    const fs::path dir = freshDir("bad");
    const HandModel& h = hand("planar2d");
    const std::vector<int> fingers{0};
    const MapSettings settings{0.02, 0, 200'000};
    auto built = loadOrBuildHandMaps(h, fingers, settings, dir, 1, StopCondition(), {});
    QVERIFY(built.has_value());
    const fs::path file = fs::directory_iterator(dir)->path();
    std::string bytes = readAll(file);
    if (damage == "truncated") {
        bytes.resize(bytes.size() / 2);
    } else if (damage == "flip") {
        bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
    } else if (damage == "empty") {
        bytes.clear();
    } else if (damage == "garbage") {
        bytes = std::string(4096, 'x');
    } else {
        // A valid file for other settings, under this entry's name.
        const fs::path other = freshDir("bad_other");
        QVERIFY(loadOrBuildHandMaps(h, fingers, MapSettings{0.03, 0, 200'000}, other, 1, StopCondition(), {}).has_value());
        bytes = readAll(fs::directory_iterator(other)->path());
        fs::remove_all(other);
    }
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    std::vector<std::string> warnings;
    auto again = loadOrBuildHandMaps(h, fingers, settings, dir, 1, StopCondition(), {}, &warnings);
    QVERIFY(again.has_value());
    QVERIFY(!again->fromCache());
    QCOMPARE(warnings.size(), std::size_t(1));
    QVERIFY2(QString::fromStdString(warnings.front()).contains("rebuilding"), warnings.front().c_str());
    QCOMPARE(again->fingers().front().voxelCount(), built->fingers().front().voxelCount());
    // The rebuilt file is good again.
    warnings.clear();
    auto third = loadOrBuildHandMaps(h, fingers, settings, dir, 1, StopCondition(), {}, &warnings);
    QVERIFY(third.has_value() && third->fromCache());
    QVERIFY(warnings.empty());
    fs::remove_all(dir);
}

void TestWorkspaceMap::unwritableCacheWarns()
{
    const fs::path dir = freshDir("unwritable");
    const fs::path blocker = dir / "file";
    std::ofstream(blocker) << "not a folder";
    std::vector<std::string> warnings;
    const std::vector<int> fingers{0};
    auto m = loadOrBuildHandMaps(hand("planar2d"), fingers, MapSettings{0.02, 0, 200'000}, blocker / "cache", 1,
                                 StopCondition(), {}, &warnings);
    QVERIFY(m.has_value());
    QCOMPARE(warnings.size(), std::size_t(1));
    QVERIFY(QString::fromStdString(warnings.front()).contains("cannot write the map cache"));
    fs::remove_all(dir);
}

void TestWorkspaceMap::cancelReturnsPromptly()
{
    const HandModel& h = hand("dlr_hit2");
    const std::vector<int> fingers{0, 1, 2, 3, 4};
    StopCondition stop;
    std::jthread canceller([stop] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        stop.cancel();
    });
    const auto t0 = std::chrono::steady_clock::now();
    auto m = buildHandMaps(h, fingers, MapSettings{0.0005, 0, 50'000'000}, 0, stop, {});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    QVERIFY(!m.has_value());
    QVERIFY(QString::fromStdString(m.error().message).contains("cancelled"));
    QVERIFY2(seconds < 1.0, std::to_string(seconds).c_str());
    // Already cancelled: nothing is built.
    auto none = buildHandMaps(h, fingers, MapSettings{}, 0, stop, {});
    QVERIFY(!none.has_value());
}

void TestWorkspaceMap::progressReachesTheEnd()
{
    std::vector<double> fractions;
    std::mutex mutex;
    const ProgressSink sink = [&](const Progress& p) {
        std::lock_guard lock(mutex);
        QVERIFY(p.fraction >= 0.0 && p.fraction <= 1.0);
        fractions.push_back(p.fraction);
    };
    const std::vector<int> fingers{0, 1};
    auto m = buildHandMaps(hand("planar2d"), fingers, MapSettings{0.005, 0, 2'000'000}, 2, StopCondition(), sink);
    QVERIFY(m.has_value());
    QVERIFY(!fractions.empty());
    QCOMPARE(fractions.back(), 1.0);
    QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
}

void TestWorkspaceMap::rejectsBadSettings()
{
    const std::vector<int> fingers{0};
    QVERIFY(!buildHandMaps(hand("planar2d"), fingers, MapSettings{0.0, 0, 1000}, 1, StopCondition(), {}).has_value());
    QVERIFY(!buildHandMaps(hand("planar2d"), fingers, MapSettings{-1.0, 0, 1000}, 1, StopCondition(), {}).has_value());
    const std::vector<int> bad{7};
    QVERIFY(!buildHandMaps(hand("planar2d"), bad, MapSettings{}, 1, StopCondition(), {}).has_value());
}

QTEST_APPLESS_MAIN(TestWorkspaceMap)
#include "tst_workspace_map.moc"

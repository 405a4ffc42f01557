#include "core/maps/workspace_map.h"

#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace dexplan {

namespace {

constexpr char kMagic[8] = {'D', 'X', 'M', 'A', 'P', 'S', '\r', '\n'};
constexpr std::uint32_t kCacheVersion = 1;

struct Cloud {
    const std::vector<FeasibilitySample>* samples = nullptr;
    std::size_t kdtree_get_point_count() const { return samples->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*samples)[i].center[static_cast<Eigen::Index>(d)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const
    {
        return false;
    }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, std::size_t>;

std::uint64_t fnv(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull)
{
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i)
        h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

} // namespace

struct FingerMap::Impl {
    std::string finger;
    bool planar = false;
    double voxel = 0.002;
    Vec3 origin = Vec3::Zero();                // corner of voxel (0, 0, 0)
    std::array<int, 3> dims{0, 0, 0};
    std::vector<std::uint8_t> marked;          // one byte per voxel: reachable after dilation
    std::size_t markedCount = 0;
    std::vector<FeasibilitySample> samples;    // one per voxel touched by a sample
    Cloud cloud;
    std::unique_ptr<Tree> tree;

    bool voxelOf(const Vec3& p, std::array<int, 3>& v) const
    {
        for (int a = 0; a < 3; ++a) {
            if (planar && a == 2) {
                v[2] = 0;
                continue;
            }
            const double x = std::floor((p[a] - origin[a]) / voxel);
            if (x < 0 || x >= dims[static_cast<std::size_t>(a)])
                return false;
            v[static_cast<std::size_t>(a)] = static_cast<int>(x);
        }
        return true;
    }
    std::size_t flat(const std::array<int, 3>& v) const
    {
        return (static_cast<std::size_t>(v[2]) * static_cast<std::size_t>(dims[1]) + static_cast<std::size_t>(v[1]))
            * static_cast<std::size_t>(dims[0])
            + static_cast<std::size_t>(v[0]);
    }
    void buildTree()
    {
        cloud.samples = &samples;
        tree = std::make_unique<Tree>(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
        tree->buildIndex();
    }
};

FingerMap::FingerMap()
    : m(std::make_unique<Impl>())
{
}
FingerMap::FingerMap(FingerMap&& o) noexcept
    : m(std::move(o.m))
{
    if (m && m->tree)
        m->cloud.samples = &m->samples;
}
FingerMap& FingerMap::operator=(FingerMap&& o) noexcept
{
    m = std::move(o.m);
    return *this;
}
FingerMap::~FingerMap() = default;

bool FingerMap::reachable(const Vec3& c) const
{
    std::array<int, 3> v{};
    return m->voxelOf(c, v) && m->marked[m->flat(v)] != 0;
}

const FeasibilitySample* FingerMap::nearest(const Vec3& c) const
{
    if (m->samples.empty() || !m->tree)
        return nullptr;
    std::size_t index = 0;
    double distance = 0.0;
    const double query[3] = {c.x(), c.y(), m->planar ? 0.0 : c.z()};
    nanoflann::KNNResultSet<double, std::size_t> result(1);
    result.init(&index, &distance);
    m->tree->findNeighbors(result, query, nanoflann::SearchParams());
    return &m->samples[index];
}

const std::string& FingerMap::finger() const { return m->finger; }
std::size_t FingerMap::sampleCount() const { return m->samples.size(); }
std::size_t FingerMap::voxelCount() const { return m->markedCount; }
bool FingerMap::planar() const { return m->planar; }
double FingerMap::voxelSize() const { return m->voxel; }
std::span<const FeasibilitySample> FingerMap::samples() const { return m->samples; }

Eigen::AlignedBox3d FingerMap::bounds() const
{
    Eigen::AlignedBox3d box;
    for (const Vec3& c : voxelCenters())
        box.extend(c);
    if (!box.isEmpty()) {
        box.min() -= Vec3::Constant(m->voxel / 2);
        box.max() += Vec3::Constant(m->voxel / 2);
        if (m->planar) {
            box.min().z() = 0.0;
            box.max().z() = 0.0;
        }
    }
    return box;
}

std::vector<Vec3> FingerMap::voxelCenters() const
{
    std::vector<Vec3> out;
    out.reserve(m->markedCount);
    for (int z = 0; z < m->dims[2]; ++z)
        for (int y = 0; y < m->dims[1]; ++y)
            for (int x = 0; x < m->dims[0]; ++x)
                if (m->marked[m->flat({x, y, z})])
                    out.push_back(m->origin + m->voxel * Vec3(x + 0.5, y + 0.5, m->planar ? 0.0 : z + 0.5));
    if (m->planar)
        for (Vec3& c : out)
            c.z() = 0.0;
    return out;
}

class MapAccess {
public:
    static FingerMap::Impl& impl(FingerMap& f) { return *f.m; }
    static const FingerMap::Impl& impl(const FingerMap& f) { return *f.m; }
    static std::vector<FingerMap>& fingers(HandMaps& h) { return h.m_fingers; }
    static void set(HandMaps& h, const MapSettings& s, std::string key, bool cached)
    {
        h.m_settings = s;
        h.m_key = std::move(key);
        h.m_fromCache = cached;
    }
};

namespace {

/// Upper bound on |∂c/∂q_j| over all configurations: for each joint DOF j drives, the distance
/// from that joint to the fingertip centre is at most the sum of the link offsets after it (plus
/// the travel of prismatic joints after it), times |multiplier|.
std::vector<double> leverBounds(const Finger& finger)
{
    const std::size_t nj = finger.chain.size();
    std::vector<double> beyond(nj + 1, 0.0); // reach from just after joint k's motion to the tip centre
    beyond[nj] = finger.tipCenter_L.norm();
    for (std::size_t k = nj; k-- > 0;) {
        double travel = 0.0;
        const ChainJoint& j = finger.chain[k];
        if (j.type == JointType::Prismatic && j.dof >= 0) {
            const FingerDof& d = finger.dofs[static_cast<std::size_t>(j.dof)];
            travel = std::max(std::abs(j.multiplier * d.lower + j.offset), std::abs(j.multiplier * d.upper + j.offset));
        }
        const double next = k + 1 < nj ? finger.chain[k + 1].X_PJ.translation().norm() : 0.0;
        beyond[k] = travel + next + beyond[k + 1];
    }
    std::vector<double> bound(static_cast<std::size_t>(finger.dofCount()), 0.0);
    for (std::size_t k = 0; k < nj; ++k) {
        const ChainJoint& j = finger.chain[k];
        if (j.dof < 0)
            continue;
        const double perUnit = j.type == JointType::Prismatic ? 1.0 : beyond[k];
        bound[static_cast<std::size_t>(j.dof)] += std::abs(j.multiplier) * perUnit;
    }
    return bound;
}

/// How one finger's joint space is sampled.
struct SamplingPlan {
    std::vector<int> counts; ///< grid points per DOF
    int grow = 1;            ///< voxels by which touched voxels are grown
    std::size_t total = 0;   ///< samples
};

/// A grid fine enough that neighbouring samples' fingertip centres are less than about a voxel
/// apart (coarser if maxSamples demands), and the growth that covers the gaps in between.
SamplingPlan planSampling(const Finger& finger, const MapSettings& settings)
{
    SamplingPlan plan;
    const int m = finger.dofCount();
    const Eigen::VectorXd lo = finger.lower(), hi = finger.upper();
    const std::vector<double> bound = leverBounds(finger);
    double lever = 0.0;
    for (double b : bound)
        lever += b;
    lever = std::max(lever, 1e-9);
    double step = settings.voxelSize / lever;
    auto countOf = [&](int j, double h) {
        if (settings.samplesPerDof > 0)
            return settings.samplesPerDof;
        return static_cast<int>(std::max(2.0, std::ceil((hi[j] - lo[j]) / h) + 1));
    };
    auto total = [&](double h) {
        double t = 1;
        for (int j = 0; j < m; ++j)
            t *= countOf(j, h);
        return t;
    };
    while (settings.samplesPerDof <= 0 && total(step) > settings.maxSamples)
        step *= 1.1;
    plan.counts.resize(static_cast<std::size_t>(m));
    plan.total = 1;
    // A point of the reachable set is within Σ_j bound_j · (step_j / 2) of a sample's centre.
    double gap = 0.0;
    for (int j = 0; j < m; ++j) {
        const int c = countOf(j, step);
        plan.counts[static_cast<std::size_t>(j)] = c;
        plan.total *= static_cast<std::size_t>(c);
        gap += bound[static_cast<std::size_t>(j)] * 0.5 * (hi[j] - lo[j]) / std::max(1, c - 1);
    }
    plan.grow = std::max(1, static_cast<int>(std::ceil(gap / settings.voxelSize)));
    return plan;
}

/// Samples one finger's joint space on the planned grid, marks the voxels and grows them by the
/// sampling gap so that no reachable point is reported unreachable.
bool buildFinger(const Finger& finger, bool planar, const MapSettings& settings, const SamplingPlan& plan,
                 const StopCondition& stop, std::atomic<long long>& done, FingerMap& out)
{
    FingerMap::Impl& d = MapAccess::impl(out);
    d.finger = finger.name;
    d.planar = planar;
    d.voxel = settings.voxelSize;
    const int m = finger.dofCount();
    const Eigen::VectorXd lo = finger.lower(), hi = finger.upper();
    const std::vector<int>& counts = plan.counts;
    const int grow = plan.grow;

    std::size_t n = 1;
    for (int c : counts)
        n *= static_cast<std::size_t>(c);
    std::vector<Vec3> centers(n);
    auto qOf = [&](std::size_t flatIndex) {
        Eigen::VectorXd x(m);
        for (int j = m - 1; j >= 0; --j) {
            const int c = counts[static_cast<std::size_t>(j)];
            const int k = static_cast<int>(flatIndex % static_cast<std::size_t>(c));
            flatIndex /= static_cast<std::size_t>(c);
            x[j] = c > 1 ? lo[j] + (hi[j] - lo[j]) * k / (c - 1) : 0.5 * (lo[j] + hi[j]);
        }
        return x;
    };
    Eigen::AlignedBox3d box;
    for (std::size_t s = 0; s < n; ++s) {
        if ((s & 4095) == 4095) {
            done += 4096;
            if (stop.stopRequested())
                return false;
        }
        centers[s] = fingertipCenter(finger, qOf(s));
        box.extend(centers[s]);
    }
    done += static_cast<long long>(n % 4096);
    if (n == 0 || box.isEmpty())
        return true;
    d.origin = box.min() - Vec3::Constant((grow + 1) * d.voxel);
    for (int a = 0; a < 3; ++a)
        d.dims[static_cast<std::size_t>(a)] = planar && a == 2
            ? 1
            : static_cast<int>(std::ceil((box.max()[a] - box.min()[a]) / d.voxel)) + 2 * (grow + 1) + 1;
    if (planar)
        d.origin.z() = 0.0;
    const std::size_t cells = static_cast<std::size_t>(d.dims[0]) * static_cast<std::size_t>(d.dims[1])
        * static_cast<std::size_t>(d.dims[2]);
    std::vector<std::int64_t> best(cells, -1);
    std::vector<double> bestDistance(cells, std::numeric_limits<double>::infinity());
    for (std::size_t s = 0; s < n; ++s) {
        std::array<int, 3> v{};
        if (!d.voxelOf(centers[s], v))
            continue;
        const std::size_t f = d.flat(v);
        const Vec3 mid = d.origin + d.voxel * Vec3(v[0] + 0.5, v[1] + 0.5, planar ? 0.0 : v[2] + 0.5);
        const double dist = (centers[s] - mid).squaredNorm();
        if (dist < bestDistance[f]) {
            bestDistance[f] = dist;
            best[f] = static_cast<std::int64_t>(s);
        }
    }
    // Samples: one per touched voxel, nearest its centre. The stop is checked in every phase.
    if (stop.stopRequested())
        return false;
    for (std::size_t f = 0; f < cells; ++f) {
        if ((f & 65535) == 0 && stop.stopRequested())
            return false;
        if (best[f] < 0)
            continue;
        FeasibilitySample sample;
        sample.q = qOf(static_cast<std::size_t>(best[f]));
        const FingertipState tip = fingertip(finger, sample.q);
        sample.center = tip.center;
        sample.padNormal = tip.padNormal;
        d.samples.push_back(std::move(sample));
    }
    // Grow the touched voxels by the sampling error (Chebyshev distance `grow`).
    d.marked.assign(cells, 0);
    const int gz = planar ? 0 : grow;
    for (int z = 0; z < d.dims[2]; ++z) {
        if (stop.stopRequested())
            return false;
        for (int y = 0; y < d.dims[1]; ++y)
            for (int x = 0; x < d.dims[0]; ++x) {
                if (best[d.flat({x, y, z})] < 0)
                    continue;
                for (int dz = -gz; dz <= gz; ++dz)
                    for (int dy = -grow; dy <= grow; ++dy)
                        for (int dx = -grow; dx <= grow; ++dx) {
                            const int X = x + dx, Y = y + dy, Z = z + dz;
                            if (X < 0 || Y < 0 || Z < 0 || X >= d.dims[0] || Y >= d.dims[1] || Z >= d.dims[2])
                                continue;
                            d.marked[d.flat({X, Y, Z})] = 1;
                        }
            }
    }
    if (stop.stopRequested())
        return false;
    d.markedCount = static_cast<std::size_t>(std::count(d.marked.begin(), d.marked.end(), std::uint8_t(1)));
    d.buildTree();
    return true;
}

// ---- cache file ----

class Writer {
public:
    template <class T>
    void put(const T& v)
    {
        bytes(&v, sizeof(T));
    }
    void bytes(const void* p, std::size_t n)
    {
        const std::size_t at = m_data.size();
        m_data.resize(at + n);
        std::memcpy(m_data.data() + at, p, n);
    }
    void text(const std::string& s)
    {
        put(static_cast<std::uint64_t>(s.size()));
        bytes(s.data(), s.size());
    }
    std::string& data() { return m_data; }

private:
    std::string m_data;
};

class Reader {
public:
    explicit Reader(const std::string& data)
        : m_data(data)
    {
    }
    template <class T>
    bool get(T& v)
    {
        if (m_pos + sizeof(T) > m_data.size())
            return false;
        std::memcpy(&v, m_data.data() + m_pos, sizeof(T));
        m_pos += sizeof(T);
        return true;
    }
    bool bytes(void* p, std::size_t n)
    {
        if (n > m_data.size() - m_pos)
            return false;
        std::memcpy(p, m_data.data() + m_pos, n);
        m_pos += n;
        return true;
    }
    bool text(std::string& s)
    {
        std::uint64_t n = 0;
        if (!get(n) || n > m_data.size() - m_pos)
            return false;
        s.assign(m_data.data() + m_pos, n);
        m_pos += n;
        return true;
    }

private:
    const std::string& m_data;
    std::size_t m_pos = 0;
};

std::string serialize(const HandMaps& maps)
{
    Writer w;
    w.bytes(kMagic, sizeof kMagic);
    w.put(kCacheVersion);
    w.text(maps.key());
    w.put(maps.settings().voxelSize);
    w.put(static_cast<std::int32_t>(maps.settings().samplesPerDof));
    w.put(static_cast<std::int32_t>(maps.settings().maxSamples));
    w.put(static_cast<std::uint64_t>(maps.fingers().size()));
    for (const FingerMap& f : maps.fingers()) {
        const FingerMap::Impl& d = MapAccess::impl(f);
        w.text(d.finger);
        w.put(static_cast<std::uint8_t>(d.planar));
        w.put(d.voxel);
        w.bytes(d.origin.data(), 3 * sizeof(double));
        for (int v : d.dims)
            w.put(static_cast<std::int32_t>(v));
        w.put(static_cast<std::uint64_t>(d.marked.size()));
        w.bytes(d.marked.data(), d.marked.size());
        w.put(static_cast<std::uint64_t>(d.samples.size()));
        const std::int32_t dof = d.samples.empty() ? 0 : static_cast<std::int32_t>(d.samples.front().q.size());
        w.put(dof);
        for (const FeasibilitySample& s : d.samples) {
            w.bytes(s.q.data(), static_cast<std::size_t>(dof) * sizeof(double));
            w.bytes(s.center.data(), 3 * sizeof(double));
            w.bytes(s.padNormal.data(), 3 * sizeof(double));
        }
    }
    const std::uint64_t sum = fnv(w.data().data(), w.data().size());
    w.put(sum);
    return std::move(w.data());
}

/// Reads a cache file; an empty message means success, otherwise it says what was wrong.
std::string deserialize(const std::string& data, const std::string& key, const MapSettings& settings, HandMaps& maps)
{
    if (data.size() < sizeof kMagic + sizeof(std::uint64_t))
        return "truncated";
    std::uint64_t stored = 0;
    std::memcpy(&stored, data.data() + data.size() - sizeof stored, sizeof stored);
    if (fnv(data.data(), data.size() - sizeof stored) != stored)
        return "checksum mismatch (corrupt or truncated)";
    Reader r(data);
    char magic[sizeof kMagic];
    std::uint32_t version = 0;
    if (!r.bytes(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
        return "not a map cache file";
    if (!r.get(version) || version != kCacheVersion)
        return fmt::format("cache format version {} (expected {})", version, kCacheVersion);
    std::string storedKey;
    if (!r.text(storedKey) || storedKey != key)
        return "built for another hand or settings";
    MapSettings s;
    std::int32_t perDof = 0, maxSamples = 0;
    std::uint64_t fingers = 0;
    if (!r.get(s.voxelSize) || !r.get(perDof) || !r.get(maxSamples) || !r.get(fingers))
        return "truncated header";
    s.samplesPerDof = perDof;
    s.maxSamples = maxSamples;
    if (!(s == settings))
        return "built with other settings";
    auto& list = MapAccess::fingers(maps);
    list.clear();
    for (std::uint64_t i = 0; i < fingers; ++i) {
        FingerMap f;
        FingerMap::Impl& d = MapAccess::impl(f);
        std::uint8_t planar = 0;
        std::int32_t dims[3];
        std::uint64_t cells = 0, samples = 0;
        std::int32_t dof = 0;
        if (!r.text(d.finger) || !r.get(planar) || !r.get(d.voxel) || !r.bytes(d.origin.data(), 3 * sizeof(double))
            || !r.get(dims[0]) || !r.get(dims[1]) || !r.get(dims[2]) || !r.get(cells))
            return "truncated finger header";
        d.planar = planar != 0;
        // The grid has a byte per voxel in the file: a grid larger than the file is damaged (and is
        // never allocated; the product is bounded before it could overflow).
        std::uint64_t product = 1;
        for (int a = 0; a < 3; ++a) {
            if (dims[a] < 0)
                return "negative grid size";
            d.dims[static_cast<std::size_t>(a)] = dims[a];
            if (dims[a] != 0 && product > data.size() / static_cast<std::uint64_t>(dims[a]))
                return "grid larger than the file";
            product *= static_cast<std::uint64_t>(dims[a]);
        }
        if (cells != product)
            return "grid size mismatch";
        d.marked.resize(cells);
        if (!r.bytes(d.marked.data(), cells) || !r.get(samples) || !r.get(dof) || dof < 0 || dof > 64)
            return "truncated voxels";
        d.markedCount = static_cast<std::size_t>(std::count(d.marked.begin(), d.marked.end(), std::uint8_t(1)));
        if (samples > data.size() / (6 * sizeof(double))) // each sample stores its centre and pad normal at least
            return "sample count mismatch";
        d.samples.resize(samples);
        for (FeasibilitySample& smp : d.samples) {
            smp.q.resize(dof);
            if (!r.bytes(smp.q.data(), static_cast<std::size_t>(dof) * sizeof(double)) || !r.bytes(smp.center.data(), 3 * sizeof(double))
                || !r.bytes(smp.padNormal.data(), 3 * sizeof(double)))
                return "truncated samples";
        }
        list.push_back(std::move(f));
    }
    // The fingers' search trees, each on its own thread.
    {
        std::vector<std::jthread> pool;
        for (std::size_t i = 1; i < list.size(); ++i)
            pool.emplace_back([&list, i] { MapAccess::impl(list[i]).buildTree(); });
        if (!list.empty())
            MapAccess::impl(list[0]).buildTree();
    }
    MapAccess::set(maps, settings, key, true);
    return "";
}

} // namespace

std::string mapCacheKey(const HandModel& hand, std::span<const int> fingers, const MapSettings& settings)
{
    std::ostringstream text;
    text.precision(17);
    text << "maps-v" << kCacheVersion << ' ' << hand.contentHash() << ' ' << settings.voxelSize << ' '
         << settings.samplesPerDof << ' ' << settings.maxSamples;
    for (int f : fingers)
        text << ' ' << hand.fingers()[static_cast<std::size_t>(f)].name;
    const std::string s = text.str();
    return fmt::format("{:016x}", fnv(s.data(), s.size()));
}

Expected<HandMaps> buildHandMaps(const HandModel& hand, std::span<const int> fingers, const MapSettings& settings,
                                 int threads, const StopCondition& stop, const ProgressSink& progress)
{
    if (!(settings.voxelSize > 0.0) || !std::isfinite(settings.voxelSize))
        return fail("", "map_resolution", fmt::format("expected a positive voxel size, found {}", settings.voxelSize));
    HandMaps maps;
    auto& list = MapAccess::fingers(maps);
    list.resize(fingers.size());
    for (int f : fingers)
        if (f < 0 || static_cast<std::size_t>(f) >= hand.fingers().size())
            return fail("", "fingers", fmt::format("no finger {}", f));
    std::vector<SamplingPlan> plans;
    long long total = 0;
    for (int f : fingers) {
        plans.push_back(planSampling(hand.fingers()[static_cast<std::size_t>(f)], settings));
        total += static_cast<long long>(plans.back().total);
    }
    total = std::max(1LL, total);
    std::atomic<std::size_t> next{0};
    std::atomic<long long> done{0};
    std::atomic<bool> stopped{false};
    std::atomic<int> running{0};
    auto work = [&] {
        for (;;) {
            const std::size_t i = next.fetch_add(1);
            if (i >= fingers.size() || stopped)
                break;
            if (!buildFinger(hand.fingers()[static_cast<std::size_t>(fingers[i])], hand.planar(), settings, plans[i], stop,
                             done, list[i]))
                stopped = true;
        }
        --running;
    };
    int n = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    n = std::clamp(n, 1, std::max(1, static_cast<int>(fingers.size())));
    running = n;
    {
        std::vector<std::jthread> pool;
        pool.reserve(static_cast<std::size_t>(n));
        for (int t = 0; t < n; ++t)
            pool.emplace_back(work);
        // This thread reports progress while the workers sample.
        double last = -1.0;
        while (running > 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            const double fraction = std::min(0.99, static_cast<double>(done) / static_cast<double>(total));
            if (progress && fraction > last) {
                progress(Progress{"maps", fraction, std::min(done.load(), total), total});
                last = fraction;
            }
        }
    }
    if (stopped || stop.stopRequested())
        return fail("", "", "map building was cancelled");
    if (progress)
        progress(Progress{"maps", 1.0, total, total});
    MapAccess::set(maps, settings, mapCacheKey(hand, fingers, settings), false);
    return maps;
}

Expected<HandMaps> loadOrBuildHandMaps(const HandModel& hand, std::span<const int> fingers, const MapSettings& settings,
                                       const std::filesystem::path& cacheDir, int threads, const StopCondition& stop,
                                       const ProgressSink& progress, std::vector<std::string>* warnings)
{
    const std::string key = mapCacheKey(hand, fingers, settings);
    const std::filesystem::path file = cacheDir / ("maps-" + key + ".bin");
    std::error_code ec;
    if (std::filesystem::is_regular_file(file, ec)) {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream data;
        data << in.rdbuf();
        HandMaps maps;
        const std::string problem = in ? deserialize(data.str(), key, settings, maps) : std::string("unreadable");
        if (problem.empty())
            return maps;
        if (warnings)
            warnings->push_back(file.string() + ": map cache not used (" + problem + "); rebuilding");
    }
    auto built = buildHandMaps(hand, fingers, settings, threads, stop, progress);
    if (!built)
        return built;
    std::filesystem::create_directories(cacheDir, ec);
    const std::filesystem::path temp = file.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        const std::string data = serialize(*built);
        out.write(data.data(), static_cast<std::streamsize>(data.size()));
        out.close();
        if (!out) {
            std::filesystem::remove(temp, ec);
            if (warnings)
                warnings->push_back(cacheDir.string() + ": cannot write the map cache; maps will be rebuilt next time");
            return built;
        }
    }
    std::filesystem::rename(temp, file, ec);
    if (ec) {
        const std::string why = ec.message();
        std::filesystem::remove(temp, ec);
        if (warnings)
            warnings->push_back(file.string() + ": cannot write the map cache (" + why + ")");
    }
    return built;
}

} // namespace dexplan

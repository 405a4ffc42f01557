#include "core/planning/planner.h"

#include "core/common/json_writer.h"
#include "core/grasp/grasp_quality.h"
#include "core/kinematics/finger_kinematics.h"
#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "core/model/task.h"
#include "core/model/task_io.h"
#include "core/planning/evaluator.h"
#include "core/planning/planner_internal.h"
#include "core/planning/start_poses.h"

#include <algorithm>
#include <iterator>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <mutex>
#include <thread>
#include <unordered_map>

namespace dexplan {

LoadedTask::LoadedTask() = default;
LoadedTask::LoadedTask(LoadedTask&&) noexcept = default;
LoadedTask& LoadedTask::operator=(LoadedTask&&) noexcept = default;
LoadedTask::~LoadedTask() = default;

Expected<LoadedTask> loadTask(const std::filesystem::path& taskFile)
{
    auto task = readTask(taskFile);
    if (!task)
        return std::unexpected(task.error());
    return loadTask(*task, taskFile);
}

namespace {

/// Loads the hand and the object and checks the task against them; errors name no file where
/// the task file is at fault (the caller adds it).
Expected<LoadedTask> loadChecked(const Task& task)
{
    LoadedTask loaded;
    loaded.task = std::make_unique<Task>(task);
    HandLoadOptions handOptions;
    handOptions.packagePaths = task.packagePaths;
    auto hand = HandModel::load(task.handProfile, handOptions);
    if (!hand)
        return std::unexpected(hand.error());
    loaded.hand = std::make_unique<HandModel>(std::move(*hand));
    auto object = ObjectModel::create(task.object);
    if (!object)
        return std::unexpected(object.error());
    loaded.object = std::make_unique<ObjectModel>(std::move(*object));

    // Places are the task file's field paths (docs/task-format.md); names are quoted as the task
    // reader quotes them.
    const HandModel& h = *loaded.hand;
    auto quoted = [](std::string_view s) {
        std::string out;
        JsonWriter::appendString(out, s);
        return out;
    };
    auto handFingers = [&h, &quoted] {
        std::string names;
        for (const Finger& f : h.fingers())
            names += (names.empty() ? "" : ", ") + quoted(f.name);
        return "the fingers of " + h.profilePath().filename().string() + " (" + names + ")";
    };
    if (task.fingers.empty())
        return fail("", "hand.fingers", "expected at least one of " + handFingers() + ", found none");
    for (std::size_t i = 0; i < task.fingers.size(); ++i) {
        const int index = h.fingerIndex(task.fingers[i]);
        if (index < 0)
            return fail("", fmt::format("hand.fingers[{}]", i),
                        "expected one of " + handFingers() + ", found " + quoted(task.fingers[i]));
        if (std::find(loaded.fingers.begin(), loaded.fingers.end(), index) != loaded.fingers.end())
            return fail("", fmt::format("hand.fingers[{}]", i), "finger " + quoted(task.fingers[i]) + " is listed twice");
        loaded.fingers.push_back(index);
    }
    if (task.declaredPlanar != h.planar())
        return fail("", "hand.planar",
                    std::string("the task says the hand is ") + (task.declaredPlanar ? "planar" : "spatial")
                        + ", but its profile " + h.profilePath().filename().string() + " says "
                        + (h.planar() ? "planar" : "spatial"));
    if (h.planar() && !loaded.object->planar())
        return fail("", "object.shape", "the hand is planar, so the object must be planar too (a \"rectangle\")");
    if (!h.planar() && loaded.object->planar())
        return fail("", "object.shape", "a \"rectangle\" is planar, but the hand is spatial");
    std::string usedFingers;
    for (const std::string& f : task.fingers)
        usedFingers += (usedFingers.empty() ? "" : ", ") + quoted(f);
    for (std::size_t g = 0; g < task.grasps.size(); ++g) {
        const CandidateGrasp& grasp = task.grasps[g];
        const std::string place = fmt::format("problem.grasps[{}]", g);
        if (grasp.contacts.size() != task.fingers.size())
            return fail("", place + ".contacts",
                        fmt::format("expected one contact for each of the {} used fingers, found {}", task.fingers.size(),
                                    grasp.contacts.size()));
        for (std::size_t c = 0; c < grasp.contacts.size(); ++c) {
            const auto& name = grasp.contacts[c].finger;
            if (std::find(task.fingers.begin(), task.fingers.end(), name) == task.fingers.end())
                return fail("", fmt::format("{}.contacts[{}].finger", place, c),
                            "expected one of the used fingers (hand.fingers: " + usedFingers + "), found " + quoted(name));
            for (std::size_t d = 0; d < c; ++d)
                if (grasp.contacts[d].finger == name)
                    return fail("", fmt::format("{}.contacts[{}].finger", place, c),
                                "finger " + quoted(name) + " has two contacts in this grasp");
        }
    }
    if ((task.problem == 1 || task.problem == 2) && task.grasps.empty() && !(task.problem == 1 && task.enumerateGrasps))
        return fail("", "problem.grasps", fmt::format("problem {} needs candidate grasps", task.problem));
    if (task.problem == 1 && task.startPoses.empty())
        return fail("", "problem.start_poses", "problem 1 needs at least one start pose");
    return loaded;
}

} // namespace

Expected<LoadedTask> loadTask(const Task& task, const std::filesystem::path& file)
{
    auto loaded = loadChecked(task);
    if (!loaded) {
        Error e = loaded.error();
        if (e.file.empty())
            e.file = file.string();
        return std::unexpected(e);
    }
    loaded->file = file;
    return loaded;
}

namespace {

/// A box inside one finger's fingertip-centre workspace (in H), from a coarse grid of its joint
/// space: a few thousand forward kinematics, so that sizes can be estimated before any map is
/// built. Every point is reachable, so the maps' bounds contain the box.
Eigen::AlignedBox3d coarseReach(const Finger& finger)
{
    const int m = finger.dofCount();
    const Eigen::VectorXd lo = finger.lower(), hi = finger.upper();
    // About 4096 points; past 12 DOFs only the first 12 vary (no hand has such a finger).
    const int varied = std::min(m, 12);
    const int per = varied == 0 ? 1 : std::max(2, static_cast<int>(std::floor(std::pow(4096.0, 1.0 / varied))));
    std::size_t total = 1;
    for (int j = 0; j < varied; ++j)
        total *= static_cast<std::size_t>(per);
    Eigen::AlignedBox3d box;
    Eigen::VectorXd q = 0.5 * (lo + hi);
    for (std::size_t s = 0; s < total; ++s) {
        std::size_t rest = s;
        for (int j = 0; j < varied; ++j) {
            const auto k = static_cast<double>(rest % static_cast<std::size_t>(per));
            rest /= static_cast<std::size_t>(per);
            q[j] = lo[j] + (hi[j] - lo[j]) * k / (per - 1);
        }
        box.extend(fingertipCenter(finger, q));
    }
    return box;
}

Eigen::AlignedBox3d coarseWorkspace(const LoadedTask& loaded)
{
    Eigen::AlignedBox3d box;
    for (const int f : loaded.fingers)
        box.extend(coarseReach(loaded.hand->fingers()[static_cast<std::size_t>(f)]));
    return box;
}

// What buildHandMaps keeps per voxel while it builds a finger's grid: the nearest sample's index
// and distance, then the mark.
constexpr double kMapBytesPerVoxel = sizeof(std::int64_t) + sizeof(double) + sizeof(char);

/// Voxels of the used fingers' grids at this voxel size, from each finger's reach: its extent
/// over the voxel size, plus the margin of at least one voxel of growth the builder adds on
/// either side. A lower bound, as the reach is.
double mapVoxels(const std::vector<Eigen::AlignedBox3d>& reaches, bool planar, double voxel)
{
    double voxels = 0.0;
    for (const Eigen::AlignedBox3d& reach : reaches) {
        double cells = 1.0;
        for (int a = 0; a < (planar ? 2 : 3); ++a)
            cells *= std::ceil((reach.max()[a] - reach.min()[a]) / voxel) + 5.0;
        voxels += cells;
    }
    return voxels;
}

std::string roughNumber(double v)
{
    return v < 1e7 ? fmt::format("{:.0f}", v) : fmt::format("{:.2g}", v);
}

/// Refuses a map_resolution whose voxel grids would not fit the memory limit, before they are
/// allocated; names the finest resolution that fits.
Expected<void> checkMapsFit(const LoadedTask& loaded, const PlanOptions& options)
{
    const double voxel = loaded.task->mapResolution;
    if (!(voxel > 0.0) || !std::isfinite(voxel) || loaded.fingers.empty())
        return {}; // the map builder says what is wrong with these
    std::vector<Eigen::AlignedBox3d> reaches;
    reaches.reserve(loaded.fingers.size());
    for (const int f : loaded.fingers)
        reaches.push_back(coarseReach(loaded.hand->fingers()[static_cast<std::size_t>(f)]));
    const bool planar = loaded.hand->planar();
    const double limit = static_cast<double>(options.memoryLimitBytes);
    const double voxels = mapVoxels(reaches, planar, voxel);
    const double bytes = voxels * kMapBytesPerVoxel;
    if (bytes <= limit)
        return {};
    // The grids shrink with the square (planar) or cube of the voxel size: from there, two
    // significant digits, rounded up to a size that fits (k / scale, so that it prints as such).
    const double power = planar ? 2.0 : 3.0;
    const double guess = voxel * std::pow(bytes / limit, 1.0 / power);
    const double scale = std::pow(10.0, 1.0 - std::floor(std::log10(guess)));
    double k = std::ceil(guess * scale);
    for (int tries = 0; tries < 1000 && mapVoxels(reaches, planar, k / scale) * kMapBytesPerVoxel > limit; ++tries)
        k += 1.0;
    const double fits = k / scale;
    const std::string advice = mapVoxels(reaches, planar, fits) * kMapBytesPerVoxel <= limit
        ? fmt::format("; use a coarser map_resolution (at least {} m)", formatNumber(fits))
        : std::string("; no map resolution fits it");
    return fail(loaded.file.string(), "planner.map_resolution",
                fmt::format("a map resolution of {} m gives workspace maps of about {} voxels, {} MiB, more than the "
                            "limit of {} MiB{}",
                            formatNumber(voxel), roughNumber(voxels), roughNumber(bytes / double(1 << 20)),
                            options.memoryLimitBytes >> 20, advice));
}

const char* const kShrinkSearch = "; reduce the start region, its steps, the orientations or the point count";

/// Refuses a search whose estimate exceeds the memory or time limit. The place is what sets the
/// pose count: Problem 1's start poses, or the region.
Expected<void> checkEstimate(const LoadedTask& loaded, const PlanOptions& options)
{
    const PlanEstimate estimate = estimatePlan(loaded, options);
    const std::string place = loaded.task->problem == 1 ? "problem" : "problem.region";
    if (estimate.bytes > options.memoryLimitBytes)
        return fail(loaded.file.string(), place, "the search would need about " + estimate.summary + kShrinkSearch);
    if (options.timeLimitSeconds > 0.0 && estimate.seconds > options.timeLimitSeconds)
        return fail(loaded.file.string(), place, "the search would take about " + estimate.summary + kShrinkSearch);
    return {};
}

/// Refuses an automatic region of this many start poses; the same words before and after the maps.
Expected<void> checkAutomaticRegion(const LoadedTask& loaded, const PlanOptions& options, double poses)
{
    // Far beyond the limits the estimate is only a figure: keep its products finite.
    const double counted = std::min(poses, 1e15);
    const PlanEstimate e = estimatePlan(loaded, options, static_cast<long long>(counted));
    const bool tooMany = poses > static_cast<double>(kMaxStartPoses);
    if (!tooMany && e.bytes <= options.memoryLimitBytes
        && !(options.timeLimitSeconds > 0.0 && e.seconds > options.timeLimitSeconds))
        return {};
    return fail(loaded.file.string(), "problem.region",
                "the automatic region gives a search of about " + e.summary
                    + (tooMany ? fmt::format(" (more than the limit of {} start poses)", kMaxStartPoses) : std::string())
                    + "; give a box, coarser steps or fewer orientations");
}

} // namespace

Expected<std::shared_ptr<const HandMaps>> prepareMaps(const LoadedTask& loaded, const PlanOptions& options,
                                                      const StopCondition& stop, const ProgressSink& progress,
                                                      std::vector<std::string>* warnings)
{
    if (auto fits = checkMapsFit(loaded, options); !fits)
        return std::unexpected(fits.error());
    MapSettings settings;
    settings.voxelSize = loaded.task->mapResolution;
    Expected<HandMaps> maps = options.cacheDir.empty()
        ? buildHandMaps(*loaded.hand, loaded.fingers, settings, options.threads, stop, progress)
        : loadOrBuildHandMaps(*loaded.hand, loaded.fingers, settings, options.cacheDir, options.threads, stop,
                              progress, warnings);
    if (!maps)
        return std::unexpected(maps.error());
    return std::make_shared<const HandMaps>(std::move(*maps));
}

namespace detail {

std::vector<std::vector<GraspContact>> givenGraspContacts(const LoadedTask& loaded)
{
    const Task& task = *loaded.task;
    const PointShell& shell = loaded.object->shell();
    std::vector<std::vector<GraspContact>> grasps;
    for (const CandidateGrasp& g : task.grasps) {
        std::vector<GraspContact> contacts(task.fingers.size());
        for (const CandidateContact& cc : g.contacts) {
            const auto slot = static_cast<std::size_t>(
                std::find(task.fingers.begin(), task.fingers.end(), cc.finger) - task.fingers.begin());
            GraspContact& gc = contacts[slot];
            gc.finger = loaded.fingers[slot];
            gc.p_O = cc.point;
            if (cc.normal) {
                gc.n_O = cc.normal->normalized();
            } else {
                // The normal of the nearest shell point.
                std::size_t best = 0;
                double bestDistance = std::numeric_limits<double>::infinity();
                for (std::size_t k = 0; k < shell.size(); ++k) {
                    const double d = (shell.points[k] - cc.point).squaredNorm();
                    if (d < bestDistance) {
                        bestDistance = d;
                        best = k;
                    }
                }
                gc.n_O = shell.size() ? shell.normals[best] : Vec3::UnitX();
            }
        }
        grasps.push_back(std::move(contacts));
    }
    return grasps;
}

double quality(const EvaluationSetup& setup, const std::vector<GraspContact>& contacts)
{
    std::vector<Contact> cs;
    cs.reserve(contacts.size());
    for (const GraspContact& gc : contacts)
        cs.push_back(Contact{gc.p_O, gc.n_O});
    return graspQuality(cs, setup.friction).epsilon;
}

std::string enumeratedName(const EvaluationSetup& setup, const std::vector<GraspContact>& contacts)
{
    std::string name;
    for (std::size_t i = 0; i < contacts.size(); ++i)
        name += fmt::format("{}{}#{}", i ? " " : "", setup.fingers[i]->name, contacts[i].shellIndex);
    return name;
}

GraspContact shellContact(const EvaluationSetup& setup, std::size_t slot, int k)
{
    const PointShell& shell = setup.loaded->object->shell();
    GraspContact gc;
    gc.finger = setup.fingerIndices[slot];
    gc.shellIndex = k;
    gc.p_O = shell.points[static_cast<std::size_t>(k)];
    gc.n_O = shell.normals[static_cast<std::size_t>(k)];
    return gc;
}

void fillParameters(const EvaluationSetup& setup, const LoadedTask& loaded, PlanResult& r)
{
    const Task& task = *loaded.task;
    r.problem = task.problem;
    r.planar = loaded.hand->planar();
    r.mu = setup.friction.mu;
    r.coneEdges = setup.friction.edges;
    r.torqueScale = setup.friction.torqueScale;
    r.lambdaQ = setup.lambdaQ;
    r.lambdaA = setup.lambdaA;
    r.forceModel = setup.frictionForces ? "friction" : "min-norm";
    r.viaPoints = setup.viaCount();
    for (const Finger* f : setup.fingers)
        r.fingers.push_back(f->name);
}

bool furtherThan(const CandidateResult& a, int via, Rejection reason)
{
    if (a.rejectedAtVia != via)
        return a.rejectedAtVia > via;
    return static_cast<int>(a.rejection) > static_cast<int>(reason);
}

} // namespace detail

namespace {

using detail::enumeratedName;
using detail::shellContact;
using detail::quality;

/// A valid enumerated candidate, kept compactly until the run's max Q is known.
struct CompactCandidate {
    std::array<int, kMaxEnumeratedFingers> shell{};
    double qualityEpsilon = 0.0;
    PenaltyParts parts;
    double penaltyWithoutFc = 0.0;
};

struct ArrayHash {
    std::size_t operator()(const std::array<int, kMaxEnumeratedFingers>& a) const noexcept
    {
        std::size_t h = 1469598103934665603ull;
        for (int v : a)
            h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
        return h;
    }
};

/// The run's counts, per pose and summed.
struct SearchCounts {
    std::array<long long, kRejectionCount> rejections{};
    long long evaluations = 0, ikSolves = 0, qualityEvaluations = 0;
    bool pruned = false;
    void add(const SearchCounts& o)
    {
        for (std::size_t r = 0; r < kRejectionCount; ++r)
            rejections[r] += o.rejections[r];
        evaluations += o.evaluations;
        ikSolves += o.ikSolves;
        qualityEvaluations += o.qualityEvaluations;
        pruned = pruned || o.pruned;
    }
};

/// What a worker makes of one pose (reused from pose to pose); the pose itself is evaluated in place.
struct PoseOutput : SearchCounts {
    StartPoseResult* pose = nullptr;
    std::vector<CandidateResult> candidates;  // given grasps: all; enumerated: none (see compact)
    std::vector<CompactCandidate> compact;     // enumerated: valid ones (possibly pruned)
    // The rejected candidate that got furthest: what a pose without a valid one reports.
    struct Furthest {
        Rejection rejection = Rejection::None;
        int rejectedAtVia = -1;
        std::string detail;
    } furthest;
    bool hasFurthest = false;
    void keepIfFurthest(const CandidateResult& c)
    {
        if (hasFurthest && !detail::furtherThan(c, furthest.rejectedAtVia, furthest.rejection))
            return;
        furthest.rejection = c.rejection;
        furthest.rejectedAtVia = c.rejectedAtVia;
        furthest.detail = c.detail;
        hasFurthest = true;
    }

    /// Ready for the next pose, keeping the storage.
    void clear()
    {
        pose = nullptr;
        candidates.clear();
        compact.clear();
        furthest.rejection = Rejection::None;
        furthest.rejectedAtVia = -1;
        furthest.detail.clear();
        hasFurthest = false;
        static_cast<SearchCounts&>(*this) = SearchCounts{};
    }
};

/// Everything a worker made, pose after pose: the candidates of its k-th pose are
/// candidates[candidateStart[k], candidateStart[k + 1]), likewise the compact ones; the counts
/// are summed over its completed poses.
struct WorkerOutput : SearchCounts {
    std::vector<CandidateResult> candidates;
    std::vector<CompactCandidate> compact;
    std::vector<std::size_t> candidateStart{0}, compactStart{0};

    /// Appends a pose's output; returns its k.
    std::size_t add(PoseOutput& o)
    {
        std::move(o.candidates.begin(), o.candidates.end(), std::back_inserter(candidates));
        compact.insert(compact.end(), o.compact.begin(), o.compact.end());
        candidateStart.push_back(candidates.size());
        compactStart.push_back(compact.size());
        SearchCounts::add(o);
        return candidateStart.size() - 2;
    }
};

class ProgressThrottle {
public:
    ProgressThrottle(const ProgressSink& sink, long long total)
        : m_sink(sink)
        , m_total(total)
    {
    }
    void step()
    {
        const long long done = ++m_done;
        if (!m_sink)
            return;
        const auto now = std::chrono::steady_clock::now();
        std::lock_guard lock(m_mutex);
        if (done < m_total && now - m_last < std::chrono::milliseconds(50))
            return;
        m_last = now;
        m_sink(Progress{"planning", m_total ? double(done) / double(m_total) : 1.0, done, m_total});
    }

private:
    const ProgressSink& m_sink;
    long long m_total;
    std::atomic<long long> m_done{0};
    std::mutex m_mutex;
    std::chrono::steady_clock::time_point m_last{};
};

/// Keeps the candidates that can still be a pose's best or among the top K for any final max Q:
/// the Pareto front of (low P without fc, high Q) and the lowest P-without-fc ones.
void pruneCompact(std::vector<CompactCandidate>& v, std::size_t keepLowest)
{
    std::sort(v.begin(), v.end(), [](const CompactCandidate& a, const CompactCandidate& b) {
        if (a.penaltyWithoutFc != b.penaltyWithoutFc)
            return a.penaltyWithoutFc < b.penaltyWithoutFc;
        return a.shell < b.shell;
    });
    std::vector<CompactCandidate> out;
    double bestQ = -1.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i < keepLowest || v[i].qualityEpsilon > bestQ)
            out.push_back(v[i]);
        bestQ = std::max(bestQ, v[i].qualityEpsilon);
    }
    std::sort(out.begin(), out.end(), [](const CompactCandidate& a, const CompactCandidate& b) { return a.shell < b.shell; });
    v = std::move(out);
}

class FastPlanner {
public:
    FastPlanner(const LoadedTask& loaded, const HandMaps& maps, const PlanOptions& options, const StopCondition& stop)
        : m_loaded(loaded)
        , m_setup(makeSetup(loaded, maps))
        , m_options(options)
        , m_stop(stop)
    {
        m_given = detail::givenGraspContacts(loaded);
        for (const auto& g : m_given)
            m_givenQuality.push_back(quality(m_setup, g));
        m_enumerate = loaded.task->enumerateGrasps || loaded.task->grasps.empty();
        m_stride = std::max(1, loaded.task->graspStride);
        // Valid grasps kept per start pose until max Q is known: a quarter of the memory budget.
        const double poses = std::max<double>(1.0, static_cast<double>(estimatePlan(loaded, options).startPoses));
        m_perPoseCap = static_cast<std::size_t>(std::clamp(
            static_cast<double>(options.memoryLimitBytes) / 4.0 / (poses * sizeof(CompactCandidate)), 64.0, 4096.0));
    }

    const EvaluationSetup& setup() const { return m_setup; }
    bool enumerates() const { return m_enumerate; }

    void evaluatePose(PoseOutput& out)
    {
        StartPoseResult& pose = *out.pose;
        std::string palmDetail;
        const int palmVia = palmCollisionVia(m_setup, pose.X_HO, &palmDetail);
        pose.evaluated = true;
        if (m_enumerate)
            evaluateEnumerated(out, palmVia, palmDetail);
        else
            evaluateGiven(out, palmVia, palmDetail);
    }

private:
    void evaluateGiven(PoseOutput& out, int palmVia, const std::string& palmDetail)
    {
        StartPoseResult& pose = *out.pose;
        const std::size_t n = m_setup.fingers.size();
        std::vector<char> reach(n, 0), feas(n, 0);
        for (std::size_t g = 0; g < m_given.size(); ++g) {
            const std::vector<FingerTrack> tracks = trackCandidate(m_setup, pose.X_HO, m_given[g], palmVia);
            std::vector<const FingerTrack*> ptrs(n);
            for (std::size_t i = 0; i < n; ++i) {
                out.ikSolves += tracks[i].ikSolves;
                reach[i] |= tracks[i].reachableAtStart;
                feas[i] |= tracks[i].feasibleAtStart;
                ptrs[i] = &tracks[i];
            }
            // One candidate object per worker, its storage reused from pose to pose; a copy is
            // kept only if it is reported.
            CandidateResult& c = m_candidate;
            c.startPose = pose.index;
            c.grasp = static_cast<int>(g);
            c.name = m_loaded.task->grasps[g].name;
            c.contacts = m_given[g];
            c.qualityEpsilon = m_givenQuality[g];
            evaluateCandidate(m_setup, pose.X_HO, palmVia, palmDetail, ptrs, c, false);
            ++out.evaluations;
            ++out.rejections[static_cast<std::size_t>(c.rejection)];
            ++pose.evaluatedCandidates;
            if (c.valid())
                ++pose.validCandidates;
            else
                out.keepIfFurthest(c);
            // Problem 1 reports every candidate; otherwise only valid ones can be reported.
            if (c.valid() || m_loaded.task->problem == 1)
                out.candidates.push_back(c);
        }
        classify(pose, palmVia, reach, feas);
        if (out.hasFurthest && pose.validCandidates == 0) {
            pose.rejection = out.furthest.rejection;
            pose.rejectedAtVia = out.furthest.rejectedAtVia;
            pose.detail = out.furthest.detail;
        }
    }

    /// A pose the stop cut short: blank, as a pose the run never reached, and nothing of it in the
    /// run's counts, so that a partial result describes exactly its evaluated poses.
    static void discard(PoseOutput& out)
    {
        StartPoseResult* const sampled = out.pose;
        StartPoseResult blank;
        blank.index = sampled->index;
        blank.X_HO = sampled->X_HO;
        blank.position = sampled->position;
        blank.rpy = sampled->rpy;
        blank.gridIndex = sampled->gridIndex;
        blank.orientationIndex = sampled->orientationIndex;
        out.clear();
        out.pose = sampled;
        *sampled = std::move(blank);
    }

    void classify(StartPoseResult& pose, int palmVia, const std::vector<char>& reach, const std::vector<char>& feas)
    {
        const bool allReach = std::all_of(reach.begin(), reach.end(), [](char c) { return c != 0; });
        const bool allFeas = std::all_of(feas.begin(), feas.end(), [](char c) { return c != 0; });
        pose.set = PoseSet::X;
        if (palmVia != 0 && allReach) {
            pose.set = PoseSet::XReach;
            if (allFeas)
                pose.set = PoseSet::XFeas;
        }
        if (pose.validCandidates > 0)
            pose.set = PoseSet::XFinal;
    }

    void evaluateEnumerated(PoseOutput& out, int palmVia, const std::string& palmDetail)
    {
        StartPoseResult& pose = *out.pose;
        const std::size_t n = m_setup.fingers.size();
        const PointShell& shell = m_loaded.object->shell();
        std::vector<char> reach(n, 0), feas(n, 0);
        if (palmVia == 0) {
            classify(pose, palmVia, reach, feas);
            pose.rejection = Rejection::PalmCollision;
            pose.rejectedAtVia = 0;
            pose.detail = palmDetail;
            return;
        }
        // Per-finger pruning: a contact stays only if its finger can follow it over the whole motion.
        std::vector<std::vector<int>> points(n);
        std::vector<std::vector<FingerTrack>> tracks(n);
        Rejection furthestReason = Rejection::None;
        int furthestVia = -1;
        std::string furthestDetail;
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t k = 0; k < shell.size(); k += static_cast<std::size_t>(m_stride)) {
                if ((k & 63) == 0 && m_stop.stopRequested()) {
                    discard(out);
                    return;
                }
                // Past a palm collision no candidate survives: the start is all the sets need.
                FingerTrack t = trackFinger(m_setup, static_cast<int>(i), pose.X_HO, shell.points[k], shell.normals[k],
                                            palmVia >= 0 ? palmVia : -1);
                out.ikSolves += t.ikSolves;
                reach[i] |= t.reachableAtStart;
                feas[i] |= t.feasibleAtStart;
                if (!t.ok()) {
                    if (t.failedVia > furthestVia
                        || (t.failedVia == furthestVia && static_cast<int>(t.rejection) > static_cast<int>(furthestReason))) {
                        furthestVia = t.failedVia;
                        furthestReason = t.rejection;
                        furthestDetail = trackDetail(m_setup, static_cast<int>(i), t);
                    }
                    continue;
                }
                points[i].push_back(static_cast<int>(k));
                tracks[i].push_back(std::move(t));
            }
        }
        if (palmVia > 0 && furthestVia <= palmVia) {
            furthestVia = palmVia;
            furthestReason = Rejection::PalmCollision;
            furthestDetail = palmDetail;
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (points[i].empty() || palmVia >= 0) {
                classify(pose, palmVia, reach, feas);
                pose.rejection = furthestReason;
                pose.rejectedAtVia = furthestVia;
                pose.detail = furthestDetail;
                return;
            }
        }

        // Every combination of the surviving contacts.
        std::vector<std::size_t> idx(n, 0);
        std::vector<const FingerTrack*> ptrs(n);
        CandidateResult c;
        c.startPose = pose.index;
        c.contacts.resize(n);
        const std::size_t perPoseCap = m_perPoseCap;
        const std::size_t keepLowest = static_cast<std::size_t>(std::max(16, 2 * m_options.topK));
        long long counter = 0;
        for (;;) {
            if ((++counter & 255) == 0 && m_stop.stopRequested()) {
                discard(out);
                return;
            }
            std::array<int, kMaxEnumeratedFingers> key{};
            key.fill(-1);
            for (std::size_t i = 0; i < n; ++i) {
                const int k = points[i][idx[i]];
                key[i] = k;
                c.contacts[i] = shellContact(m_setup, i, k);
                ptrs[i] = &tracks[i][idx[i]];
            }
            // Finger–finger collision at the start is checked first (it precedes force closure,
            // and saves computing Q_g for grasps the fingers cannot form).
            if (auto hit = fingersCollide(m_setup, ptrs, 0)) {
                c.qualityEpsilon = 0.0; // not needed, not computed
                c.rejection = Rejection::FingerFinger;
                c.rejectedAtVia = 0;
                c.detail = *hit;
            } else {
                auto cached = m_qualityCache.find(key);
                if (cached == m_qualityCache.end()) {
                    if (m_qualityCache.size() >= kQualityCacheEntries)
                        m_qualityCache.clear(); // a cache: bounded memory, same results

                    cached = m_qualityCache.emplace(key, quality(m_setup, c.contacts)).first;
                    ++out.qualityEvaluations;
                }
                c.qualityEpsilon = cached->second;
                if (c.qualityEpsilon <= 0.0) {
                    c.rejection = Rejection::NotForceClosure;
                    c.rejectedAtVia = 0;
                    c.detail = "the grasp is not force closure";
                } else {
                    evaluateCandidate(m_setup, pose.X_HO, palmVia, palmDetail, ptrs, c, false);
                }
            }
            ++out.evaluations;
            ++pose.evaluatedCandidates;
            ++out.rejections[static_cast<std::size_t>(c.rejection)];
            if (c.valid()) {
                ++pose.validCandidates;
                CompactCandidate cc;
                cc.shell = key;
                cc.qualityEpsilon = c.qualityEpsilon;
                cc.parts = c.parts;
                cc.penaltyWithoutFc = c.penaltyWithoutFc;
                out.compact.push_back(cc);
                if (out.compact.size() > 2 * perPoseCap) {
                    pruneCompact(out.compact, keepLowest);
                    out.pruned = true;
                }
            } else {
                out.keepIfFurthest(c);
            }
            // Next combination (odometer order: last finger fastest).
            std::size_t i = n;
            while (i > 0) {
                --i;
                if (++idx[i] < points[i].size())
                    break;
                idx[i] = 0;
                if (i == 0) {
                    i = n + 1;
                    break;
                }
            }
            if (i == n + 1)
                break;
        }
        if (out.compact.size() > perPoseCap) {
            pruneCompact(out.compact, keepLowest);
            out.pruned = true;
        }
        classify(pose, palmVia, reach, feas);
        if (pose.validCandidates == 0 && out.hasFurthest) {
            pose.rejection = out.furthest.rejection;
            pose.rejectedAtVia = out.furthest.rejectedAtVia;
            pose.detail = out.furthest.detail;
        }
    }

    const LoadedTask& m_loaded;
    EvaluationSetup m_setup;
    const PlanOptions& m_options;
    const StopCondition& m_stop;
    std::vector<std::vector<GraspContact>> m_given;
    std::vector<double> m_givenQuality;
    bool m_enumerate = false;
    int m_stride = 1;
    std::size_t m_perPoseCap = 4096;
    static constexpr std::size_t kQualityCacheEntries = 1u << 22;
    // Q_g depends only on the contacts in O: computed once per grasp. One cache per worker.
    std::unordered_map<std::array<int, kMaxEnumeratedFingers>, double, ArrayHash> m_qualityCache;
    CandidateResult m_candidate; // evaluateGiven's, reused
};

} // namespace

namespace detail {

/// Re-evaluates a kept candidate with per-via details.
void recordDetails(const EvaluationSetup& setup, const Pose& X_HO_start, double maxQuality, CandidateResult& c)
{
    const std::size_t n = c.contacts.size();
    std::vector<FingerTrack> tracks(n);
    std::vector<const FingerTrack*> ptrs(n);
    for (std::size_t i = 0; i < n; ++i) {
        tracks[i] = trackFinger(setup, static_cast<int>(i), X_HO_start, c.contacts[i].p_O, c.contacts[i].n_O);
        ptrs[i] = &tracks[i];
    }
    std::string palmDetail;
    const int palmVia = palmCollisionVia(setup, X_HO_start, &palmDetail);
    evaluateCandidate(setup, X_HO_start, palmVia, palmDetail, ptrs, c, true);
    applyQualityPenalty(setup.viaCount(), maxQuality, c);
}

} // namespace detail

Expected<PlanResult> planReference(const LoadedTask& loaded, const HandMaps& maps, const PlanOptions& options,
                                   const StopCondition& stop, const ProgressSink& progress);

namespace {

/// Runs work(t) for t in [0, threads) on as many threads (this one alone for 1) and waits for them.
template <class Work>
void runOnThreads(int threads, const Work& work)
{
    if (threads <= 1) {
        work(0);
        return;
    }
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t)
        pool.emplace_back(work, t);
}

} // namespace

Expected<PlanResult> plan(const LoadedTask& loaded, const HandMaps& maps, const PlanOptions& options,
                          const StopCondition& stop, const ProgressSink& progress)
{
    if (loaded.fingers.size() > static_cast<std::size_t>(kMaxEnumeratedFingers) && loaded.task->enumerateGrasps)
        return fail(loaded.file.string(), "hand.fingers",
                    fmt::format("grasp enumeration supports up to {} fingers, found {}", kMaxEnumeratedFingers,
                                loaded.fingers.size()));
    if (options.shardCount < 1 || options.shardIndex < 0 || options.shardIndex >= options.shardCount)
        return fail("", "shard", fmt::format("shard {}/{} is not a valid slice", options.shardIndex + 1, options.shardCount));
    if (auto fits = checkEstimate(loaded, options); !fits)
        return std::unexpected(fits.error());
    if (loaded.task->problem != 1 && loaded.task->region.automatic) {
        // The maps give the automatic region's box: count its poses before sampling them.
        const Eigen::AlignedBox3d box = startRegionBox(loaded, mapWorkspace(maps));
        if (auto fits = checkAutomaticRegion(loaded, options, startPoseCount(loaded, box)); !fits)
            return std::unexpected(fits.error());
    }
    if (options.reference)
        return planReference(loaded, maps, options, stop, progress);

    const auto started = std::chrono::steady_clock::now();
    const int topK = options.topK >= 0 ? options.topK : loaded.task->topK;
    FastPlanner prototype(loaded, maps, options, stop);
    const EvaluationSetup& setup = prototype.setup();

    PlanResult result;
    detail::fillParameters(setup, loaded, result);
    result.topK = topK;
    std::vector<StartPoseResult> all = sampleStartPoses(loaded, &maps);
    result.totalStartPoses = static_cast<long long>(all.size());
    if (options.shardCount > 1)
        result.shard = fmt::format("{}/{}", options.shardIndex + 1, options.shardCount);
    // The poses are evaluated in place.
    if (options.shardCount > 1) {
        result.poses.reserve(all.size() / static_cast<std::size_t>(options.shardCount) + 1);
        for (StartPoseResult& p : all)
            if (p.index % options.shardCount == options.shardIndex)
                result.poses.push_back(std::move(p));
    } else {
        result.poses = std::move(all);
    }
    const std::size_t poseCount = result.poses.size();

    int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, std::max<int>(1, static_cast<int>(poseCount)));
    result.threads = threads;
    ProgressThrottle throttle(progress, static_cast<long long>(poseCount));
    // One planner (evaluation setup, collision model, caches) per worker, kept for the details.
    std::vector<std::unique_ptr<FastPlanner>> planners(static_cast<std::size_t>(threads));
    auto plannerOf = [&](int t) -> FastPlanner& {
        auto& planner = planners[static_cast<std::size_t>(t)];
        if (!planner)
            planner = std::make_unique<FastPlanner>(loaded, maps, options, stop);
        return *planner;
    };
    std::vector<WorkerOutput> made(static_cast<std::size_t>(threads));
    // Which worker evaluated each pose, and as its how-manieth: to gather in pose order.
    struct Owner {
        int worker = -1;
        std::size_t k = 0;
    };
    std::vector<Owner> owners(poseCount);
    std::atomic<std::size_t> next{0};
    auto work = [&](int t) {
        FastPlanner& planner = plannerOf(t);
        WorkerOutput& mine = made[static_cast<std::size_t>(t)];
        PoseOutput scratch;
        for (;;) {
            const std::size_t i = next.fetch_add(1);
            if (i >= poseCount || stop.stopRequested())
                return;
            scratch.clear();
            scratch.pose = &result.poses[i];
            planner.evaluatePose(scratch);
            owners[i] = {t, mine.add(scratch)};
            throttle.step();
        }
    };
    runOnThreads(threads, work);
    result.partial = stop.stopRequested();

    // Gather in pose order, so the result does not depend on the thread count.
    std::vector<CandidateResult> candidates;
    std::size_t candidateCount = 0;
    for (const WorkerOutput& w : made)
        candidateCount += w.candidates.size() + w.compact.size();
    candidates.reserve(candidateCount);
    // The shell points of each enumerated candidate (none for a given grasp's).
    std::vector<std::array<int, kMaxEnumeratedFingers>> shells;
    shells.reserve(candidateCount);
    SearchCounts total;
    for (const WorkerOutput& w : made)
        total.add(w);
    for (std::size_t k = 0; k < kRejectionCount; ++k)
        result.rejections[k] += total.rejections[k];
    result.evaluations += total.evaluations;
    result.ikSolves += total.ikSolves;
    result.qualityEvaluations += total.qualityEvaluations;
    const bool pruned = total.pruned;
    for (std::size_t p = 0; p < poseCount; ++p) {
        const Owner& owner = owners[p];
        if (owner.worker < 0)
            continue; // never reached
        WorkerOutput& w = made[static_cast<std::size_t>(owner.worker)];
        for (std::size_t c = w.candidateStart[owner.k]; c < w.candidateStart[owner.k + 1]; ++c) {
            candidates.push_back(std::move(w.candidates[c]));
            shells.emplace_back();
        }
        // Enumerated candidates get their contacts and name once ranked, and only if kept.
        for (std::size_t c = w.compactStart[owner.k]; c < w.compactStart[owner.k + 1]; ++c) {
            const CompactCandidate& cc = w.compact[c];
            CandidateResult r;
            r.startPose = result.poses[p].index;
            r.qualityEpsilon = cc.qualityEpsilon;
            r.parts = cc.parts;
            r.penaltyWithoutFc = cc.penaltyWithoutFc;
            candidates.push_back(std::move(r));
            shells.push_back(cc.shell);
        }
    }
    // Candidates refer to poses by their position in result.poses.
    // (Poses are sampled with indices 0…N−1; a shard holds every shardCount-th from shardIndex.)
    std::vector<int> position(static_cast<std::size_t>(result.totalStartPoses), -1);
    for (std::size_t p = 0; p < result.poses.size(); ++p)
        position[static_cast<std::size_t>(result.poses[p].index)] = static_cast<int>(p);
    for (CandidateResult& c : candidates)
        c.startPose = position[static_cast<std::size_t>(c.startPose)];
    if (pruned)
        result.warnings.push_back("many valid grasps per start pose: kept the Pareto front of (P without the quality "
                                  "part, Q) and the lowest ones; the best per pose is exact, the top K list may omit "
                                  "runners-up");
    const bool keepAll = loaded.task->problem == 1 && !prototype.enumerates();
    std::vector<int> keptFrom;
    detail::finish(setup.viaCount(), candidates, result, topK, keepAll, options.shardCount > 1, &keptFrom);
    if (prototype.enumerates()) {
        for (std::size_t k = 0; k < keptFrom.size(); ++k) {
            CandidateResult& c = result.candidates[k];
            const auto& key = shells[static_cast<std::size_t>(keptFrom[k])];
            for (std::size_t i = 0; i < setup.fingers.size(); ++i)
                c.contacts.push_back(shellContact(setup, i, key[i]));
            c.name = enumeratedName(setup, c.contacts);
        }
    }
    // Per-via details of the reported valid candidates (ranked first). A stopped run returns at
    // once: it details only the top K.
    // Each candidate is detailed on its own, so the threads share them out in any order.
    std::vector<CandidateResult*> toDetail;
    for (CandidateResult& c : result.candidates) {
        if (!c.valid() || (result.partial && std::ssize(toDetail) >= topK))
            continue;
        toDetail.push_back(&c);
    }
    std::atomic<std::size_t> nextDetail{0};
    auto detailWork = [&](int t) {
        const FastPlanner& planner = plannerOf(t);
        for (;;) {
            const std::size_t i = nextDetail.fetch_add(1);
            if (i >= toDetail.size())
                return;
            CandidateResult& c = *toDetail[i];
            detail::recordDetails(planner.setup(), result.poses[static_cast<std::size_t>(c.startPose)].X_HO,
                                  result.maxQuality, c);
        }
    };
    runOnThreads(std::clamp(threads, 1, std::max<int>(1, static_cast<int>(toDetail.size()))), detailWork);
    result.elapsedSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

Expected<void> checkSearchFits(const LoadedTask& loaded, const PlanOptions& options)
{
    if (auto fits = checkMapsFit(loaded, options); !fits)
        return fits;
    if (auto fits = checkEstimate(loaded, options); !fits)
        return fits;
    if (loaded.task->problem != 1 && loaded.task->region.automatic) {
        const Eigen::AlignedBox3d box = startRegionBox(loaded, coarseWorkspace(loaded));
        return checkAutomaticRegion(loaded, options, startPoseCount(loaded, box));
    }
    return {};
}

long long automaticStartPoses(const LoadedTask& loaded)
{
    if (loaded.task->problem == 1 || !loaded.task->region.automatic)
        return -1;
    const double poses = startPoseCount(loaded, startRegionBox(loaded, coarseWorkspace(loaded)));
    return static_cast<long long>(std::min(poses, 1e15)); // far beyond any limit: only a figure
}

PlanEstimate estimatePlan(const LoadedTask& loaded, const PlanOptions& options, long long knownStartPoses)
{
    PlanEstimate e;
    const Task& task = *loaded.task;
    if (knownStartPoses >= 0) {
        e.startPoses = knownStartPoses;
    } else if (task.problem == 1) {
        e.startPoses = static_cast<long long>(task.startPoses.size());
    } else {
        e.startPoses = 1;
        for (int a = 0; a < 3; ++a) {
            e.startPoses *= task.region.automatic ? 1 : sampleCount(task.region.min[a], task.region.max[a], task.region.step[a]);
            e.startPoses *= sampleCount(task.region.rpyMin[a], task.region.rpyMax[a], task.region.rpyStep[a]);
        }
    }
    e.startPoses = (e.startPoses + options.shardCount - 1) / std::max(1, options.shardCount);
    e.viaPoints = task.viaPoints;
    const double fingers = static_cast<double>(loaded.fingers.size());
    const bool enumerate = task.enumerateGrasps || task.grasps.empty();
    // The shell points enumeration visits: every graspStride-th from the first.
    const auto stride = static_cast<std::size_t>(std::max(1, task.graspStride));
    const std::size_t visited = (loaded.object->shell().size() + stride - 1) / stride;
    const double points = static_cast<double>(visited);
    const double poses = static_cast<double>(e.startPoses), via = static_cast<double>(e.viaPoints);
    const double grasps = static_cast<double>(task.grasps.size());
    // In floating point: a search far beyond any limit must still give a figure, not overflow.
    const double checks = enumerate ? poses * via * points * fingers : poses * via * grasps * fingers;
    const double evaluations = enumerate ? 0.0 : poses * grasps;
    const double bytes = poses * (sizeof(StartPoseResult) + 256) + evaluations * (sizeof(CandidateResult) + 128);
    auto whole = [](double v) {
        return v < 9.2e18 ? static_cast<long long>(v) : std::numeric_limits<long long>::max();
    };
    e.perFingerChecks = whole(checks);
    e.candidateEvaluations = whole(evaluations);
    e.bytes = bytes < 1.8e19 ? static_cast<std::size_t>(bytes) : std::numeric_limits<std::size_t>::max();
    // Most per-finger checks stop at the voxel pre-filter; about a microsecond each on average.
    e.seconds = checks * 1e-6 + evaluations * 2e-5;
    e.summary = fmt::format("{} start poses × {} via points, {} per-finger checks, {} MiB, {:.0f} s", e.startPoses,
                            e.viaPoints, e.perFingerChecks, e.bytes >> 20, e.seconds);
    return e;
}

} // namespace dexplan

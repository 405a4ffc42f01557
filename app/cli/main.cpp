// dexplan-cli: plans in-hand manipulation from task files, headless.

#include "app/cli/heatmap.h"

#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "core/model/task.h"
#include "core/planning/planner.h"
#include "core/planning/result_io.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace dexplan;

// Exit codes (docs/cli.md).
enum Exit {
    kOk = 0,           // done; at least one valid solution
    kUsage = 1,        // bad command line
    kInput = 2,        // a task, hand, object or result file could not be used
    kRefused = 3,      // the search was estimated too large and not started
    kStopped = 4,      // interrupted; the partial result was written
    kOutput = 5,       // an output file could not be written
    kNoSolution = 6,   // done, but no valid solution exists
};

const char* kUsageText = R"(usage:
  dexplan-cli info TASK.json
  dexplan-cli plan TASK.json -o RESULT.json [options]
  dexplan-cli merge -o RESULT.json SLICE.json... [--top-k K]
  dexplan-cli maps TASK.json [--cache DIR | --no-cache] [--threads N]
  dexplan-cli --version | --help

plan options:
  -o, --output FILE     result file (JSON); required
  --threads N           worker threads (default: all cores)
  --reference           the literal reference evaluator (one thread, no pruning)
  --top-k K             candidates reported overall besides the best per start pose
  --shard K/N           evaluate only the K-th of N slices of the start poses
  --csv FILE            also write the start-pose table as CSV
  --heatmap FILE.png    also write the heat map of the best P per start position
  --heatmap-axes UV     axes of the heat map: xy (default), xz or yz
  --cache DIR           map cache folder (default: $XDG_CACHE_HOME/dexplan/maps)
  --no-cache            build the maps without reading or writing a cache
  --no-timings          leave elapsed time and thread count out of the result
  --time-limit S        refuse searches estimated to take longer than S seconds
  -q, --quiet           only errors on stderr
  -v, --verbose         more detail on stderr
exit codes: 0 done, 1 usage, 2 bad input, 3 refused, 4 interrupted, 5 output error, 6 no solution
)";

StopCondition g_stop;

void onSignal(int)
{
    g_stop.cancel();
}

int usage(const std::string& message)
{
    std::cerr << "dexplan-cli: " << message << "\n\n" << kUsageText;
    return kUsage;
}

std::filesystem::path defaultCacheDir()
{
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return std::filesystem::path(xdg) / "dexplan" / "maps";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".cache" / "dexplan" / "maps";
    return {};
}

int info(const std::filesystem::path& file)
{
    auto loaded = loadTask(file);
    if (!loaded) {
        std::cerr << "dexplan-cli: " << loaded.error().toString() << '\n';
        return kInput;
    }
    const Task& t = *loaded->task;
    const HandModel& hand = *loaded->hand;
    const ObjectModel& object = *loaded->object;
    std::cout << fmt::format("task        {}\n", t.name.empty() ? file.filename().string() : t.name);
    if (!t.description.empty())
        std::cout << fmt::format("            {}\n", t.description);
    std::cout << fmt::format("problem     {} ({})\n", t.problem,
                             t.problem == 1 ? "optimal grasp at given start poses"
                             : t.problem == 2 ? "optimal start pose for given grasps"
                                              : "optimal start pose and grasp");
    std::cout << fmt::format("hand        {} ({}, {} fingers, {})\n", hand.name(), hand.profilePath().string(),
                             hand.fingers().size(), hand.planar() ? "planar" : "spatial");
    for (std::size_t i = 0; i < hand.fingers().size(); ++i) {
        const Finger& f = hand.fingers()[i];
        const bool used = std::find(loaded->fingers.begin(), loaded->fingers.end(), static_cast<int>(i)) != loaded->fingers.end();
        std::cout << fmt::format("  {} {:<10} tip {} r = {} m, γ = {:.0f}°, {} DOF\n", used ? "*" : " ", f.name, f.tipLink,
                                 f.tipRadius, f.contactAngle * 180.0 / M_PI, f.dofCount());
        for (const FingerDof& d : f.dofs)
            std::cout << fmt::format("      {:<24} [{:8.2f}°, {:8.2f}°]  effort {} \n", d.joint, d.lower * 180.0 / M_PI,
                                     d.upper * 180.0 / M_PI, d.effort);
    }
    const char* kinds[] = {"mesh", "box", "rectangle", "sphere", "cylinder"};
    const Eigen::AlignedBox3d b = object.bounds();
    std::cout << fmt::format("object      {}{}, {:.4g} kg, extent {:.4g} × {:.4g} × {:.4g} m\n",
                             kinds[static_cast<int>(object.kind())],
                             object.kind() == ObjectKind::Mesh ? " " + t.object.mesh.string() : std::string(), object.mass(),
                             b.sizes().x(), b.sizes().y(), b.sizes().z());
    std::cout << fmt::format("point shell {} points (spacing {} m)\n", object.shell().size(), t.object.spacing);
    std::cout << fmt::format("motion      {} waypoints, {} via points\n", t.waypoints.size(), t.viaPoints);
    for (const Motion& m : t.waypoints) {
        const Vec3 rpy = rpyFromRotation(m.dR) * 180.0 / M_PI;
        std::cout << fmt::format("            Δp = ({:.4g}, {:.4g}, {:.4g}) m, Δrpy = ({:.4g}, {:.4g}, {:.4g})°\n", m.dp.x(),
                                 m.dp.y(), m.dp.z(), rpy.x(), rpy.y(), rpy.z());
    }
    const Vec3 f = t.externalForce(object.mass());
    std::cout << fmt::format("load        f = ({:.4g}, {:.4g}, {:.4g}) N, τ = ({:.4g}, {:.4g}, {:.4g}) N·m\n", f.x(), f.y(),
                             f.z(), t.torqueExt.x(), t.torqueExt.y(), t.torqueExt.z());
    std::cout << fmt::format("friction    μ = {}, {} cone edges, force model {}\n", t.mu, hand.planar() ? 2 : t.coneEdges,
                             forceModelName(t.forceModel));
    const PlanEstimate e = estimatePlan(*loaded, PlanOptions{}, automaticStartPoses(*loaded));
    std::cout << fmt::format("start poses {}\n", t.problem != 1 && t.region.automatic
                                                      ? fmt::format("about {} (automatic region over the fingers' reach)", e.startPoses)
                                                      : std::to_string(e.startPoses));
    std::cout << fmt::format("grasps      {}\n", t.enumerateGrasps || t.grasps.empty()
                                                     ? fmt::format("enumerated from the point shell (every {} point)", t.graspStride)
                                                     : fmt::format("{} given", t.grasps.size()));
    std::cout << fmt::format("estimate    {}\n", e.summary);
    return kOk;
}

struct PlanArgs {
    std::filesystem::path task, output, csv, heatmap, cache;
    int axisU = 0, axisV = 1;
    bool noCache = false, noTimings = false, quiet = false, verbose = false;
    PlanOptions options;
};

int plan(const PlanArgs& a)
{
    // Wall time per phase, for -v.
    using Clock = std::chrono::steady_clock;
    Clock::time_point mark = Clock::now();
    auto lap = [&mark] {
        const Clock::time_point now = Clock::now();
        const double seconds = std::chrono::duration<double>(now - mark).count();
        mark = now;
        return seconds;
    };
    auto loaded = loadTask(a.task);
    const double loadSeconds = lap();
    if (!loaded) {
        std::cerr << "dexplan-cli: " << loaded.error().toString() << '\n';
        return kInput;
    }
    PlanOptions options = a.options;
    options.cacheDir = a.noCache ? std::filesystem::path() : (a.cache.empty() ? defaultCacheDir() : a.cache);

    std::mutex printing;
    std::string lastStage;
    int lastTenth = -1;
    const bool terminal = ::isatty(2) != 0;
    ProgressSink progress;
    if (!a.quiet)
        progress = [&](const Progress& p) {
            std::lock_guard lock(printing);
            if (terminal) {
                // One updating line per stage.
                std::fprintf(stderr, "\r%-10s %5.1f%%  (%lld/%lld)   ", p.stage.c_str(), 100.0 * p.fraction, p.done, p.total);
                if (p.fraction >= 1.0)
                    std::fputc('\n', stderr);
            } else {
                // Logs get a line per tenth.
                const int tenth = static_cast<int>(p.fraction * 10.0);
                if (p.stage != lastStage)
                    lastTenth = -1;
                if (tenth != lastTenth)
                    std::fprintf(stderr, "%s %3d%% (%lld/%lld)\n", p.stage.c_str(), tenth * 10, p.done, p.total);
                lastTenth = tenth;
            }
            lastStage = p.stage;
        };
    if (a.verbose) {
        const PlanEstimate e = estimatePlan(*loaded, options, automaticStartPoses(*loaded));
        std::cerr << "estimate: " << e.summary << '\n';
    }
    // Refused before the maps are built: the estimate needs none.
    if (auto fits = checkSearchFits(*loaded, options); !fits) {
        std::cerr << "dexplan-cli: " << fits.error().toString() << '\n';
        return kRefused;
    }
    std::vector<std::string> warnings;
    lap();
    auto maps = prepareMaps(*loaded, options, g_stop, progress, &warnings);
    if (!maps) {
        std::cerr << "\ndexplan-cli: " << maps.error().toString() << '\n';
        return g_stop.stopRequested() ? kStopped : kInput;
    }
    const double mapSeconds = lap();
    // Map warnings travel in the result and are printed once with its summary.
    auto result = dexplan::plan(*loaded, **maps, options, g_stop, progress);
    if (!result) {
        std::cerr << "\ndexplan-cli: " << result.error().toString() << '\n';
        return kRefused;
    }
    for (const std::string& w : warnings)
        result->warnings.push_back(w);
    const double planSeconds = lap();

    {
        const std::filesystem::path temp = a.output.string() + ".tmp";
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        writeResultJson(*result, out, !a.noTimings);
        out.close();
        std::error_code ec;
        if (!out || (std::filesystem::rename(temp, a.output, ec), ec)) {
            std::filesystem::remove(temp, ec);
            std::cerr << "dexplan-cli: " << a.output.string() << ": cannot write the result file\n";
            return kOutput;
        }
    }
    if (!a.csv.empty()) {
        std::ofstream out(a.csv, std::ios::binary | std::ios::trunc);
        out << startPosesToCsv(*result);
        if (!out) {
            std::cerr << "dexplan-cli: " << a.csv.string() << ": cannot write the CSV file\n";
            return kOutput;
        }
    }
    if (!a.heatmap.empty()) {
        if (result->problem == 1) {
            if (!a.quiet)
                std::cerr << "warning: problem 1 has a list of start poses, not a region: no heat map written\n";
        } else if (const std::string err = cli::writeHeatMap(*result, a.heatmap, a.axisU, a.axisV); !err.empty()) {
            std::cerr << "dexplan-cli: " << err << '\n';
            return kOutput;
        }
    }

    const double writeSeconds = lap();

    int valid = 0;
    for (const StartPoseResult& p : result->poses)
        valid += p.set == PoseSet::XFinal ? 1 : 0;
    if (!a.quiet) {
        std::cerr << fmt::format("problem {}: {} start poses, {} with a valid grasp; {} candidates evaluated in {:.3f} s "
                                 "on {} threads; max Q = {:.6g}\n",
                                 result->problem, result->poses.size(), valid, result->evaluations, result->elapsedSeconds,
                                 result->threads, result->maxQuality);
        if (result->bestPose >= 0) {
            const StartPoseResult& b = result->poses[static_cast<std::size_t>(result->bestPose)];
            const CandidateResult& c = result->candidates[static_cast<std::size_t>(b.bestCandidate)];
            const Vec3 rpy = b.rpy * 180.0 / M_PI;
            std::cerr << fmt::format("best: start ({:.4g}, {:.4g}, {:.4g}) m, rpy ({:.3g}, {:.3g}, {:.3g})°, grasp {}, P = {:.4f}\n",
                                     b.position.x(), b.position.y(), b.position.z(), rpy.x(), rpy.y(), rpy.z(), c.name,
                                     c.penalty());
        }
        if (a.verbose)
            std::cerr << fmt::format("time: loading {:.3f} s, maps {:.3f} s, planning {:.3f} s, writing {:.3f} s\n",
                                     loadSeconds, mapSeconds, planSeconds, writeSeconds);
        if (a.verbose)
            for (int k = 0; k < kRejectionCount; ++k)
                if (result->rejections[static_cast<std::size_t>(k)])
                    std::cerr << fmt::format("  {:<24} {}\n", rejectionId(static_cast<Rejection>(k)),
                                             result->rejections[static_cast<std::size_t>(k)]);
        for (const std::string& w : result->warnings)
            std::cerr << "warning: " << w << '\n';
    }
    if (result->partial) {
        std::cerr << "dexplan-cli: interrupted; the partial result was written to " << a.output.string() << '\n';
        return kStopped;
    }
    return valid > 0 ? kOk : kNoSolution;
}

int maps(const std::filesystem::path& file, const std::filesystem::path& cache, bool noCache, int threads)
{
    auto loaded = loadTask(file);
    if (!loaded) {
        std::cerr << "dexplan-cli: " << loaded.error().toString() << '\n';
        return kInput;
    }
    PlanOptions options;
    options.threads = threads;
    options.cacheDir = noCache ? std::filesystem::path() : (cache.empty() ? defaultCacheDir() : cache);
    std::vector<std::string> warnings;
    const auto started = std::chrono::steady_clock::now();
    auto built = prepareMaps(*loaded, options, g_stop, {}, &warnings);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!built) {
        std::cerr << "dexplan-cli: " << built.error().toString() << '\n';
        return g_stop.stopRequested() ? kStopped : kInput;
    }
    for (const std::string& w : warnings)
        std::cerr << "warning: " << w << '\n';
    const HandMaps& m = **built;
    std::cout << fmt::format("maps of {} at {} m voxels, {} in {:.3f} s\n", loaded->hand->name(), m.settings().voxelSize,
                             m.fromCache() ? "read from the cache" : "built", seconds);
    for (const FingerMap& f : m.fingers()) {
        const Eigen::AlignedBox3d b = f.bounds();
        std::cout << fmt::format("  {:<10} {:>9} voxels {:>8} samples  box ({:.4g}, {:.4g}, {:.4g}) .. ({:.4g}, {:.4g}, {:.4g}) m\n",
                                 f.finger(), f.voxelCount(), f.sampleCount(), b.min().x(), b.min().y(), b.min().z(),
                                 b.max().x(), b.max().y(), b.max().z());
    }
    return kOk;
}

int merge(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& output, int topK)
{
    std::vector<PlanResult> shards;
    for (const auto& in : inputs) {
        auto r = readResult(in);
        if (!r) {
            std::cerr << "dexplan-cli: " << r.error().toString() << '\n';
            return kInput;
        }
        shards.push_back(std::move(*r));
    }
    auto merged = mergeResults(shards, topK);
    if (!merged) {
        std::cerr << "dexplan-cli: " << merged.error().toString() << '\n';
        return kInput;
    }
    if (auto w = writeResult(*merged, output); !w) {
        std::cerr << "dexplan-cli: " << w.error().toString() << '\n';
        return kOutput;
    }
    return merged->bestPose >= 0 ? kOk : kNoSolution;
}

std::optional<int> toInt(const std::string& s)
{
    try {
        std::size_t used = 0;
        const int v = std::stoi(s, &used);
        if (used == s.size())
            return v;
    } catch (...) {
    }
    return std::nullopt;
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty())
        return usage("no command given");
    const std::string verb = args[0];
    if (verb == "--help" || verb == "-h") {
        std::cout << kUsageText;
        return kOk;
    }
    if (verb == "--version") {
        std::cout << "dexplan-cli " DEXPLAN_VERSION "\n";
        return kOk;
    }
    // "dexplan-cli plan --help" and the like: the usage, as for --help alone.
    if (std::ranges::any_of(args, [](const std::string& s) { return s == "--help" || s == "-h"; })) {
        std::cout << kUsageText;
        return kOk;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    if (verb == "info") {
        if (args.size() != 2)
            return usage("info takes one task file");
        return info(args[1]);
    }
    if (verb == "plan") {
        PlanArgs a;
        for (std::size_t i = 1; i < args.size(); ++i) {
            const std::string& s = args[i];
            auto value = [&]() -> std::optional<std::string> {
                if (i + 1 >= args.size())
                    return std::nullopt;
                return args[++i];
            };
            if (s == "-o" || s == "--output") {
                auto v = value();
                if (!v) return usage(s + " needs a file");
                a.output = *v;
            } else if (s == "--threads") {
                auto v = value();
                auto n = v ? toInt(*v) : std::nullopt;
                if (!n || *n < 1) return usage("--threads needs a positive number");
                a.options.threads = *n;
            } else if (s == "--reference") {
                a.options.reference = true;
            } else if (s == "--top-k") {
                auto v = value();
                auto n = v ? toInt(*v) : std::nullopt;
                if (!n || *n < 0) return usage("--top-k needs a number >= 0");
                a.options.topK = *n;
            } else if (s == "--shard") {
                auto v = value();
                const auto slash = v ? v->find('/') : std::string::npos;
                auto k = slash != std::string::npos ? toInt(v->substr(0, slash)) : std::nullopt;
                auto n = slash != std::string::npos ? toInt(v->substr(slash + 1)) : std::nullopt;
                if (!k || !n || *n < 1 || *k < 1 || *k > *n) return usage("--shard needs K/N with 1 <= K <= N");
                a.options.shardIndex = *k - 1;
                a.options.shardCount = *n;
            } else if (s == "--csv") {
                auto v = value();
                if (!v) return usage("--csv needs a file");
                a.csv = *v;
            } else if (s == "--heatmap") {
                auto v = value();
                if (!v) return usage("--heatmap needs a file");
                a.heatmap = *v;
            } else if (s == "--heatmap-axes") {
                auto v = value();
                if (!v || v->size() != 2 || std::string("xyz").find((*v)[0]) == std::string::npos
                    || std::string("xyz").find((*v)[1]) == std::string::npos || (*v)[0] == (*v)[1])
                    return usage("--heatmap-axes needs two of x, y, z, e.g. xz");
                a.axisU = static_cast<int>(std::string("xyz").find((*v)[0]));
                a.axisV = static_cast<int>(std::string("xyz").find((*v)[1]));
            } else if (s == "--cache") {
                auto v = value();
                if (!v) return usage("--cache needs a folder");
                a.cache = *v;
            } else if (s == "--no-cache") {
                a.noCache = true;
            } else if (s == "--no-timings") {
                a.noTimings = true;
            } else if (s == "--time-limit") {
                auto v = value();
                if (!v) return usage("--time-limit needs seconds");
                try {
                    a.options.timeLimitSeconds = std::stod(*v);
                } catch (...) {
                    return usage("--time-limit needs seconds");
                }
            } else if (s == "-q" || s == "--quiet") {
                a.quiet = true;
            } else if (s == "-v" || s == "--verbose") {
                a.verbose = true;
            } else if (!s.empty() && s[0] == '-') {
                return usage("unknown option " + s);
            } else if (a.task.empty()) {
                a.task = s;
            } else {
                return usage("more than one task file given");
            }
        }
        if (a.task.empty())
            return usage("plan needs a task file");
        if (a.output.empty())
            return usage("plan needs -o RESULT.json");
        return plan(a);
    }
    if (verb == "maps") {
        std::filesystem::path task, cache;
        bool noCache = false;
        int threads = 0;
        for (std::size_t i = 1; i < args.size(); ++i) {
            if (args[i] == "--cache" && i + 1 < args.size())
                cache = args[++i];
            else if (args[i] == "--no-cache")
                noCache = true;
            else if (args[i] == "--threads" && i + 1 < args.size()) {
                auto n = toInt(args[++i]);
                if (!n || *n < 1) return usage("--threads needs a positive number");
                threads = *n;
            } else if (!args[i].empty() && args[i][0] == '-')
                return usage("unknown option " + args[i]);
            else if (task.empty())
                task = args[i];
            else
                return usage("more than one task file given");
        }
        if (task.empty())
            return usage("maps needs a task file");
        return maps(task, cache, noCache, threads);
    }
    if (verb == "merge") {
        std::filesystem::path output;
        std::vector<std::filesystem::path> inputs;
        int topK = -1;
        for (std::size_t i = 1; i < args.size(); ++i) {
            if ((args[i] == "-o" || args[i] == "--output") && i + 1 < args.size())
                output = args[++i];
            else if (args[i] == "--top-k" && i + 1 < args.size()) {
                auto n = toInt(args[++i]);
                if (!n || *n < 0) return usage("--top-k needs a number >= 0");
                topK = *n;
            } else if (!args[i].empty() && args[i][0] == '-')
                return usage("unknown option " + args[i]);
            else
                inputs.emplace_back(args[i]);
        }
        if (output.empty() || inputs.empty())
            return usage("merge needs -o RESULT.json and the slice files");
        return merge(inputs, output, topK);
    }
    return usage("unknown command '" + verb + "'");
}

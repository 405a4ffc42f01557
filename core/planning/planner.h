#pragma once

#include "core/common/error.h"
#include "core/common/stop_condition.h"
#include "core/planning/plan_result.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace dexplan {

class HandModel;
class ObjectModel;
class HandMaps;
struct Task;

/// A task with everything it refers to loaded: hand, object and the indices of the used fingers.
struct LoadedTask {
    std::unique_ptr<Task> task;
    std::unique_ptr<HandModel> hand;
    std::unique_ptr<ObjectModel> object;
    std::vector<int> fingers;          ///< indices into hand->fingers(), in the task's order
    std::filesystem::path file;        ///< the task file, named by errors; empty for a task never saved
    LoadedTask();
    LoadedTask(LoadedTask&&) noexcept;
    LoadedTask& operator=(LoadedTask&&) noexcept;
    ~LoadedTask();
};

/// Reads a task file and loads its hand and object; checks the task against the hand
/// (finger names, planar or spatial, grasp contacts name used fingers).
Expected<LoadedTask> loadTask(const std::filesystem::path& taskFile);

/// Checks an already read task against its hand and loads the object (for tasks edited in memory);
/// file is the task file it was read from or will be saved to, for errors (empty if none).
Expected<LoadedTask> loadTask(const Task& task, const std::filesystem::path& file = {});

/// How to run the planner.
struct PlanOptions {
    int threads = 0;                   ///< 0: all hardware threads
    bool reference = false;            ///< literal Algorithms 1–3: no pruning, no caching, one thread
    int topK = -1;                     ///< candidates reported overall (-1: the task's top_k)
    int shardIndex = 0;                ///< evaluate slice shardIndex of shardCount of the start poses
    int shardCount = 1;
    std::size_t memoryLimitBytes = std::size_t(2) << 30; ///< refuse searches estimated above this
    double timeLimitSeconds = 0.0;     ///< refuse searches estimated above this (0: no limit)
    std::filesystem::path cacheDir;    ///< map cache folder; empty: no cache
    bool detailAllCandidates = false;  ///< fill per-via details for every reported candidate (else only the top ones)
};

/// Builds (or loads from the cache) the workspace maps of the used fingers. Refuses first, before
/// any allocation, a map_resolution whose voxel grids would exceed options.memoryLimitBytes.
Expected<std::shared_ptr<const HandMaps>> prepareMaps(const LoadedTask& loaded, const PlanOptions& options,
                                                      const StopCondition& stop, const ProgressSink& progress,
                                                      std::vector<std::string>* warnings = nullptr);

/// Refuses a search estimated above options.memoryLimitBytes or options.timeLimitSeconds, and a
/// map_resolution whose maps would not fit the memory limit; needs no maps, so that a caller can
/// refuse before building them. An automatic region is counted over a box inside the one its maps
/// will give (from the fingertips' reach), so what passes here may still be refused by plan() once
/// the maps give the exact box. Errors name loaded.file and the field to change.
Expected<void> checkSearchFits(const LoadedTask& loaded, const PlanOptions& options);

/// Solves the task's problem (1, 2 or 3). A stopped run returns its partial result, marked so.
/// Refuses a search estimated too large (as checkSearchFits() does), and an automatic region too
/// large for the maps' box.
Expected<PlanResult> plan(const LoadedTask& loaded, const HandMaps& maps, const PlanOptions& options,
                          const StopCondition& stop, const ProgressSink& progress);

/// Rough cost of a run before it starts: pose count, candidate evaluations, bytes and seconds.
struct PlanEstimate {
    long long startPoses = 0;
    long long viaPoints = 0;
    long long perFingerChecks = 0;     ///< start poses × via points × shell points × fingers (Problem 3)
    long long candidateEvaluations = 0;
    std::size_t bytes = 0;
    double seconds = 0.0;
    std::string summary;               ///< one readable line
};
/// An automatic region's box comes from the maps: pass its pose count once known (else it counts as 1).
PlanEstimate estimatePlan(const LoadedTask& loaded, const PlanOptions& options, long long knownStartPoses = -1);

/// The start poses of an automatic region before any map is built, counted over the used fingers'
/// reach from a coarse grid of their joint spaces (what checkSearchFits refuses by); -1 for a task
/// that lists its start poses or gives a box. For estimatePlan's knownStartPoses.
long long automaticStartPoses(const LoadedTask& loaded);

} // namespace dexplan

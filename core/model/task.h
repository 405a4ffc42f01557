#pragma once

#include "core/common/error.h"
#include "core/geometry/pose.h"
#include "core/model/object_model.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dexplan {

/// How contact forces are found for the torque penalty (file: "min-norm", "friction").
enum class ForceModel { MinNorm, Friction };

/// The file name of a force model.
std::string_view forceModelName(ForceModel model);

/// The force model of a file name, or nothing if unknown.
std::optional<ForceModel> forceModelFromName(std::string_view name);

/// One contact of a given grasp, in O; the normal points into the object.
struct CandidateContact {
    std::string finger;                ///< the finger's name in the hand profile
    Vec3 point = Vec3::Zero();         ///< m, in O
    std::optional<Vec3> normal;        ///< unit, inward, in O; absent → taken from the nearest shell point
    bool operator==(const CandidateContact&) const = default;
};

/// A given grasp: one contact per used finger.
struct CandidateGrasp {
    std::string name;
    std::vector<CandidateContact> contacts;
    bool operator==(const CandidateGrasp&) const = default;
};

/// Start poses: positions on a grid in H × orientations (rpy about the object's axes, applied to
/// `orientation`: R = R(orientation) R(rpy)).
struct StartRegion {
    bool automatic = false;           ///< true: derive the box from the hand workspace (min/max ignored, step used)
    Vec3 min = Vec3::Zero(), max = Vec3::Zero();   ///< m, in H
    Vec3 step = Vec3::Constant(0.01);              ///< m, > 0; an axis with min == max has one sample
    Vec3 rpyMin = Vec3::Zero(), rpyMax = Vec3::Zero(), rpyStep = Vec3::Zero(); ///< rad (file: *_deg); step 0 → one value
    Vec3 orientation = Vec3::Zero();  ///< base rpy (rad) of every start pose (file: orientation_rpy_deg)
    bool operator==(const StartRegion&) const = default;
};

/// Samples per axis of a grid from lo to hi in steps (lo, lo + step, ... up to hi within 1e-9 of a
/// step); 1 if lo == hi or step is 0.
std::size_t gridCount(double lo, double hi, double step);

/// Number of positions of a region's box (not for automatic regions).
std::size_t regionPositionCount(const StartRegion& region);

/// Number of orientations of a region (the rpy grid).
std::size_t regionOrientationCount(const StartRegion& region);

/// The orientations of a region: R(orientation) R(rpy) for every rpy on the grid, roll fastest.
std::vector<Mat3> regionOrientations(const StartRegion& region);

/// Every start pose of a region's box (positions × orientations, orientations fastest, then x,
/// then y, then z), or of the given box when the region is automatic (box_H: the derived box, m).
std::vector<Pose> regionPoses(const StartRegion& region, const Eigen::AlignedBox3d* box_H = nullptr);

/// A planning task: hand, object, motion, load, parameters, and which of the three problems.
struct Task {
    int version = 1;
    std::string name, description;
    std::filesystem::path handProfile;    ///< absolute after reading; written relative to the task file
    std::vector<std::filesystem::path> packagePaths; ///< absolute after reading; for package:// URIs
    std::vector<std::string> fingers;     ///< used fingers, by name
    bool declaredPlanar = false;          ///< file: hand.planar; the planner checks it against the hand profile
    ObjectSpec object;
    std::vector<Motion> waypoints;        ///< relative to the start pose (file: dp in m, drpy_deg)
    int viaPoints = 10;                   ///< n_t >= 2, start and end included
    Vec3 forceExt = Vec3::Zero();         ///< N, in H, at the CM (file: load.force)
    Vec3 torqueExt = Vec3::Zero();        ///< N·m, in H (file: load.torque)
    bool addWeight = false;               ///< file: load.weight; true: the weight m·g is added to forceExt (see externalForce())
    double gravity = 9.81;                ///< m/s², g for addWeight
    double mu = 0.5;                      ///< friction coefficient
    int coneEdges = 8;                    ///< s; planar tasks always use 2
    std::optional<double> torqueScale;    ///< ρ in m; default maxRadius()
    double lambdaQ = 10.0, lambdaA = 10.0;
    ForceModel forceModel = ForceModel::MinNorm;
    int problem = 1;                      ///< 1, 2 or 3
    std::vector<Pose> startPoses;         ///< Problem 1: the given start poses X_HO (file: position + rpy_deg each)
    StartRegion region;                   ///< Problems 2 and 3
    std::vector<CandidateGrasp> grasps;   ///< Problems 1 (if not enumerating) and 2 (one or more given grasps)
    bool enumerateGrasps = false;         ///< Problems 1 and 3: combinations of feasible shell points
    int graspStride = 1;                  ///< enumerate every k-th feasible point per finger (1 = all)
    double mapResolution = 0.002;         ///< m (voxel size)
    int topK = 20;                        ///< best candidates kept per start pose
    double collisionTolerance = 1e-4;     ///< m

    /// True for a task in the plane (H's x–y plane): as the file declares in hand.planar; the
    /// planner checks that the hand profile agrees.
    bool planar() const { return declaredPlanar; }

    /// The direction of the weight in H: −z, or −y in planar tasks.
    Vec3 gravityDirection() const;

    /// The external force at the CM in H (N): forceExt plus, if addWeight, mass · gravity · gravityDirection().
    Vec3 externalForce(double mass) const;

    /// Number of start poses the task asks for (given poses, or the region's grid; 0 for an
    /// automatic region, whose box is known only with the hand).
    std::size_t startPoseCount() const;
};

/// Field-by-field equality (poses and rotations compared exactly).
bool operator==(const Task& a, const Task& b);

/// The most start poses a region may have (larger grids are refused when the file is read).
inline constexpr std::size_t kMaxStartPoses = 10'000'000;

/// Reads a task file (docs/task-format.md). Errors name the file, the field path (e.g.
/// "motion.waypoints[2].dp") or, for JSON syntax errors, the line and column, and say what was
/// expected and what was found.
Expected<Task> readTask(const std::filesystem::path& file);

/// Parses task JSON; relative paths resolve from fileForPaths' folder, errors name fileForPaths.
Expected<Task> parseTask(const std::string& json, const std::filesystem::path& fileForPaths);

/// The canonical JSON of a task (stable field order, two-space indent, final newline), with paths
/// relative to fileForPaths' folder. parseTask(taskToJson(t, f), f) == t.
std::string taskToJson(const Task& task, const std::filesystem::path& fileForPaths);

/// Writes taskToJson(task, file) to file atomically (a temporary file beside it, then a rename).
Expected<void> writeTask(const Task& task, const std::filesystem::path& file);

} // namespace dexplan

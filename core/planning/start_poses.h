#pragma once

#include "core/planning/plan_result.h"

#include <Eigen/Geometry>
#include <vector>

namespace dexplan {

struct LoadedTask;
class HandMaps;

/// The box (in H) of a task's start positions: the region's min and max, or for an automatic
/// region the used fingers' workspace box grown by the object's radius and shifted against the
/// motion (flat in z for a planar hand). An automatic region without a workspace is one point.
Eigen::AlignedBox3d startRegionBox(const LoadedTask& loaded, const Eigen::AlignedBox3d& workspace_H);

/// The used fingers' workspace box (in H): the union of their maps' bounds.
Eigen::AlignedBox3d mapWorkspace(const HandMaps& maps);

/// Start poses of the region grid (positions × orientations) over the box, counted in floating
/// point so that no step, however small, overflows; Problem 1: the given poses.
double startPoseCount(const LoadedTask& loaded, const Eigen::AlignedBox3d& box_H);

/// The sampled start poses of a task: Problem 1's given poses, or the region grid (positions ×
/// orientations) of Problems 2 and 3 over startRegionBox() (an automatic region's workspace from
/// the maps). Poses carry their grid indices. The count must have been checked (startPoseCount).
std::vector<StartPoseResult> sampleStartPoses(const LoadedTask& loaded, const HandMaps* maps);

/// Number of samples of [lo, hi] with the given step (1 if step <= 0 or lo == hi).
int sampleCount(double lo, double hi, double step);

/// The same number in floating point, for counts that may not fit an int.
double sampleCountReal(double lo, double hi, double step);

} // namespace dexplan

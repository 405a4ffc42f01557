#pragma once

#include "core/planning/plan_result.h"

#include <vector>

namespace dexplan {

struct LoadedTask;
class HandMaps;

/// The sampled start poses of a task: Problem 1's given poses, or the region grid (positions ×
/// orientations) of Problems 2 and 3; an automatic region is the used fingers' workspace box
/// grown by the object's radius and shifted against the motion. Poses carry their grid indices.
std::vector<StartPoseResult> sampleStartPoses(const LoadedTask& loaded, const HandMaps* maps);

/// Number of samples of [lo, hi] with the given step (1 if step <= 0 or lo == hi).
int sampleCount(double lo, double hi, double step);

} // namespace dexplan

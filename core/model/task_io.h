#pragma once

// The task file format's number and angle conventions, shared with other files that write poses.
// readTask(), parseTask(), taskToJson() and writeTask() are declared in task.h.

#include "core/geometry/pose.h"
#include "core/model/task.h"

#include <array>
#include <cstddef>
#include <string>

namespace dexplan {

/// Degrees to radians exactly as task files convert them: deg · (π / 180).
double degToRad(double deg);

/// Radians to degrees: rad · (180 / π).
double radToDeg(double rad);

/// The shortest decimal text that reads back as exactly v, in JSON number syntax (−0 is written 0).
std::string formatNumber(double v);

/// The shortest decimal text of rad in degrees whose degToRad() gives rad back exactly (the nearest
/// 17-digit value if no decimal does).
std::string formatDegrees(double rad);

/// Roll, pitch, yaw of R in degrees, as the shortest texts found that reproduce R exactly through
/// rotationFromRpy(degToRad(...)); 17 significant digits where none does (e.g. at gimbal lock).
std::array<std::string, 3> formatRotationDegrees(const Mat3& R);

} // namespace dexplan

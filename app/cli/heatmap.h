#pragma once

#include "core/planning/plan_result.h"

#include <filesystem>
#include <string>

namespace dexplan::cli {

/// Renders the best P per start position over two axes (0 = x, 1 = y, 2 = z of H) as a PNG,
/// like the paper's Fig. 12: each cell is the minimum over the other axis and the orientations;
/// cells without a valid grasp are grey, cells not evaluated are white. Returns an error text or "".
std::string writeHeatMap(const PlanResult& result, const std::filesystem::path& file, int axisU = 0, int axisV = 1);

} // namespace dexplan::cli

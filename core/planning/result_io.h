#pragma once

#include "core/common/error.h"
#include "core/planning/plan_result.h"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace dexplan {

/// The result file (JSON, docs/result-format.md). Doubles are written so that they read back exactly.
std::string resultToJson(const PlanResult& result, bool includeTimings = true);
/// The same text written to a stream as it is made, a few MB at a time; false if the stream failed.
bool writeResultJson(const PlanResult& result, std::ostream& stream, bool includeTimings = true);
Expected<PlanResult> parseResult(const std::string& json, const std::string& fileForErrors);
Expected<PlanResult> readResult(const std::filesystem::path& file);
Expected<void> writeResult(const PlanResult& result, const std::filesystem::path& file); ///< atomic

/// The start-pose table as CSV: one row per pose (position, rpy in degrees, set, best P, best grasp).
std::string startPosesToCsv(const PlanResult& result);

/// Combines the slices of a split run into exactly the result one run gives (topK < 0: the slices' own).
Expected<PlanResult> mergeResults(const std::vector<PlanResult>& shards, int topK = -1);

} // namespace dexplan

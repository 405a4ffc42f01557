#pragma once

// Pieces shared by the fast planner and the reference evaluator.

#include "core/planning/evaluator.h"

#include <vector>

namespace dexplan {

/// Grasp enumeration combines the points of at most this many fingers.
inline constexpr int kMaxEnumeratedFingers = 5;

namespace detail {
std::vector<std::vector<GraspContact>> givenGraspContacts(const LoadedTask& loaded);
double quality(const EvaluationSetup& setup, const std::vector<GraspContact>& contacts);
std::string enumeratedName(const EvaluationSetup& setup, const std::vector<GraspContact>& contacts);
/// The contact of the used finger in slot `slot` at the object's shell point k.
GraspContact shellContact(const EvaluationSetup& setup, std::size_t slot, int k);
void fillParameters(const EvaluationSetup& setup, const LoadedTask& loaded, PlanResult& result);
bool furtherThan(const CandidateResult& a, int via, Rejection reason);
/// max Q over the valid candidates, the fc parts, best per pose, and the kept ranked candidates.
/// Keeps every candidate with keepAll; with forMerge, also every valid candidate that could still
/// be a pose's best or among the top K once slices are merged and max Q can only grow. keptFrom,
/// if given, receives each kept candidate's index in `candidates`.
void finish(int viaCount, std::vector<CandidateResult>& candidates, PlanResult& result, int topK, bool keepAll,
            bool forMerge, std::vector<int>* keptFrom = nullptr);
void recordDetails(const EvaluationSetup& setup, const Pose& X_HO_start, double maxQuality, CandidateResult& candidate);
} // namespace detail

} // namespace dexplan

// The reference evaluator: Algorithms 1–3 of the paper followed literally, on one thread, with
// no pruning and no caching. It exists to check that the fast planner gives the same rankings
// and scores.

#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "core/model/task.h"
#include "core/planning/planner.h"
#include "core/planning/planner_internal.h"
#include "core/planning/start_poses.h"

#include <chrono>

namespace dexplan {

Expected<PlanResult> planReference(const LoadedTask& loaded, const HandMaps& maps, const PlanOptions& options,
                                   const StopCondition& stop, const ProgressSink& progress)
{
    const auto started = std::chrono::steady_clock::now();
    const Task& task = *loaded.task;
    const EvaluationSetup setup = makeSetup(loaded, maps);
    const int topK = options.topK >= 0 ? options.topK : task.topK;
    const bool enumerate = task.enumerateGrasps || task.grasps.empty();
    const std::vector<std::vector<GraspContact>> given = detail::givenGraspContacts(loaded);
    const PointShell& shell = loaded.object->shell();
    const std::size_t n = setup.fingers.size();
    const std::size_t stride = static_cast<std::size_t>(std::max(1, task.graspStride));

    PlanResult result;
    detail::fillParameters(setup, loaded, result);
    result.topK = topK;
    result.threads = 1;
    std::vector<StartPoseResult> all = sampleStartPoses(loaded, &maps);
    result.totalStartPoses = static_cast<long long>(all.size());
    if (options.shardCount > 1)
        result.shard = std::to_string(options.shardIndex + 1) + "/" + std::to_string(options.shardCount);
    for (StartPoseResult& p : all)
        if (p.index % options.shardCount == options.shardIndex)
            result.poses.push_back(std::move(p));

    std::vector<CandidateResult> candidates;
    for (std::size_t r = 0; r < result.poses.size(); ++r) {
        if (stop.stopRequested()) {
            result.partial = true;
            break;
        }
        StartPoseResult& pose = result.poses[r];
        pose.evaluated = true;
        std::string palmDetail;
        const int palmVia = palmCollisionVia(setup, pose.X_HO, &palmDetail);

        // Algorithm 1: the reachable and feasible sets of each finger at the start pose.
        std::vector<std::vector<GraspContact>> grasps;
        std::vector<char> reach(n, 0), feas(n, 0);
        if (enumerate) {
            std::vector<std::vector<int>> psiFeas(n);
            for (std::size_t i = 0; i < n; ++i) {
                for (std::size_t k = 0; k < shell.size(); k += stride) {
                    const FingerTrack t = trackFinger(setup, static_cast<int>(i), pose.X_HO, shell.points[k], shell.normals[k]);
                    result.ikSolves += t.ikSolves;
                    reach[i] |= t.reachableAtStart;
                    feas[i] |= t.feasibleAtStart;
                    if (t.feasibleAtStart)
                        psiFeas[i].push_back(static_cast<int>(k));
                }
            }
            if (palmVia != 0) {
                // Every combination of feasible points.
                std::vector<std::size_t> idx(n, 0);
                bool any = true;
                for (std::size_t i = 0; i < n; ++i)
                    any = any && !psiFeas[i].empty();
                while (any) {
                    std::vector<GraspContact> g(n);
                    for (std::size_t i = 0; i < n; ++i)
                        g[i] = detail::shellContact(setup, i, psiFeas[i][idx[i]]);
                    grasps.push_back(std::move(g));
                    std::size_t i = n;
                    bool done = true;
                    while (i > 0) {
                        --i;
                        if (++idx[i] < psiFeas[i].size()) {
                            done = false;
                            break;
                        }
                        idx[i] = 0;
                    }
                    if (done)
                        break;
                }
            }
        } else {
            grasps = given;
        }

        // Check for force closure, then score every via point of the motion.
        for (std::size_t g = 0; g < grasps.size(); ++g) {
            CandidateResult c;
            c.startPose = static_cast<int>(r);
            c.grasp = enumerate ? -1 : static_cast<int>(g);
            c.contacts = grasps[g];
            c.name = enumerate ? detail::enumeratedName(setup, c.contacts) : task.grasps[g].name;
            c.qualityEpsilon = detail::quality(setup, c.contacts);
            ++result.qualityEvaluations;
            std::vector<FingerTrack> tracks(n);
            std::vector<const FingerTrack*> ptrs(n);
            for (std::size_t i = 0; i < n; ++i) {
                tracks[i] = trackFinger(setup, static_cast<int>(i), pose.X_HO, c.contacts[i].p_O, c.contacts[i].n_O);
                result.ikSolves += tracks[i].ikSolves;
                if (!enumerate) {
                    reach[i] |= tracks[i].reachableAtStart;
                    feas[i] |= tracks[i].feasibleAtStart;
                }
                ptrs[i] = &tracks[i];
            }
            evaluateCandidate(setup, pose.X_HO, palmVia, palmDetail, ptrs, c, false);
            ++result.evaluations;
            ++result.rejections[static_cast<std::size_t>(c.rejection)];
            ++pose.evaluatedCandidates;
            if (c.valid())
                ++pose.validCandidates;
            if (c.valid() || !enumerate)
                candidates.push_back(std::move(c));
        }
        const bool allReach = std::all_of(reach.begin(), reach.end(), [](char x) { return x != 0; });
        const bool allFeas = std::all_of(feas.begin(), feas.end(), [](char x) { return x != 0; });
        pose.set = PoseSet::X;
        if (palmVia != 0 && allReach)
            pose.set = allFeas ? PoseSet::XFeas : PoseSet::XReach;
        if (progress)
            progress(Progress{"planning (reference)", double(r + 1) / double(result.poses.size()),
                              static_cast<long long>(r + 1), static_cast<long long>(result.poses.size())});
    }
    detail::finish(setup.viaCount(), candidates, result, topK, task.problem == 1 && !enumerate, options.shardCount > 1);
    for (CandidateResult& c : result.candidates)
        if (c.valid())
            detail::recordDetails(setup, result.poses[static_cast<std::size_t>(c.startPose)].X_HO, result.maxQuality, c);
    result.elapsedSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

} // namespace dexplan

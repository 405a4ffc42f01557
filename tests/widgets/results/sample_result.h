#pragma once

// A hand-made planar Problem 3 result for the result model and plot tests: a 4 × 3 grid of
// start positions (x from −0.5 step 0.25, y from 1.0 step 0.5), one orientation, two fingers.

#include "core/planning/plan_result.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace dexplan::test {

inline constexpr int kGridX = 4;
inline constexpr int kGridY = 3;
inline constexpr int kOptimumPose = 2 * kGridY + 1; // ix = 2, iy = 1
inline constexpr double kOptimumPenalty = 0.4;

/// Pose index of grid cell (ix, iy).
inline int poseIndex(int ix, int iy) { return ix * kGridY + iy; }

/// Best P of grid cell (ix, iy), +inf where no grasp is valid.
inline double cellPenalty(int ix, int iy)
{
    if ((ix == 0 && iy == 0) || (ix == 3 && iy == 2))
        return std::numeric_limits<double>::infinity();
    if (poseIndex(ix, iy) == kOptimumPose)
        return kOptimumPenalty;
    return 1.0 + 0.5 * ix + 0.3 * iy;
}

inline PenaltyParts splitPenalty(double p)
{
    PenaltyParts parts;
    parts.q = 0.1 * p;
    parts.a = 0.2 * p;
    parts.fc = 0.3 * p;
    parts.tau = 0.4 * p;
    return parts;
}

inline std::shared_ptr<PlanResult> makeSampleResult()
{
    auto r = std::make_shared<PlanResult>();
    r->problem = 3;
    r->planar = true;
    r->mu = 0.5;
    r->coneEdges = 2;
    r->viaPoints = 3;
    r->fingers = {"left", "right"};
    r->maxQuality = 0.25;
    r->elapsedSeconds = 12.5;
    r->evaluations = 40;
    for (int ix = 0; ix < kGridX; ++ix) {
        for (int iy = 0; iy < kGridY; ++iy) {
            StartPoseResult pose;
            pose.position = Vec3(-0.5 + 0.25 * ix, 1.0 + 0.5 * iy, 0.0);
            pose.X_HO = Pose::Identity();
            pose.X_HO.translation() = pose.position;
            pose.gridIndex = {ix, iy, 0};
            pose.bestPenalty = cellPenalty(ix, iy);
            pose.set = std::isfinite(pose.bestPenalty) ? PoseSet::XFinal : PoseSet::XReach;
            pose.evaluated = true;
            if (!std::isfinite(pose.bestPenalty)) {
                pose.rejection = Rejection::FingerCollision;
                pose.rejectedAtVia = 1;
                pose.detail = "left_distal collides with the object";
            }
            pose.evaluatedCandidates = 2;
            pose.validCandidates = std::isfinite(pose.bestPenalty) ? 1 : 0;
            r->poses.push_back(pose);
        }
    }
    // Valid candidates, ranked by P; then three rejected ones.
    std::vector<int> validPoses;
    for (int i = 0; i < int(r->poses.size()); ++i) {
        if (std::isfinite(r->poses[std::size_t(i)].bestPenalty))
            validPoses.push_back(i);
    }
    std::sort(validPoses.begin(), validPoses.end(), [&](int a, int b) {
        return r->poses[std::size_t(a)].bestPenalty < r->poses[std::size_t(b)].bestPenalty;
    });
    for (int i : validPoses) {
        CandidateResult c;
        c.startPose = i;
        c.grasp = 0;
        c.name = std::string("G").append(std::to_string(i));
        c.qualityEpsilon = 0.2;
        c.parts = splitPenalty(r->poses[std::size_t(i)].bestPenalty);
        for (int v = 0; v < 3; ++v) {
            ViaPointResult via;
            via.X_HO = r->poses[std::size_t(i)].X_HO;
            via.X_HO.translation().y() -= 0.25 * v;
            via.parts = splitPenalty(r->poses[std::size_t(i)].bestPenalty / 3.0);
            for (int f = 0; f < 2; ++f) {
                FingerState s;
                s.q = Eigen::Vector2d(0.5 + 0.1 * v, 1.0 - 0.1 * f);
                s.tau = Eigen::Vector2d(0.2 * (f + 1), -0.5);
                s.force_H = Vec3(f == 0 ? 0.3 : -0.3, 0.25, 0.0);
                s.contact_H = via.X_HO.translation();
                via.fingers.push_back(s);
            }
            c.via.push_back(via);
        }
        r->poses[std::size_t(i)].bestCandidate = int(r->candidates.size());
        r->candidates.push_back(c);
    }
    const Rejection reasons[] = {Rejection::PalmCollision, Rejection::TorqueLimit, Rejection::NotForceClosure};
    const int rejectedAt[] = {-1, 2, -1};
    for (int k = 0; k < 3; ++k) {
        CandidateResult c;
        c.startPose = poseIndex(k, 0);
        c.grasp = 1;
        c.name = std::string("R").append(std::to_string(k));
        c.rejection = reasons[k];
        c.rejectedAtVia = rejectedAt[k];
        c.detail = std::string("detail ").append(std::to_string(k));
        c.parts = splitPenalty(0.1); // partial sums up to the rejection; not a score
        r->candidates.push_back(c);
        r->rejections[std::size_t(reasons[k])] += 1;
    }
    r->bestPose = kOptimumPose;
    return r;
}

} // namespace dexplan::test

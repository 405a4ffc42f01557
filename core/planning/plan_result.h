#pragma once

#include "core/geometry/pose.h"

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace dexplan {

/// Why a (start pose, grasp) candidate was rejected: the first failing condition.
enum class Rejection {
    None,             ///< valid over the whole motion
    PalmCollision,    ///< the object collides with the palm
    Unreachable,      ///< a fingertip centre cannot be placed on its contact within the joint limits
    InfeasibleNormal, ///< the object normal is outside the fingertip's usable angle plus the friction cone
    FingerCollision,  ///< a finger link collides with the object (away from its own contact)
    FingerFinger,     ///< two fingers collide with each other
    NotForceClosure,  ///< the grasp is not force closure
    ForceInfeasible,  ///< no contact forces inside the friction cones balance the external wrench
    TorqueLimit,      ///< a joint torque exceeds its limit
    Stopped,          ///< not evaluated: the run was stopped first
};
inline constexpr int kRejectionCount = 10;

/// Stable identifier used in files and on the command line ("palm-collision", ...).
const char* rejectionId(Rejection r);

/// The most a start pose reached (the paper's Fig. 5 sets), each a subset of the one before.
enum class PoseSet {
    X,       ///< sampled
    XReach,  ///< no palm collision, and every used finger reaches some contact
    XFeas,   ///< and every used finger has a feasible contact
    XFinal,  ///< and a valid grasp exists for the whole motion
};
const char* poseSetId(PoseSet s);

/// The four penalty parts, weighted as in eq. (9)–(10) so each lies in [0, 1] for a valid point.
struct PenaltyParts {
    double q = 0.0;   ///< w_q · P_q, joint limits
    double a = 0.0;   ///< w_a · P_a, normal direction
    double fc = 0.0;  ///< w_fc · P_fc, grasp quality (depends on the run's max Q)
    double tau = 0.0; ///< w_τ · P_τ, joint torques
    double total() const { return q + a + fc + tau; }
};

/// One finger at one via point.
struct FingerState {
    Eigen::VectorXd q;                 ///< joint angles of the finger's DOFs (rad)
    Vec3 contact_H = Vec3::Zero();     ///< contact point in H
    Vec3 force_H = Vec3::Zero();       ///< force the finger applies on the object, in H (N)
    Eigen::VectorXd tau;               ///< joint torques (N·m)
    double beta = 0.0;                 ///< angle between pad normal and object normal (rad)
};

/// One via point of an evaluated candidate.
struct ViaPointResult {
    Pose X_HO = Pose::Identity();
    std::vector<FingerState> fingers;
    PenaltyParts parts;
};

/// A contact of a grasp in the object frame O.
struct GraspContact {
    int finger = -1;                   ///< index into the hand's fingers
    int shellIndex = -1;               ///< index into the point shell, -1 if given explicitly
    Vec3 p_O = Vec3::Zero();           ///< point in O
    Vec3 n_O = Vec3::UnitX();          ///< inward unit normal in O
};

/// One (start pose, grasp) pair and how it fared.
struct CandidateResult {
    int startPose = -1;                ///< index into PlanResult::poses
    int grasp = -1;                    ///< index into the task's given grasps, -1 if enumerated
    std::string name;                  ///< the given grasp's name, or an id made from shell indices
    std::vector<GraspContact> contacts;
    double qualityEpsilon = 0.0;       ///< Q_g
    Rejection rejection = Rejection::None;
    int rejectedAtVia = -1;            ///< via point of the rejection, -1 if valid or before the motion
    std::string detail;                ///< what exactly failed (link names, joint, ratio)
    PenaltyParts parts;                ///< summed over the via points (P = parts.total())
    double penaltyWithoutFc = 0.0;     ///< Σ_t (w_q P_q + w_a P_a + w_τ P_τ): P without the max-Q dependent part
    std::vector<ViaPointResult> via;   ///< filled for reported candidates
    bool valid() const { return rejection == Rejection::None; }
    double penalty() const { return parts.total(); }
};

/// One sampled start pose.
struct StartPoseResult {
    int index = -1;                    ///< index of the pose in the whole (unsharded) start region
    Pose X_HO = Pose::Identity();
    Vec3 position = Vec3::Zero();      ///< m, in H
    Vec3 rpy = Vec3::Zero();           ///< rad
    std::array<int, 3> gridIndex{0, 0, 0};   ///< position index on the region grid
    std::array<int, 3> orientationIndex{0, 0, 0};
    PoseSet set = PoseSet::X;
    double bestPenalty = std::numeric_limits<double>::infinity();
    int bestCandidate = -1;            ///< index into PlanResult::candidates, -1 if none
    int validCandidates = 0;
    int evaluatedCandidates = 0;
    bool evaluated = false;            ///< false if the run stopped before this pose
    Rejection rejection = Rejection::None; ///< without a valid candidate: why the candidate that got furthest failed
    int rejectedAtVia = -1;
    std::string detail;
};

/// Everything a planning run produced.
struct PlanResult {
    int problem = 1;
    bool partial = false;              ///< stopped before the end: what is here is correct but incomplete
    bool planar = false;
    // Parameters used.
    double mu = 0.0;
    int coneEdges = 0;
    double torqueScale = 0.0;
    double lambdaQ = 0.0, lambdaA = 0.0;
    std::string forceModel;
    int viaPoints = 0;
    int topK = 0;                      ///< candidates reported overall besides the best per pose
    std::vector<std::string> fingers;
    double maxQuality = 0.0;           ///< max Q_g over every grasp evaluated in the run
    double elapsedSeconds = 0.0;
    int threads = 1;
    long long evaluations = 0;         ///< (start pose, grasp) pairs evaluated
    long long ikSolves = 0;
    long long qualityEvaluations = 0;
    std::array<long long, kRejectionCount> rejections{};  ///< counts by reason
    std::vector<StartPoseResult> poses;
    std::vector<CandidateResult> candidates;  ///< Problem 1: all; 2 and 3: best per pose + top K, ranked
    std::vector<std::string> warnings;
    std::string shard;                 ///< "K/N" when this is one slice of a split run
    long long totalStartPoses = 0;     ///< poses in the whole start region (all shards)
    int bestPose = -1;                 ///< index of the start pose with the lowest P, -1 if none valid
};

} // namespace dexplan

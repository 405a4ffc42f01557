#pragma once

#include "core/geometry/pose.h"
#include "core/model/hand_model.h"

#include <Eigen/Core>
#include <vector>

namespace dexplan {

/// Fingertip state of one finger at DOF values q, in H.
struct FingertipState {
    Vec3 center;                    ///< fingertip sphere centre, m
    Vec3 padNormal;                 ///< unit pad normal
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jc; ///< d center / d q (3 × dofCount), mimic contributions summed
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jw; ///< angular velocity Jacobian of the tip link (3 × dofCount)
};

/// Fingertip centre, pad normal and Jacobians at DOF values q (dofCount entries, rad or m), in H;
/// with links, also the link poses of linkPoses() from the same pass along the chain.
FingertipState fingertip(const Finger& finger, const Eigen::VectorXd& q, std::vector<Pose>* links = nullptr);

/// Fingertip centre only (no Jacobians), in H, m.
Vec3 fingertipCenter(const Finger& finger, const Eigen::VectorXd& q);

/// Value of every chain joint (fixed ones 0) at DOF values q: multiplier * q[dof] + offset.
Eigen::VectorXd jointValues(const Finger& finger, const Eigen::VectorXd& q);

/// X_HL of each chain joint's child link, in chain order.
std::vector<Pose> linkPoses(const Finger& finger, const Eigen::VectorXd& q);

/// Pose of the tip link in H.
Pose tipLinkPose(const Finger& finger, const Eigen::VectorXd& q);

/// Limits of an inverse kinematics solve.
struct IkOptions {
    double tolerance = 1e-7;        ///< converged once |center - target| is below this, m
    int maxIterations = 100;        ///< Jacobian evaluations at most
    double damping = 1e-4;          ///< initial Levenberg–Marquardt damping λ (the step solves (JᵀJ + λ²I) dq = Jᵀe), m
};

/// Outcome of an inverse kinematics solve.
struct IkResult {
    bool converged = false;         ///< error < tolerance within the joint limits
    Eigen::VectorXd q;              ///< the final DOF values, always within the limits
    double error = 0;               ///< |center - target| in m
    int iterations = 0;             ///< Jacobian evaluations used
};

/// Fingertip-centre IK within joint limits from a seed (damped least squares, clamped to limits; redundant fingers
/// use the null space to stay near the joint-range middle — docs/hand-profile.md states the rule). Reports failure,
/// never throws.
IkResult solveFingertipIk(const Finger& finger, const Vec3& target_H, const Eigen::VectorXd& seed,
                          const IkOptions& options = {});

} // namespace dexplan

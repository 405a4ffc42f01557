#pragma once

// Contact forces that balance an external wrench, and the joint torques they need (eqs. 6–8).
//
// Sign convention: f_i is the force applied BY finger i ON the object and w_ext the wrench that
// acts on the object besides the fingers (e.g. its weight), both at the CM, so equilibrium reads
// G f + w_ext = 0. The paper's eq. (6) writes w_ext = G f for the wrench the fingers must exert.

#include "core/grasp/contact.h"

#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

namespace dexplan {

/// The inputs of a force distribution; all in H, positions relative to the object's CM.
struct ForceProblem {
    std::vector<Vec3> p;               ///< contact points
    std::vector<Vec3> n;               ///< inward unit normals
    Vec3 forceExt = Vec3::Zero();      ///< external force at the CM (N)
    Vec3 torqueExt = Vec3::Zero();     ///< external torque (N·m)
    FrictionModel friction;            ///< μ, s, planar (ρ unused here)
    std::vector<Eigen::MatrixXd> J;    ///< per contact: 3 × m_i Jacobian of the contact point (d p / d q); empty: no torques
    std::vector<Eigen::VectorXd> tauMax; ///< per contact: m_i torque limits (> 0); empty: no ratios
};

/// A force distribution and what it costs the fingers.
struct ForceSolution {
    bool solved = false;               ///< false: no force distribution satisfies the constraints (friction model)
    std::vector<Vec3> f;               ///< contact force applied BY each finger ON the object (N)
    std::vector<Eigen::VectorXd> tau;  ///< joint torques τ_i = J_iᵀ f_i (N·m); empty when J is
    std::vector<double> ratio;         ///< per finger: max_j |τ_ij| / τmax_ij; empty when tauMax is
    double equilibriumError = 0.0;     ///< |G f + w_ext| (planar: of the (fx, fy, τz) rows)
    std::string failure;               ///< why not solved, readable
    double maxRatio() const;           ///< the largest entry of ratio, 0 if none
};

/// Relative equilibrium tolerance: a solution is accepted when |G f + w_ext| ≤ this × max(1, |w_ext|).
inline constexpr double kEquilibriumTolerance = 1e-9;

/// The grasp matrix G (6 × 3n spatial: [I … I; (p_i×) …]; planar: 3 × 3n with rows fx, fy, τz, force z columns zero)
Eigen::MatrixXd graspMatrix(std::span<const Vec3> p, bool planar);

/// The external wrench as G's rows see it: [f; τ] spatial, (fx, fy, τz) planar.
Eigen::VectorXd externalWrench(const ForceProblem& problem);

/// f = −G⁺ w_ext (the paper's reading); τ from J; always solved unless inputs are degenerate (then G⁺ still applies).
/// Degenerate means G cannot balance w_ext: f is then the least-squares G⁺ solution, solved is false and
/// equilibriumError says by how much. Malformed inputs (sizes) are not solved and leave f empty.
ForceSolution solveMinNormForces(const ForceProblem& problem);

/// The same into solution, whose vectors keep their storage from call to call (for inner loops).
void solveMinNormForces(const ForceProblem& problem, ForceSolution& solution);

/// f inside the linearised friction cones (f_i = Σ α_il e_il, α ≥ 0), G f = −w_ext, minimising the largest torque
/// ratio max_ij |τ_ij|/τmax_ij — an LP solved with Clp (quiet: no printing). Not solved when infeasible.
/// Among distributions with that ratio (within 1e-7 relative) the one with the least Σ_i max_j |τ_ij|/τmax_ij (P_τ)
/// is returned, ties going to the least Σ α_il; without torque limits only Σ α_il (the force along the edges) is
/// minimised. Thread-safe: one Clp model per call.
ForceSolution solveFrictionForces(const ForceProblem& problem);

} // namespace dexplan

#pragma once

// Grasp quality Q_g: the largest origin-centred ball in the L1 grasp wrench space (eqs. 3–5).

#include "core/grasp/contact.h"

#include <Eigen/Core>

#include <span>

namespace dexplan {

/// Primitive wrenches as columns: 6 rows [f; (p × f)/ρ] spatial, 3 rows [fx; fy; (p × f)_z/ρ] planar.
/// Column c = i·s + l is edge l of contact i (s = frictionConeEdgeCount(model)).
Eigen::MatrixXd primitiveWrenches(std::span<const Contact> contacts, const FrictionModel& model);

/// What the wrench space says about a grasp.
enum class QualityStatus {
    ForceClosure,    ///< the origin is strictly inside the hull of the primitive wrenches
    NotForceClosure, ///< the hull is full-dimensional but the origin is outside or on its boundary
    Degenerate       ///< no full-dimensional hull: rank-deficient, too few points, flat, invalid input
};

/// The quality of one grasp.
struct GraspQuality {
    double epsilon = 0.0;    ///< Q_g: radius of the largest origin-centred ball in the convex hull (L1 GWS); 0 if not force closure
    QualityStatus status = QualityStatus::Degenerate;
    bool forceClosure() const { return status == QualityStatus::ForceClosure; }
};

/// The origin counts as strictly inside when its distance to every facet exceeds this times the
/// largest primitive-wrench norm (dimensionless; primitive wrenches have unit force part).
inline constexpr double kForceClosureTolerance = 1e-9;

/// Singular values of the centred wrench set below this times the largest make the set Degenerate.
inline constexpr double kWrenchRankTolerance = 1e-10;

/// Q_g of a grasp (contacts in O relative to the CM). Never throws; degenerate wrench sets (rank-deficient,
/// too few points, duplicates, coplanar) give Degenerate with ε = 0. Force closure iff the origin is strictly inside.
/// Thread-safe: no shared state, one Qhull object per call.
GraspQuality graspQuality(std::span<const Contact> contacts, const FrictionModel& model);

} // namespace dexplan

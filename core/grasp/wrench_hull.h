#pragma once

// Convex hull of a point set with Qhull, reduced to what grasp quality needs. Private to core/grasp.
// This header and wrench_hull.cpp are C++17: Qhull 2020.2's C++ headers do not compile as C++20
// (template-id constructors), so the Qhull calls live in their own translation unit.

namespace dexplan::detail {

/// Outcome of one hull: whether Qhull could build a full-dimensional hull.
enum class HullOutcome { Built, Degenerate };

/// The distance from the origin to the nearest facet hyperplane of a convex hull.
struct HullDistance {
    HullOutcome outcome = HullOutcome::Degenerate;
    double minDistance = 0.0; ///< min over facets of −offset (normal·x + offset = 0, outward normals); < 0: origin outside
    int facets = 0;           ///< facets of the hull
    bool merged = false;      ///< true when the exact no-merge pass failed and Qhull's merging pass ran
};

/// Hull of count points of dim coordinates each (contiguous, point after point). First Qhull with
/// "Q0" (no merging: exact hyperplanes, fastest); the result is accepted only if every input point
/// lies below every facet within tolerance. Otherwise Qhull's default merging ("Qx" in 5-d and
/// higher, "C-0" below) runs. Never throws; Qhull's output is discarded.
HullDistance hullOriginDistance(const double* points, int dim, int count, double tolerance);

} // namespace dexplan::detail

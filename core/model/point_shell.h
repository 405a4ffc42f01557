#pragma once

#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"

#include <cstddef>
#include <vector>

namespace dexplan {

/// Surface samples of an object (the point shell Φ_o), in O (the object frame at its CM).
struct PointShell {
    std::vector<Vec3> points;   ///< m, in O
    std::vector<Vec3> normals;  ///< unit, pointing INTO the object, in O
    double spacing = 0.0;       ///< m; the spacing actually used (larger than asked when capped)
    bool capped = false;        ///< true if maxPoints forced a larger spacing than asked

    std::size_t size() const { return points.size(); }
    bool empty() const { return points.empty(); }
};

/// Area-weighted sampling of a mesh surface with about `spacing` m between neighbours, in the
/// mesh's frame, capped at maxPoints (the spacing grows to fit; PointShell::spacing says by how much).
///
/// Deterministic: dart throwing over a fixed-seed candidate set (about ten candidates per accepted
/// sample); a candidate is accepted unless an accepted sample facing the same way (normals at less
/// than 90°) lies closer than `spacing`, so both sides of a thin wall are kept. Samples have at
/// least `spacing` between them and the nearest neighbour is typically 1 to 1.5 × `spacing` away.
/// Normals are the negated outward face normals. The winding need not be consistent: the mesh is
/// welded and oriented first (see orientOutward()). On a mesh of several closed pieces (a convex
/// decomposition), a sample is dropped if a point a quarter spacing outside it lies inside another
/// piece: it is inside the object or on a face where two pieces touch, not on the object's surface.
PointShell sampleMeshSurface(const TriangleMesh& mesh_O, double spacing, std::size_t maxPoints);

/// Samples of a box of full extents `size` (m) centred at the origin: a cell-centred grid on each
/// face with cells of about `spacing` m (at least one per face), capped at maxPoints.
PointShell sampleBoxSurface(const Vec3& size, double spacing, std::size_t maxPoints);

/// Samples of the four side faces of a rectangle width × height (m) centred at the origin, on its
/// mid-plane z = 0, with normals in the x–y plane (the planar object of 2-D problems).
PointShell sampleRectangleSides(double width, double height, double spacing, std::size_t maxPoints);

/// Samples of a sphere of radius `radius` (m) about the origin on a Fibonacci lattice (even area
/// per point of about spacing²), capped at maxPoints; at least 12 points.
PointShell sampleSphereSurface(double radius, double spacing, std::size_t maxPoints);

/// Samples of a cylinder along z (radius, full length in m) centred at the origin: staggered rings
/// on the side and concentric rings on both caps, capped at maxPoints.
PointShell sampleCylinderSurface(double radius, double length, double spacing, std::size_t maxPoints);

} // namespace dexplan

#pragma once

#include "core/geometry/pose.h"

#include <Eigen/Core>
#include <vector>

namespace dexplan {

/// An indexed triangle mesh in one frame, in metres.
struct TriangleMesh {
    std::vector<Vec3> vertices;
    std::vector<Eigen::Vector3i> triangles;

    bool empty() const { return triangles.empty(); }

    /// Axis-aligned bounds of the vertices; empty box if there are none.
    Eigen::AlignedBox3d bounds() const;

    /// Total surface area in m².
    double area() const;

    /// Signed volume in m³ by the divergence theorem (positive for outward-wound closed meshes).
    double signedVolume() const;

    /// Centroid of the enclosed solid (uniform density); requires |signedVolume()| > 0.
    Vec3 volumeCentroid() const;

    /// Number of edges not shared by exactly two triangles (0 for a closed 2-manifold).
    std::size_t boundaryOrNonManifoldEdges() const;

    /// The same mesh transformed by X (vertices p -> X p).
    TriangleMesh transformed(const Pose& X) const;

    /// Appends another mesh (vertex indices offset).
    void append(const TriangleMesh& other);
};

} // namespace dexplan

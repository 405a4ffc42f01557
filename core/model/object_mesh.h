#pragma once

#include "core/geometry/triangle_mesh.h"

#include <cstddef>
#include <vector>

namespace dexplan {

/// What repairing an object mesh found and did.
struct MeshRepairReport {
    std::size_t weldedVertices = 0;      ///< vertices merged because they sat at the same position
    std::size_t degenerateTriangles = 0; ///< triangles of (nearly) zero area, removed
    std::size_t duplicateTriangles = 0;  ///< triangles listed again (same three vertices, either winding), removed
    std::size_t flippedTriangles = 0;    ///< triangles whose winding was reversed by orientOutward()
    std::size_t openEdges = 0;           ///< edges not shared by exactly two triangles afterwards
    std::size_t pieces = 0;              ///< connected pieces (across edges shared by two triangles)
    std::size_t closedPieces = 0;        ///< pieces without open edges
    double volume = 0.0;                 ///< m³, signed volume after orientation (reliable iff closed())

    /// True if every edge is shared by exactly two triangles, so the volume is meaningful.
    bool closed() const { return openEdges == 0; }
};

/// Merges vertices whose coordinates agree within `tolerance` (m) — seams of textured meshes split
/// vertices that share a position — and drops triangles that become degenerate, have (nearly)
/// zero area or repeat an earlier triangle, and vertices no triangle uses. Deterministic: the first
/// vertex of each cluster keeps its position.
TriangleMesh weldVertices(const TriangleMesh& mesh, double tolerance, MeshRepairReport* report = nullptr);

/// Makes the winding consistent and outward, in place: across every edge shared by exactly two
/// triangles the neighbour is flipped to traverse the edge the opposite way (a breadth-first walk
/// over each connected piece), then each piece is turned so that its signed volume is positive
/// (measured from the piece's own vertex centroid if it is closed, from the whole mesh's area
/// centroid if it is open). Edges used by one or by more than two triangles are not walked across.
/// Returns the number of triangles flipped. Afterwards face normals (b − a) × (c − a) point out.
std::size_t orientOutward(TriangleMesh& mesh);

/// Index of the connected piece of every triangle, pieces connected across edges shared by
/// exactly two triangles; numbered from 0 in order of their first triangle.
std::vector<int> meshPieces(const TriangleMesh& mesh, int* pieceCount = nullptr);

/// Weld (tolerance relative to the mesh size), orient outward, and report (the whole repair an
/// object mesh gets before its volume, mass and point shell are computed).
TriangleMesh repairObjectMesh(const TriangleMesh& mesh, MeshRepairReport& report);

/// Area-weighted centroid of the surface (m), a fallback centre when the mesh is not closed.
Vec3 surfaceCentroid(const TriangleMesh& mesh);

/// True if p lies inside the closed triangle mesh (ray parity, the majority of three oblique rays).
bool insideClosedMesh(const TriangleMesh& mesh, const Vec3& p);

} // namespace dexplan

#pragma once

#include "core/common/error.h"
#include "core/geometry/triangle_mesh.h"

#include <cstddef>
#include <filesystem>

namespace dexplan {

/// How to read a mesh file.
struct MeshLoadOptions {
    Vec3 scale = Vec3::Ones();              ///< per-axis scale applied to the vertices (URDF scale)
    std::size_t maxTriangles = 2'000'000;   ///< larger meshes are refused with an error
    std::uintmax_t maxFileBytes = 512u << 20; ///< larger files are refused before parsing
};

/// Reads STL, OBJ, DAE or PLY through assimp into one triangle mesh in the file's own frame
/// (node transforms applied; a DAE's up axis is ignored so nothing is silently rotated).
/// Points and lines are dropped; a file with no triangles is an error.
Expected<TriangleMesh> loadMesh(const std::filesystem::path& file, const MeshLoadOptions& options = {});

} // namespace dexplan

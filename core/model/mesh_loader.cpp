#include "core/model/mesh_loader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <system_error>

namespace dexplan {

namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out)
{
    const aiMatrix4x4 transform = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
        const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
        const int offset = static_cast<int>(out.vertices.size());
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D p = transform * mesh->mVertices[v];
            out.vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3)
                continue; // points and lines carry no surface
            out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                       offset + static_cast<int>(face.mIndices[1]),
                                       offset + static_cast<int>(face.mIndices[2]));
        }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
        collect(scene, node->mChildren[c], transform, out);
}

} // namespace

Expected<TriangleMesh> loadMesh(const std::filesystem::path& file, const MeshLoadOptions& options)
{
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        return fail(name, "", "mesh file not found");
    const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
    if (ec)
        return fail(name, "", "cannot read the file size: " + ec.message());
    if (bytes == 0)
        return fail(name, "", "mesh file is empty");
    if (bytes > options.maxFileBytes)
        return fail(name, "", "mesh file is " + std::to_string(bytes >> 20) + " MiB, more than the limit of "
                                  + std::to_string(options.maxFileBytes >> 20) + " MiB; decimate it first");

    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(
        name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
        return fail(name, "", std::string("not a readable mesh (STL, OBJ, DAE or PLY expected): ")
                                  + importer.GetErrorString());

    std::size_t faces = 0;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i)
        faces += scene->mMeshes[i]->mNumFaces;
    if (faces > options.maxTriangles)
        return fail(name, "", "mesh has " + std::to_string(faces) + " triangles, more than the limit of "
                                  + std::to_string(options.maxTriangles) + "; decimate it first");

    TriangleMesh mesh;
    collect(scene, scene->mRootNode, aiMatrix4x4(), mesh);
    if (mesh.triangles.empty())
        return fail(name, "", "mesh has no triangles");
    for (Vec3& v : mesh.vertices) {
        v = v.cwiseProduct(options.scale);
        if (!v.allFinite())
            return fail(name, "", "mesh has a vertex that is not a finite number");
    }
    return mesh;
}

} // namespace dexplan

#include "core/model/mesh_loader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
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

/// Removes faces without indices (they carry no surface) and sets the mesh's primitive types to
/// those of its faces; an index past the vertices is an error (its message), as assimp's
/// post-processing would read out of bounds.
std::string repairFaces(aiMesh& mesh, unsigned meshIndex)
{
    unsigned kept = 0, types = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        for (unsigned k = 0; k < face.mNumIndices; ++k)
            if (face.mIndices[k] >= mesh.mNumVertices)
                return "face " + std::to_string(f) + (meshIndex > 0 ? " of mesh " + std::to_string(meshIndex) : "")
                    + " refers to vertex " + std::to_string(face.mIndices[k]) + ", but there are "
                    + std::to_string(mesh.mNumVertices) + " vertices";
        const unsigned n = face.mNumIndices;
        if (n == 0)
            continue;
        types |= n == 1 ? aiPrimitiveType_POINT : n == 2 ? aiPrimitiveType_LINE : n == 3 ? aiPrimitiveType_TRIANGLE
                                                                                       : aiPrimitiveType_POLYGON;
        if (kept != f)
            mesh.mFaces[kept] = mesh.mFaces[f]; // aiFace copies its indices
        ++kept;
    }
    mesh.mNumFaces = kept; // the array keeps its length; delete[] frees every face
    // A mesh of bare vertices counts as points, which the post-processing removes.
    mesh.mPrimitiveTypes = types != 0 ? types : static_cast<unsigned>(aiPrimitiveType_POINT);
    return {};
}

/// What is wrong with a PLY file's header, empty if nothing: assimp's PLY reader crashes on some
/// malformed headers (an element without a name, no end_header), so they are refused before it.
std::string plyHeaderProblem(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::string line;
    std::size_t read = 0;
    for (int number = 1; std::getline(in, line); ++number) {
        read += line.size() + 1;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        std::istringstream words(line);
        std::string word, name, extra;
        words >> word;
        const std::string at = "line " + std::to_string(number) + ": ";
        if (number == 1) {
            if (word != "ply")
                return at + "expected 'ply', found '" + line.substr(0, 40) + "'";
        } else if (number == 2) {
            std::string version;
            if (word != "format" || !(words >> name >> version)
                || (name != "ascii" && name != "binary_little_endian" && name != "binary_big_endian"))
                return at + "expected 'format ascii|binary_little_endian|binary_big_endian 1.0', found '"
                    + line.substr(0, 60) + "'";
        } else if (word == "end_header") {
            return {};
        } else if (word == "element") {
            long long count = -1;
            if (!(words >> name >> count) || count < 0 || (words >> extra))
                return at + "expected 'element NAME COUNT', found '" + line.substr(0, 60) + "'";
        } else if (word == "property") {
            if (!(words >> name >> extra))
                return at + "expected 'property TYPE NAME', found '" + line.substr(0, 60) + "'";
        } else if (word != "comment" && word != "obj_info" && !word.empty()) {
            return at + "expected element, property, comment or end_header, found '" + line.substr(0, 60) + "'";
        }
        if (read > (1u << 16))
            break;
    }
    return "no end_header in the first 64 KiB";
}

/// What is wrong with a COLLADA file's index lists, empty if nothing. assimp reads a <p> element's
/// text as whole numbers until its end, and a character that cannot start one (a letter, a
/// decimal point) stops it from advancing: it then appends zeros until memory runs out. So every
/// <p> is checked first: blanks and whole numbers with an optional sign, nothing else (no
/// entities, comments or CDATA either).
std::string daeIndexProblem(const std::filesystem::path& file, std::uintmax_t bytes)
{
    std::ifstream in(file, std::ios::binary);
    std::string text(static_cast<std::size_t>(bytes), '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
        if (text.compare(at, 4, "<!--") == 0) { // a commented-out <p> is not read
            at = text.find("-->", at + 4);
            if (at == std::string::npos)
                break;
            continue;
        }
        if (text.compare(at, 2, "<p") != 0)
            continue;
        const std::size_t after = at + 2;
        if (after >= text.size() || !(text[after] == '>' || text[after] == '/' || blank(text[after])))
            continue; // <param>, <polylist>, ...
        const std::size_t close = text.find('>', after);
        if (close == std::string::npos)
            return textPosition(text, at) + ": the <p> element is not closed";
        if (text[close - 1] == '/')
            continue; // <p/>: no indices
        for (std::size_t i = close + 1; i < text.size(); ++i) {
            const char c = text[i];
            if (c == '<') {
                if (text.compare(i, 3, "</p") == 0)
                    break;
                // A comment or CDATA section would hide its text from this check but not from assimp.
                return textPosition(text, i) + ": the index list <p> holds markup, where only whole numbers belong";
            }
            if (blank(c) || digit(c))
                continue;
            if ((c == '+' || c == '-') && i + 1 < text.size() && digit(text[i + 1]))
                continue;
            const std::string shown = std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c)
                                                                                  : "byte " + std::to_string(static_cast<unsigned char>(c));
            return textPosition(text, i) + ": the index list <p> holds '" + shown + "', where only whole numbers belong";
        }
    }
    return {};
}

/// How many triangles a file holds at least, read without parsing it, so that a huge mesh is
/// refused before the importer allocates it.
struct TriangleCount {
    std::uint64_t count = 0;
    bool exact = false;
};

/// Lines that start (after blanks) with key followed by a blank, counted in chunks (a binary file
/// may have no line breaks at all).
std::uint64_t countKeyLines(std::ifstream& in, std::string_view key)
{
    std::uint64_t n = 0;
    std::size_t matched = 0;   // characters of key matched on this line
    bool skipping = false;     // this line does not start with key
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer), in.gcount() > 0) {
        const std::streamsize got = in.gcount();
        for (std::streamsize i = 0; i < got; ++i) {
            const char c = buffer[i];
            if (c == '\n') {
                matched = 0;
                skipping = false;
                continue;
            }
            if (skipping)
                continue;
            const bool blank = c == ' ' || c == '\t' || c == '\r';
            if (matched == 0 && blank)
                continue;
            if (matched < key.size()) {
                if (c == key[matched])
                    ++matched;
                else
                    skipping = true;
            } else {
                n += blank ? 1 : 0;
                skipping = true;
            }
        }
    }
    return n;
}

TriangleCount trianglesAtLeast(const std::filesystem::path& file, std::uintmax_t bytes)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    std::ifstream in(file, std::ios::binary);
    if (ext == ".stl") {
        // Binary STL: an 80-byte header (which may start with "solid"), the facet count, 50 bytes a facet.
        char head[84] = {};
        in.read(head, sizeof head);
        if (in.gcount() == sizeof head) {
            std::uint32_t facets = 0;
            std::memcpy(&facets, head + 80, sizeof facets);
            if (84 + 50 * static_cast<std::uint64_t>(facets) == bytes)
                return {facets, true};
        }
        in.clear();
        in.seekg(0);
        return {countKeyLines(in, "facet"), true};
    }
    if (ext == ".obj")
        return {countKeyLines(in, "f"), false};
    if (ext == ".ply") {
        // The header declares the faces; each is one triangle or more.
        std::string line;
        for (int lines = 0; lines < 1000 && std::getline(in, line) && line.rfind("end_header", 0) != 0; ++lines) {
            std::istringstream words(line);
            std::string element, name;
            std::uint64_t n = 0;
            if (words >> element >> name >> n && element == "element" && name == "face")
                return {n, false};
        }
    }
    return {};
}

} // namespace

Expected<TriangleMesh> loadMesh(const std::filesystem::path& file, const MeshLoadOptions& options)
{
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        return fail(name, "", std::filesystem::exists(file, ec) ? "expected a mesh file, found a folder or a device"
                                                              : "mesh file not found");
    const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
    if (ec)
        return fail(name, "", "cannot read the file size: " + ec.message());
    if (bytes == 0)
        return fail(name, "", "mesh file is empty");
    if (bytes > options.maxFileBytes)
        return fail(name, "", "mesh file is " + std::to_string(bytes >> 20) + " MiB, more than the limit of "
                                  + std::to_string(options.maxFileBytes >> 20) + " MiB; decimate it first");
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".ply")
        if (const std::string problem = plyHeaderProblem(file); !problem.empty())
            return fail(name, "", "not a readable PLY file: " + problem);
    if (extension == ".dae")
        if (const std::string problem = daeIndexProblem(file, bytes); !problem.empty())
            return fail(name, "", "not a readable COLLADA file: " + problem);
    if (const TriangleCount least = trianglesAtLeast(file, bytes); least.count > options.maxTriangles)
        return fail(name, "", "mesh has " + std::string(least.exact ? "" : "at least ") + std::to_string(least.count)
                                  + " triangles, more than the limit of " + std::to_string(options.maxTriangles)
                                  + "; decimate it first");

    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // Read first, post-process second: Debian's assimp keeps its assertions, and its triangulation
    // aborts the process on faces without indices or on primitive types that disagree with the
    // faces (a malformed PLY has both), so the faces are checked and put right in between.
    const aiScene* scene = importer.ReadFile(name, 0);
    if (scene) {
        bool surface = false;
        for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
            if (const std::string problem = repairFaces(*scene->mMeshes[i], i); !problem.empty())
                return fail(name, "", "not a readable mesh: " + problem);
            surface = surface || (scene->mMeshes[i]->mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON));
        }
        if (!surface)
            return fail(name, "", "mesh has no triangles");
        scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    }
    if (!scene || !scene->mRootNode) {
        const std::string why = importer.GetErrorString();
        // assimp's post-processing drops a file of bare vertices and then says "No meshes remaining".
        if (why.find("No meshes remaining") != std::string::npos)
            return fail(name, "", "mesh has no triangles");
        return fail(name, "", "not a readable mesh (STL, OBJ, DAE or PLY expected): " + why);
    }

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

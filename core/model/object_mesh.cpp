#include "core/model/object_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <set>
#include <unordered_map>

namespace dexplan {

namespace {

struct CellKey {
    std::int64_t x, y, z;
    bool operator==(const CellKey&) const = default;
};

struct CellHash {
    std::size_t operator()(const CellKey& k) const
    {
        std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h);
    }
};

std::int64_t cellIndex(double v, double cell)
{
    // Clamped so that a far-away vertex cannot overflow the conversion.
    return static_cast<std::int64_t>(std::clamp(std::floor(v / cell), -4e18, 4e18));
}

CellKey cellOf(const Vec3& p, double cell)
{
    return {cellIndex(p.x(), cell), cellIndex(p.y(), cell), cellIndex(p.z(), cell)};
}

// The two uses of an edge by triangles, and how many uses there are in all.
struct EdgeUse {
    int count = 0;
    std::array<int, 2> triangle{-1, -1};
    std::array<bool, 2> forward{false, false}; // the triangle walks the edge from the lower index up
};

using EdgeMap = std::unordered_map<std::uint64_t, EdgeUse>;

std::uint64_t edgeKey(int a, int b)
{
    if (a > b)
        std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

EdgeMap buildEdges(const TriangleMesh& mesh)
{
    EdgeMap edges;
    edges.reserve(mesh.triangles.size() * 2);
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
        const Eigen::Vector3i& tri = mesh.triangles[static_cast<std::size_t>(t)];
        for (int k = 0; k < 3; ++k) {
            const int a = tri[k], b = tri[(k + 1) % 3];
            EdgeUse& use = edges[edgeKey(a, b)];
            if (use.count < 2) {
                use.triangle[static_cast<std::size_t>(use.count)] = t;
                use.forward[static_cast<std::size_t>(use.count)] = a < b;
            }
            ++use.count;
        }
    }
    return edges;
}

// Breadth-first walk over the pieces; flip (if given) receives a consistent relative winding.
std::vector<int> walkPieces(const TriangleMesh& mesh, const EdgeMap& edges, std::vector<char>* flip, int& pieces)
{
    const std::size_t n = mesh.triangles.size();
    std::vector<int> piece(n, -1);
    std::vector<char> localFlip(n, 0);
    pieces = 0;
    std::deque<int> queue;
    for (std::size_t start = 0; start < n; ++start) {
        if (piece[start] >= 0)
            continue;
        piece[start] = pieces;
        queue.push_back(static_cast<int>(start));
        while (!queue.empty()) {
            const int t = queue.front();
            queue.pop_front();
            const Eigen::Vector3i& tri = mesh.triangles[static_cast<std::size_t>(t)];
            for (int k = 0; k < 3; ++k) {
                const int a = tri[k], b = tri[(k + 1) % 3];
                const EdgeUse& use = edges.at(edgeKey(a, b));
                if (use.count != 2)
                    continue;
                const std::size_t self = use.triangle[0] == t ? 0 : 1;
                const int other = use.triangle[1 - self];
                if (other < 0 || other == t || piece[static_cast<std::size_t>(other)] >= 0)
                    continue;
                piece[static_cast<std::size_t>(other)] = pieces;
                // Consistent neighbours walk a shared edge in opposite directions.
                const bool effective = use.forward[self] != (localFlip[static_cast<std::size_t>(t)] != 0);
                localFlip[static_cast<std::size_t>(other)] = use.forward[1 - self] == effective ? 1 : 0;
                queue.push_back(other);
            }
        }
        ++pieces;
    }
    if (flip)
        *flip = std::move(localFlip);
    return piece;
}

double triangleArea(const TriangleMesh& m, const Eigen::Vector3i& t)
{
    return 0.5 * (m.vertices[static_cast<std::size_t>(t[1])] - m.vertices[static_cast<std::size_t>(t[0])])
                     .cross(m.vertices[static_cast<std::size_t>(t[2])] - m.vertices[static_cast<std::size_t>(t[0])])
                     .norm();
}

} // namespace

TriangleMesh weldVertices(const TriangleMesh& mesh, double tolerance, MeshRepairReport* report)
{
    // With no tolerance only equal positions weld; any cell size finds them.
    const double cell = tolerance > 0.0 ? tolerance : 1.0;
    std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
    std::vector<int> remap(mesh.vertices.size(), -1);
    TriangleMesh out;
    std::size_t welded = 0;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vec3& p = mesh.vertices[i];
        const CellKey c = cellOf(p, cell);
        int found = -1;
        for (std::int64_t dx = -1; dx <= 1 && found < 0; ++dx)
            for (std::int64_t dy = -1; dy <= 1 && found < 0; ++dy)
                for (std::int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
                    const auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
                    if (it == grid.end())
                        continue;
                    for (int j : it->second)
                        if ((out.vertices[static_cast<std::size_t>(j)] - p).norm() <= tolerance) {
                            found = j;
                            break;
                        }
                }
        if (found >= 0) {
            remap[i] = found;
            ++welded;
        } else {
            remap[i] = static_cast<int>(out.vertices.size());
            grid[c].push_back(remap[i]);
            out.vertices.push_back(p);
        }
    }

    const double diagonal = mesh.bounds().isEmpty() ? 0.0 : mesh.bounds().diagonal().norm();
    const double minArea = 1e-14 * diagonal * diagonal;
    std::size_t degenerate = 0, duplicate = 0;
    std::set<std::array<int, 3>> seen;
    for (const Eigen::Vector3i& t : mesh.triangles) {
        const Eigen::Vector3i r(remap[static_cast<std::size_t>(t[0])], remap[static_cast<std::size_t>(t[1])],
                                remap[static_cast<std::size_t>(t[2])]);
        if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2] || triangleArea(out, r) <= minArea) {
            ++degenerate;
            continue;
        }
        // The same triangle twice (either winding) is one surface, listed again.
        std::array<int, 3> key{r[0], r[1], r[2]};
        std::sort(key.begin(), key.end());
        if (!seen.insert(key).second) {
            ++duplicate;
            continue;
        }
        out.triangles.push_back(r);
    }

    // Drop vertices no triangle uses, so that bounds() describes the surface.
    std::vector<int> used(out.vertices.size(), -1);
    TriangleMesh compact;
    for (Eigen::Vector3i& t : out.triangles)
        for (int k = 0; k < 3; ++k) {
            int& u = used[static_cast<std::size_t>(t[k])];
            if (u < 0) {
                u = static_cast<int>(compact.vertices.size());
                compact.vertices.push_back(out.vertices[static_cast<std::size_t>(t[k])]);
            }
            t[k] = u;
        }
    compact.triangles = std::move(out.triangles);

    if (report) {
        report->weldedVertices = welded;
        report->degenerateTriangles = degenerate;
        report->duplicateTriangles = duplicate;
    }
    return compact;
}

std::vector<int> meshPieces(const TriangleMesh& mesh, int* pieceCount)
{
    int pieces = 0;
    std::vector<int> piece = walkPieces(mesh, buildEdges(mesh), nullptr, pieces);
    if (pieceCount)
        *pieceCount = pieces;
    return piece;
}

std::size_t orientOutward(TriangleMesh& mesh)
{
    const EdgeMap edges = buildEdges(mesh);
    std::vector<char> flip;
    int pieces = 0;
    const std::vector<int> piece = walkPieces(mesh, edges, &flip, pieces);
    const std::size_t n = mesh.triangles.size();

    std::vector<char> open(static_cast<std::size_t>(pieces), 0);
    std::vector<Vec3> centroid(static_cast<std::size_t>(pieces), Vec3::Zero());
    std::vector<double> weight(static_cast<std::size_t>(pieces), 0.0);
    for (std::size_t t = 0; t < n; ++t) {
        const Eigen::Vector3i& tri = mesh.triangles[t];
        const std::size_t p = static_cast<std::size_t>(piece[t]);
        for (int k = 0; k < 3; ++k) {
            if (edges.at(edgeKey(tri[k], tri[(k + 1) % 3])).count != 2)
                open[p] = 1;
            centroid[p] += mesh.vertices[static_cast<std::size_t>(tri[k])];
            weight[p] += 1.0;
        }
    }
    const Vec3 meshCentre = surfaceCentroid(mesh);

    std::vector<double> volume(static_cast<std::size_t>(pieces), 0.0);
    for (std::size_t t = 0; t < n; ++t) {
        const std::size_t p = static_cast<std::size_t>(piece[t]);
        const Vec3 ref = open[p] ? meshCentre : Vec3(centroid[p] / weight[p]);
        const Eigen::Vector3i& tri = mesh.triangles[t];
        Vec3 a = mesh.vertices[static_cast<std::size_t>(tri[0])] - ref;
        Vec3 b = mesh.vertices[static_cast<std::size_t>(tri[1])] - ref;
        Vec3 c = mesh.vertices[static_cast<std::size_t>(tri[2])] - ref;
        if (flip[t])
            std::swap(b, c);
        volume[p] += a.dot(b.cross(c)) / 6.0;
    }

    std::size_t flipped = 0;
    for (std::size_t t = 0; t < n; ++t) {
        const bool reverse = (flip[t] != 0) != (volume[static_cast<std::size_t>(piece[t])] < 0.0);
        if (reverse) {
            std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
            ++flipped;
        }
    }
    return flipped;
}

TriangleMesh repairObjectMesh(const TriangleMesh& mesh, MeshRepairReport& report)
{
    const double diagonal = mesh.bounds().isEmpty() ? 0.0 : mesh.bounds().diagonal().norm();
    TriangleMesh repaired = weldVertices(mesh, 1e-7 * diagonal, &report);
    report.flippedTriangles = orientOutward(repaired);

    const EdgeMap edges = buildEdges(repaired);
    report.openEdges = 0;
    for (const auto& [key, use] : edges)
        report.openEdges += use.count != 2 ? 1 : 0;

    int pieces = 0;
    const std::vector<int> piece = walkPieces(repaired, edges, nullptr, pieces);
    std::vector<char> open(static_cast<std::size_t>(pieces), 0);
    for (std::size_t t = 0; t < repaired.triangles.size(); ++t) {
        const Eigen::Vector3i& tri = repaired.triangles[t];
        for (int k = 0; k < 3; ++k)
            if (edges.at(edgeKey(tri[k], tri[(k + 1) % 3])).count != 2)
                open[static_cast<std::size_t>(piece[t])] = 1;
    }
    report.pieces = static_cast<std::size_t>(pieces);
    report.closedPieces = static_cast<std::size_t>(std::count(open.begin(), open.end(), 0));
    report.volume = repaired.signedVolume();
    return repaired;
}

Vec3 surfaceCentroid(const TriangleMesh& mesh)
{
    double area = 0.0;
    Vec3 c = Vec3::Zero();
    for (const Eigen::Vector3i& t : mesh.triangles) {
        const double a = triangleArea(mesh, t);
        area += a;
        c += a
            * (mesh.vertices[static_cast<std::size_t>(t[0])] + mesh.vertices[static_cast<std::size_t>(t[1])]
               + mesh.vertices[static_cast<std::size_t>(t[2])])
            / 3.0;
    }
    return area > 0.0 ? Vec3(c / area) : Vec3::Zero();
}

namespace {

int rayCrossings(const TriangleMesh& mesh, const Vec3& p, const Vec3& d)
{
    int hits = 0;
    for (const Eigen::Vector3i& t : mesh.triangles) {
        const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
        const Vec3 e1 = mesh.vertices[static_cast<std::size_t>(t[1])] - a;
        const Vec3 e2 = mesh.vertices[static_cast<std::size_t>(t[2])] - a;
        const Vec3 h = d.cross(e2);
        const double det = e1.dot(h);
        if (std::abs(det) < 1e-300)
            continue;
        const Vec3 s = p - a;
        const double u = s.dot(h) / det;
        if (u < 0.0 || u > 1.0)
            continue;
        const Vec3 q = s.cross(e1);
        const double v = d.dot(q) / det;
        if (v < 0.0 || u + v > 1.0)
            continue;
        if (e2.dot(q) / det > 0.0)
            ++hits;
    }
    return hits;
}

} // namespace

bool insideClosedMesh(const TriangleMesh& mesh, const Vec3& p)
{
    // Three oblique rays vote, so that a ray grazing an edge or a vertex cannot decide alone.
    static const Vec3 directions[3] = {Vec3(0.5773502691896258, 0.5776391, 0.5770614).normalized(),
                                       Vec3(-0.6123724, 0.3535534, 0.7071068).normalized(),
                                       Vec3(0.2672612, -0.8017837, -0.5345225).normalized()};
    int votes = 0;
    for (const Vec3& d : directions)
        votes += rayCrossings(mesh, p, d) % 2;
    return votes >= 2;
}

} // namespace dexplan

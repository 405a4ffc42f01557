#include "core/model/point_shell.h"

#include "core/model/object_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <unordered_map>

namespace dexplan {

namespace {

constexpr double kPi = std::numbers::pi;

// SplitMix64: a small generator whose output, unlike std's distributions, is the same everywhere.
class Random {
public:
    explicit Random(std::uint64_t seed) : m_state(seed) {}
    double uniform()
    {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        return static_cast<double>(z >> 11) * 0x1.0p-53;
    }

private:
    std::uint64_t m_state;
};

struct Cell {
    std::int64_t x, y, z;
    bool operator==(const Cell&) const = default;
};

struct CellHash {
    std::size_t operator()(const Cell& c) const
    {
        std::uint64_t h = static_cast<std::uint64_t>(c.x) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint64_t>(c.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= static_cast<std::uint64_t>(c.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h);
    }
};

// Grows the spacing until count(spacing) fits under maxPoints; count must fall as spacing grows.
double fitSpacing(double spacing, std::size_t maxPoints, const std::function<std::size_t(double)>& count)
{
    maxPoints = std::max<std::size_t>(maxPoints, 1);
    for (int i = 0; i < 200; ++i) {
        const std::size_t n = count(spacing);
        if (n <= maxPoints)
            return spacing;
        spacing *= std::max(1.01, std::sqrt(static_cast<double>(n) / static_cast<double>(maxPoints)) * 1.001);
    }
    return spacing;
}

std::size_t divisions(double length, double spacing)
{
    return static_cast<std::size_t>(std::max(1.0, std::round(length / spacing)));
}

struct Sampled {
    std::vector<Vec3> points, normals;
    std::vector<std::size_t> triangle; // the triangle each sample lies on
};

// Dart throwing over a fixed candidate set: the samples of one mesh at one spacing.
Sampled dartThrow(const TriangleMesh& mesh, const std::vector<double>& cumulativeArea,
                  const std::vector<Vec3>& faceNormal, double spacing, std::size_t candidates)
{
    Sampled out;
    if (cumulativeArea.empty() || cumulativeArea.back() <= 0.0)
        return out;
    const double total = cumulativeArea.back();
    Random random(0x5EED0F0B1EC7ull);
    std::unordered_map<Cell, std::vector<int>, CellHash> grid;
    const double r2 = spacing * spacing;
    auto cellOf = [spacing](const Vec3& p) {
        return Cell{static_cast<std::int64_t>(std::floor(p.x() / spacing)),
                    static_cast<std::int64_t>(std::floor(p.y() / spacing)),
                    static_cast<std::int64_t>(std::floor(p.z() / spacing))};
    };
    for (std::size_t i = 0; i < candidates; ++i) {
        const double pick = random.uniform() * total;
        const std::size_t t = std::min<std::size_t>(
            static_cast<std::size_t>(std::upper_bound(cumulativeArea.begin(), cumulativeArea.end(), pick)
                                     - cumulativeArea.begin()),
            cumulativeArea.size() - 1);
        const double su = std::sqrt(random.uniform());
        const double v = random.uniform();
        const Eigen::Vector3i& tri = mesh.triangles[t];
        const Vec3 p = (1.0 - su) * mesh.vertices[static_cast<std::size_t>(tri[0])]
            + su * (1.0 - v) * mesh.vertices[static_cast<std::size_t>(tri[1])]
            + su * v * mesh.vertices[static_cast<std::size_t>(tri[2])];
        const Vec3& n = faceNormal[t];
        const Cell c = cellOf(p);
        bool free = true;
        for (std::int64_t dx = -1; dx <= 1 && free; ++dx)
            for (std::int64_t dy = -1; dy <= 1 && free; ++dy)
                for (std::int64_t dz = -1; dz <= 1 && free; ++dz) {
                    const auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
                    if (it == grid.end())
                        continue;
                    for (int j : it->second) {
                        const std::size_t k = static_cast<std::size_t>(j);
                        if ((out.points[k] - p).squaredNorm() < r2 && out.normals[k].dot(n) > 0.0) {
                            free = false;
                            break;
                        }
                    }
                }
        if (!free)
            continue;
        grid[c].push_back(static_cast<int>(out.points.size()));
        out.points.push_back(p);
        out.normals.push_back(n);
        out.triangle.push_back(t);
    }
    return out;
}

} // namespace

PointShell sampleMeshSurface(const TriangleMesh& mesh_O, double spacing, std::size_t maxPoints)
{
    PointShell shell;
    shell.spacing = spacing;
    MeshRepairReport report;
    const TriangleMesh mesh = repairObjectMesh(mesh_O, report);
    if (mesh.empty() || !(spacing > 0.0))
        return shell;

    std::vector<double> cumulative;
    std::vector<Vec3> inward;
    cumulative.reserve(mesh.triangles.size());
    inward.reserve(mesh.triangles.size());
    double area = 0.0;
    for (const Eigen::Vector3i& t : mesh.triangles) {
        const Vec3 cross = (mesh.vertices[static_cast<std::size_t>(t[1])] - mesh.vertices[static_cast<std::size_t>(t[0])])
                               .cross(mesh.vertices[static_cast<std::size_t>(t[2])]
                                      - mesh.vertices[static_cast<std::size_t>(t[0])]);
        const double a = 0.5 * cross.norm();
        area += a;
        cumulative.push_back(area);
        inward.push_back(a > 0.0 ? Vec3(-cross.normalized()) : Vec3::Zero());
    }
    if (!(area > 0.0))
        return shell;

    // Random sequential packing of discs of diameter `spacing` covers about 0.55 of the plane:
    // about 0.7 samples per spacing².
    constexpr double kDensity = 0.7;
    constexpr double kOversampling = 12.0;
    maxPoints = std::max<std::size_t>(maxPoints, 1);
    double s = spacing;
    const double estimate = kDensity * area / (s * s);
    if (estimate > static_cast<double>(maxPoints))
        s = std::sqrt(kDensity * area / static_cast<double>(maxPoints));
    Sampled sampled;
    for (int attempt = 0; attempt < 50; ++attempt) {
        const double expected = kDensity * area / (s * s);
        const std::size_t candidates =
            static_cast<std::size_t>(std::clamp(kOversampling * expected, 64.0, 4.0e6));
        sampled = dartThrow(mesh, cumulative, inward, s, candidates);
        if (sampled.points.size() <= maxPoints)
            break;
        s *= std::sqrt(static_cast<double>(sampled.points.size()) / static_cast<double>(maxPoints)) * 1.01;
    }

    // A sample of one piece that lies inside another, closed piece is inside the object, not on it
    // (convex decompositions overlap and touch).
    int pieces = 0;
    const std::vector<int> piece = meshPieces(mesh, &pieces);
    if (pieces > 1) {
        std::vector<TriangleMesh> parts(static_cast<std::size_t>(pieces));
        std::vector<std::unordered_map<int, int>> local(static_cast<std::size_t>(pieces));
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            const std::size_t k = static_cast<std::size_t>(piece[t]);
            Eigen::Vector3i tri;
            for (int c = 0; c < 3; ++c) {
                const int v = mesh.triangles[t][c];
                const auto [it, added] = local[k].try_emplace(v, static_cast<int>(parts[k].vertices.size()));
                if (added)
                    parts[k].vertices.push_back(mesh.vertices[static_cast<std::size_t>(v)]);
                tri[c] = it->second;
            }
            parts[k].triangles.push_back(tri);
        }
        std::vector<Eigen::AlignedBox3d> box;
        std::vector<char> closed;
        for (const TriangleMesh& part : parts) {
            box.push_back(part.bounds());
            closed.push_back(part.boundaryOrNonManifoldEdges() == 0 ? 1 : 0);
        }
        // Tested a quarter spacing outside the sample's own face: the faces where pieces touch
        // (convex decompositions leave sub-millimetre gaps there) are dropped, while where two
        // pieces share a face plane the samples of both stay (the face is on the surface). A hair
        // outside too, for samples just inside a thin piece.
        const double nudges[2] = {0.25 * s, 1e-6 * mesh.bounds().diagonal().norm()};
        Sampled kept;
        for (std::size_t i = 0; i < sampled.points.size(); ++i) {
            const std::size_t own = static_cast<std::size_t>(piece[sampled.triangle[i]]);
            bool inside = false;
            for (const double nudge : nudges) {
                const Vec3 p = sampled.points[i] - nudge * sampled.normals[i];
                for (std::size_t k = 0; k < parts.size() && !inside; ++k)
                    inside = k != own && closed[k] && box[k].contains(p) && insideClosedMesh(parts[k], p);
            }
            if (!inside) {
                kept.points.push_back(sampled.points[i]);
                kept.normals.push_back(sampled.normals[i]);
                kept.triangle.push_back(sampled.triangle[i]);
            }
        }
        sampled = std::move(kept);
    }

    shell.points = std::move(sampled.points);
    shell.normals = std::move(sampled.normals);
    shell.spacing = s;
    shell.capped = s > spacing;
    return shell;
}

PointShell sampleBoxSurface(const Vec3& size, double spacing, std::size_t maxPoints)
{
    auto count = [&size](double s) {
        const std::size_t nx = divisions(size.x(), s), ny = divisions(size.y(), s), nz = divisions(size.z(), s);
        return 2 * (nx * ny + ny * nz + nx * nz);
    };
    const double s = fitSpacing(spacing, maxPoints, count);
    PointShell shell;
    shell.spacing = s;
    shell.capped = s > spacing;
    const Vec3 half = 0.5 * size;
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const std::size_t nu = divisions(size[u], s), nv = divisions(size[v], s);
        for (int side : {-1, 1}) {
            for (std::size_t i = 0; i < nu; ++i)
                for (std::size_t j = 0; j < nv; ++j) {
                    Vec3 p;
                    p[axis] = side * half[axis];
                    p[u] = -half[u] + (static_cast<double>(i) + 0.5) * size[u] / static_cast<double>(nu);
                    p[v] = -half[v] + (static_cast<double>(j) + 0.5) * size[v] / static_cast<double>(nv);
                    Vec3 n = Vec3::Zero();
                    n[axis] = -side;
                    shell.points.push_back(p);
                    shell.normals.push_back(n);
                }
        }
    }
    return shell;
}

PointShell sampleRectangleSides(double width, double height, double spacing, std::size_t maxPoints)
{
    auto count = [=](double s) { return 2 * (divisions(width, s) + divisions(height, s)); };
    const double s = fitSpacing(spacing, maxPoints, count);
    PointShell shell;
    shell.spacing = s;
    shell.capped = s > spacing;
    const double hx = 0.5 * width, hy = 0.5 * height;
    // Counter-clockwise around the rectangle: bottom, right, top, left.
    const std::size_t nx = divisions(width, s), ny = divisions(height, s);
    for (std::size_t i = 0; i < nx; ++i) {
        shell.points.emplace_back(-hx + (static_cast<double>(i) + 0.5) * width / static_cast<double>(nx), -hy, 0.0);
        shell.normals.emplace_back(0.0, 1.0, 0.0);
    }
    for (std::size_t i = 0; i < ny; ++i) {
        shell.points.emplace_back(hx, -hy + (static_cast<double>(i) + 0.5) * height / static_cast<double>(ny), 0.0);
        shell.normals.emplace_back(-1.0, 0.0, 0.0);
    }
    for (std::size_t i = 0; i < nx; ++i) {
        shell.points.emplace_back(hx - (static_cast<double>(i) + 0.5) * width / static_cast<double>(nx), hy, 0.0);
        shell.normals.emplace_back(0.0, -1.0, 0.0);
    }
    for (std::size_t i = 0; i < ny; ++i) {
        shell.points.emplace_back(-hx, hy - (static_cast<double>(i) + 0.5) * height / static_cast<double>(ny), 0.0);
        shell.normals.emplace_back(1.0, 0.0, 0.0);
    }
    return shell;
}

PointShell sampleSphereSurface(double radius, double spacing, std::size_t maxPoints)
{
    auto count = [radius](double s) {
        return std::max<std::size_t>(12, static_cast<std::size_t>(std::llround(4.0 * kPi * radius * radius / (s * s))));
    };
    const double s = fitSpacing(spacing, std::max<std::size_t>(maxPoints, 12), count);
    PointShell shell;
    shell.spacing = s;
    shell.capped = s > spacing;
    const std::size_t n = count(s);
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (std::size_t i = 0; i < n; ++i) {
        const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(n);
        const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = golden * static_cast<double>(i);
        const Vec3 u(rho * std::cos(phi), rho * std::sin(phi), z);
        shell.points.push_back(radius * u);
        shell.normals.push_back(-u);
    }
    return shell;
}

PointShell sampleCylinderSurface(double radius, double length, double spacing, std::size_t maxPoints)
{
    auto ringCount = [](double r, double s) {
        return std::max<std::size_t>(3, static_cast<std::size_t>(std::round(2.0 * kPi * r / s)));
    };
    auto count = [&](double s) {
        const std::size_t side = divisions(length, s) * ringCount(radius, s);
        const std::size_t rings = divisions(radius, s);
        std::size_t cap = 0;
        for (std::size_t k = 0; k < rings; ++k) {
            const double r = (static_cast<double>(k) + 0.5) * radius / static_cast<double>(rings);
            cap += k == 0 && rings == 1 ? 1 : ringCount(r, s);
        }
        return side + 2 * cap;
    };
    const double s = fitSpacing(spacing, maxPoints, count);
    PointShell shell;
    shell.spacing = s;
    shell.capped = s > spacing;

    const std::size_t nz = divisions(length, s), around = ringCount(radius, s);
    for (std::size_t i = 0; i < nz; ++i) {
        const double z = -0.5 * length + (static_cast<double>(i) + 0.5) * length / static_cast<double>(nz);
        const double stagger = (i % 2 == 0 ? 0.0 : 0.5);
        for (std::size_t j = 0; j < around; ++j) {
            const double phi = 2.0 * kPi * (static_cast<double>(j) + stagger) / static_cast<double>(around);
            shell.points.emplace_back(radius * std::cos(phi), radius * std::sin(phi), z);
            shell.normals.emplace_back(-std::cos(phi), -std::sin(phi), 0.0);
        }
    }
    const std::size_t rings = divisions(radius, s);
    for (int side : {-1, 1}) {
        for (std::size_t k = 0; k < rings; ++k) {
            if (k == 0 && rings == 1) {
                // A cap smaller than the spacing gets one sample, at its centre.
                shell.points.emplace_back(0.0, 0.0, side * 0.5 * length);
                shell.normals.emplace_back(0.0, 0.0, -side);
                continue;
            }
            const double r = (static_cast<double>(k) + 0.5) * radius / static_cast<double>(rings);
            const std::size_t m = ringCount(r, s);
            for (std::size_t j = 0; j < m; ++j) {
                const double phi = 2.0 * kPi * (static_cast<double>(j) + 0.5 * static_cast<double>(k % 2)) / static_cast<double>(m);
                shell.points.emplace_back(r * std::cos(phi), r * std::sin(phi), side * 0.5 * length);
                shell.normals.emplace_back(0.0, 0.0, -side);
            }
        }
    }
    return shell;
}

} // namespace dexplan

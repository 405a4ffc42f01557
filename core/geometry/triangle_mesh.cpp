#include "core/geometry/triangle_mesh.h"

#include <map>
#include <utility>

namespace dexplan {

Eigen::AlignedBox3d TriangleMesh::bounds() const
{
    Eigen::AlignedBox3d box;
    for (const Vec3& v : vertices)
        box.extend(v);
    return box;
}

double TriangleMesh::area() const
{
    double a = 0.0;
    for (const Eigen::Vector3i& t : triangles)
        a += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
    return a;
}

double TriangleMesh::signedVolume() const
{
    double v = 0.0;
    for (const Eigen::Vector3i& t : triangles)
        v += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]])) / 6.0;
    return v;
}

Vec3 TriangleMesh::volumeCentroid() const
{
    double v = 0.0;
    Vec3 c = Vec3::Zero();
    for (const Eigen::Vector3i& t : triangles) {
        const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &d = vertices[t[2]];
        const double vt = a.dot(b.cross(d)) / 6.0;
        v += vt;
        c += vt * (a + b + d) / 4.0;
    }
    return c / v;
}

std::size_t TriangleMesh::boundaryOrNonManifoldEdges() const
{
    std::map<std::pair<int, int>, int> uses;
    for (const Eigen::Vector3i& t : triangles) {
        for (int k = 0; k < 3; ++k) {
            int a = t[k], b = t[(k + 1) % 3];
            if (a > b)
                std::swap(a, b);
            ++uses[{a, b}];
        }
    }
    std::size_t bad = 0;
    for (const auto& [edge, n] : uses)
        bad += n != 2 ? 1 : 0;
    return bad;
}

TriangleMesh TriangleMesh::transformed(const Pose& X) const
{
    TriangleMesh m = *this;
    for (Vec3& v : m.vertices)
        v = X * v;
    return m;
}

void TriangleMesh::append(const TriangleMesh& other)
{
    const int offset = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const Eigen::Vector3i& t : other.triangles)
        triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

} // namespace dexplan

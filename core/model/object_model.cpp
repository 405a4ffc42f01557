#include "core/model/object_model.h"

#include "core/model/mesh_loader.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

namespace dexplan {

namespace {

constexpr double kPi = std::numbers::pi;
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

constexpr std::array<std::pair<ObjectKind, std::string_view>, 5> kKindNames{{
    {ObjectKind::Mesh, "mesh"},
    {ObjectKind::Box, "box"},
    {ObjectKind::Rectangle, "rectangle"},
    {ObjectKind::Sphere, "sphere"},
    {ObjectKind::Cylinder, "cylinder"},
}};

std::string number(double v)
{
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

std::string vector3(const Vec3& v)
{
    std::ostringstream s;
    s.precision(6);
    s << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
    return s.str();
}

std::shared_ptr<Bvh> makeBvh(const TriangleMesh& mesh)
{
    auto bvh = std::make_shared<Bvh>();
    std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const Eigen::Vector3i& t : mesh.triangles)
        triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                               static_cast<std::size_t>(t[2]));
    bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
    bvh->addSubModel(vertices, triangles);
    bvh->endModel();
    bvh->computeLocalAABB();
    return bvh;
}

std::shared_ptr<fcl::CollisionGeometryd> cloneGeometry(const fcl::CollisionGeometryd& g)
{
    std::shared_ptr<fcl::CollisionGeometryd> copy;
    if (const auto* bvh = dynamic_cast<const Bvh*>(&g))
        copy = std::make_shared<Bvh>(*bvh);
    else if (const auto* box = dynamic_cast<const fcl::Boxd*>(&g))
        copy = std::make_shared<fcl::Boxd>(*box);
    else if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(&g))
        copy = std::make_shared<fcl::Sphered>(*sphere);
    else if (const auto* cylinder = dynamic_cast<const fcl::Cylinderd*>(&g))
        copy = std::make_shared<fcl::Cylinderd>(*cylinder);
    if (copy)
        copy->computeLocalAABB();
    return copy;
}

bool positiveFinite(double v)
{
    return std::isfinite(v) && v > 0.0;
}

// Checks the fields every kind shares; the file is named for mesh objects.
Expected<void> checkCommon(const ObjectSpec& spec, const std::string& file)
{
    if (!positiveFinite(spec.spacing))
        return fail(file, "object.spacing", "expected a spacing > 0 m, found " + number(spec.spacing));
    if (spec.maxPoints < 1)
        return fail(file, "object.max_points", "expected at least 1 point, found 0");
    if (!std::isfinite(spec.mass) || spec.mass < 0.0)
        return fail(file, "object.mass", "expected a mass >= 0 kg (0: from the volume), found " + number(spec.mass));
    if (!positiveFinite(spec.density))
        return fail(file, "object.density", "expected a density > 0 kg/m³, found " + number(spec.density));
    if (spec.centerOfMass && !spec.centerOfMass->allFinite())
        return fail(file, "object.center_of_mass", "expected finite coordinates, found " + vector3(*spec.centerOfMass));
    return {};
}

} // namespace

std::string_view objectKindName(ObjectKind kind)
{
    for (const auto& [k, name] : kKindNames)
        if (k == kind)
            return name;
    return "unknown";
}

std::optional<ObjectKind> objectKindFromName(std::string_view name)
{
    for (const auto& [k, n] : kKindNames)
        if (n == name)
            return k;
    return std::nullopt;
}

struct ObjectModel::Data {
    ObjectSpec spec;
    TriangleMesh surface;
    PointShell shell;
    double mass = 0.0;
    double volume = 0.0;
    bool volumeReliable = true;
    Pose X_MO = Pose::Identity();
    double maxRadius = 0.0;
    Eigen::AlignedBox3d bounds;
    MeshRepairReport repair;
    std::shared_ptr<fcl::CollisionGeometryd> collision;
};

ObjectModel::ObjectModel(std::shared_ptr<const Data> data) : m_data(std::move(data)) {}

namespace {

// Moves surface and shell (both in M) into O at the CM and derives bounds and radius.
template <class Data>
void moveToCentre(Data& d, const Vec3& cm_M)
{
    d.X_MO = Pose::Identity();
    d.X_MO.translation() = cm_M;
    d.surface = d.surface.transformed(d.X_MO.inverse());
    for (Vec3& p : d.shell.points)
        p -= cm_M;
    d.bounds = d.surface.bounds();
    d.maxRadius = 0.0;
    for (const Vec3& p : d.shell.points)
        d.maxRadius = std::max(d.maxRadius, p.norm());
}

} // namespace

Expected<ObjectModel> ObjectModel::create(const ObjectSpec& spec)
{
    if (spec.kind == ObjectKind::Mesh) {
        const std::string file = spec.mesh.string();
        if (spec.mesh.empty())
            return fail("", "object.file", "expected the path of a mesh file, found an empty path");
        if (!spec.scale.allFinite() || (spec.scale.array() == 0.0).any())
            return fail(file, "object.scale", "expected finite, non-zero scale factors, found " + vector3(spec.scale));
        if (auto ok = checkCommon(spec, file); !ok)
            return std::unexpected(ok.error());
        MeshLoadOptions options;
        options.scale = spec.scale;
        Expected<TriangleMesh> mesh = loadMesh(spec.mesh, options);
        if (!mesh)
            return std::unexpected(mesh.error());
        return fromMesh(*mesh, spec);
    }

    if (auto ok = checkCommon(spec, ""); !ok)
        return std::unexpected(ok.error());
    auto data = std::make_shared<Data>();
    Data& d = *data;
    d.spec = spec;
    const Vec3 cm = spec.centerOfMass.value_or(Vec3::Zero());
    switch (spec.kind) {
    case ObjectKind::Box:
    case ObjectKind::Rectangle: {
        const bool rectangle = spec.kind == ObjectKind::Rectangle;
        if (!spec.size.allFinite() || (spec.size.array() <= 0.0).any())
            return fail("", "object.size",
                        std::string(rectangle ? "expected width, height and thickness > 0 m"
                                              : "expected three extents > 0 m")
                            + ", found " + vector3(spec.size));
        if (rectangle && cm.z() != 0.0)
            return fail("", "object.center_of_mass",
                        "a rectangle's centre of mass must lie on its mid-plane (z = 0), found z = " + number(cm.z()));
        d.volume = spec.size.prod();
        d.surface = boxSurface(spec.size);
        d.shell = rectangle ? sampleRectangleSides(spec.size.x(), spec.size.y(), spec.spacing, spec.maxPoints)
                            : sampleBoxSurface(spec.size, spec.spacing, spec.maxPoints);
        if (cm.isZero(0.0))
            d.collision = std::make_shared<fcl::Boxd>(spec.size);
        break;
    }
    case ObjectKind::Sphere:
        if (!positiveFinite(spec.radius))
            return fail("", "object.radius", "expected a radius > 0 m, found " + number(spec.radius));
        d.volume = 4.0 / 3.0 * kPi * std::pow(spec.radius, 3);
        d.surface = sphereSurface(spec.radius, 48);
        d.shell = sampleSphereSurface(spec.radius, spec.spacing, spec.maxPoints);
        if (cm.isZero(0.0))
            d.collision = std::make_shared<fcl::Sphered>(spec.radius);
        break;
    case ObjectKind::Cylinder:
        if (!positiveFinite(spec.radius))
            return fail("", "object.radius", "expected a radius > 0 m, found " + number(spec.radius));
        if (!positiveFinite(spec.length))
            return fail("", "object.length", "expected a length > 0 m, found " + number(spec.length));
        d.volume = kPi * spec.radius * spec.radius * spec.length;
        d.surface = cylinderSurface(spec.radius, spec.length, 48);
        d.shell = sampleCylinderSurface(spec.radius, spec.length, spec.spacing, spec.maxPoints);
        if (cm.isZero(0.0))
            d.collision = std::make_shared<fcl::Cylinderd>(spec.radius, spec.length);
        break;
    case ObjectKind::Mesh:
        break; // handled above
    }
    d.mass = spec.mass > 0.0 ? spec.mass : spec.density * d.volume;
    moveToCentre(d, cm);
    if (!d.collision)
        d.collision = makeBvh(d.surface);
    d.collision->computeLocalAABB();
    return ObjectModel(std::move(data));
}

Expected<ObjectModel> ObjectModel::fromMesh(const TriangleMesh& mesh_M, const ObjectSpec& spec)
{
    const std::string file = spec.mesh.string();
    if (spec.kind != ObjectKind::Mesh)
        return fail(file, "object.shape", "expected a mesh object, found \"" + std::string(objectKindName(spec.kind)) + "\"");
    if (auto ok = checkCommon(spec, file); !ok)
        return std::unexpected(ok.error());
    if (mesh_M.empty())
        return fail(file, "", "mesh has no triangles");
    for (const Vec3& v : mesh_M.vertices)
        if (!v.allFinite())
            return fail(file, "", "mesh has a vertex that is not a finite number");
    const int vertices = static_cast<int>(mesh_M.vertices.size());
    for (std::size_t t = 0; t < mesh_M.triangles.size(); ++t)
        if ((mesh_M.triangles[t].array() < 0).any() || (mesh_M.triangles[t].array() >= vertices).any())
            return fail(file, "", "triangle " + std::to_string(t) + " refers to a vertex the mesh does not have (it has "
                                      + std::to_string(vertices) + ")");

    auto data = std::make_shared<Data>();
    Data& d = *data;
    d.spec = spec;
    d.surface = repairObjectMesh(mesh_M, d.repair);
    if (d.surface.empty())
        return fail(file, "", "mesh has no triangles of non-zero area");

    const bool closed = d.repair.closed();
    // A closed mesh that encloses almost nothing (a flat, doubled sheet) has no usable volume either.
    const double extent = d.surface.bounds().diagonal().norm();
    const bool solid = closed && d.repair.volume > 1e-9 * extent * extent * extent;
    d.volumeReliable = solid;
    d.volume = solid ? d.repair.volume : 0.0;
    if (spec.mass > 0.0) {
        d.mass = spec.mass;
    } else if (!closed) {
        return fail(file, "object.mass",
                    "the mesh is not closed (" + std::to_string(d.repair.openEdges)
                        + " boundary or non-manifold edges), so its volume is unreliable: give the mass");
    } else if (!solid) {
        return fail(file, "object.mass", "the mesh encloses no volume (" + number(d.repair.volume)
                                             + " m³), so the mass cannot come from the density: give the mass");
    } else {
        d.mass = spec.density * d.volume;
    }
    const Vec3 cm = spec.centerOfMass ? *spec.centerOfMass
                                      : (solid ? d.surface.volumeCentroid() : surfaceCentroid(d.surface));

    d.shell = sampleMeshSurface(d.surface, spec.spacing, spec.maxPoints);
    if (d.shell.empty())
        return fail(file, "", "the surface has no area to put a point shell on");
    moveToCentre(d, cm);
    d.collision = makeBvh(d.surface);
    return ObjectModel(std::move(data));
}

const ObjectSpec& ObjectModel::spec() const { return m_data->spec; }
ObjectKind ObjectModel::kind() const { return m_data->spec.kind; }
bool ObjectModel::planar() const { return m_data->spec.kind == ObjectKind::Rectangle; }
const TriangleMesh& ObjectModel::surface() const { return m_data->surface; }
const PointShell& ObjectModel::shell() const { return m_data->shell; }
double ObjectModel::mass() const { return m_data->mass; }
double ObjectModel::volume() const { return m_data->volume; }
bool ObjectModel::volumeReliable() const { return m_data->volumeReliable; }
Pose ObjectModel::X_MO() const { return m_data->X_MO; }
double ObjectModel::maxRadius() const { return m_data->maxRadius; }
Eigen::AlignedBox3d ObjectModel::bounds() const { return m_data->bounds; }
const MeshRepairReport& ObjectModel::repairReport() const { return m_data->repair; }
std::shared_ptr<fcl::CollisionGeometryd> ObjectModel::collisionGeometry() const { return m_data->collision; }

std::shared_ptr<fcl::CollisionGeometryd> ObjectModel::cloneCollisionGeometry() const
{
    return cloneGeometry(*m_data->collision);
}

TriangleMesh boxSurface(const Vec3& size)
{
    TriangleMesh m;
    const Vec3 h = 0.5 * size;
    for (int i = 0; i < 8; ++i)
        m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    // Two triangles per face, wound counter-clockwise seen from outside.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        m.triangles.emplace_back(f[0], f[1], f[2]);
        m.triangles.emplace_back(f[0], f[2], f[3]);
    }
    return m;
}

TriangleMesh sphereSurface(double radius, int segments)
{
    segments = std::max(segments, 4);
    const int rings = std::max(segments / 2, 2);
    TriangleMesh m;
    m.vertices.emplace_back(0.0, 0.0, -radius);
    for (int i = 1; i < rings; ++i) {
        const double theta = kPi * i / rings - kPi / 2;
        for (int j = 0; j < segments; ++j) {
            const double phi = 2.0 * kPi * j / segments;
            m.vertices.emplace_back(radius * std::cos(theta) * std::cos(phi), radius * std::cos(theta) * std::sin(phi),
                                    radius * std::sin(theta));
        }
    }
    m.vertices.emplace_back(0.0, 0.0, radius);
    const int top = static_cast<int>(m.vertices.size()) - 1;
    auto at = [segments](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };
    for (int j = 0; j < segments; ++j)
        m.triangles.emplace_back(0, at(1, j + 1), at(1, j));
    for (int i = 1; i + 1 < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            m.triangles.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
            m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
        }
    for (int j = 0; j < segments; ++j)
        m.triangles.emplace_back(top, at(rings - 1, j), at(rings - 1, j + 1));
    return m;
}

TriangleMesh cylinderSurface(double radius, double length, int segments)
{
    segments = std::max(segments, 3);
    TriangleMesh m;
    const double h = 0.5 * length;
    for (int j = 0; j < segments; ++j) {
        const double phi = 2.0 * kPi * j / segments;
        m.vertices.emplace_back(radius * std::cos(phi), radius * std::sin(phi), -h);
        m.vertices.emplace_back(radius * std::cos(phi), radius * std::sin(phi), h);
    }
    const int bottom = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0.0, 0.0, -h);
    m.vertices.emplace_back(0.0, 0.0, h);
    const int top = bottom + 1;
    for (int j = 0; j < segments; ++j) {
        const int k = (j + 1) % segments;
        const int b0 = 2 * j, t0 = 2 * j + 1, b1 = 2 * k, t1 = 2 * k + 1;
        m.triangles.emplace_back(b0, b1, t1);
        m.triangles.emplace_back(b0, t1, t0);
        m.triangles.emplace_back(bottom, b1, b0);
        m.triangles.emplace_back(top, t0, t1);
    }
    return m;
}

} // namespace dexplan

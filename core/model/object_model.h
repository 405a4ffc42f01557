#pragma once

#include "core/common/error.h"
#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"
#include "core/model/object_mesh.h"
#include "core/model/point_shell.h"

#include <fcl/geometry/collision_geometry.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>

namespace dexplan {

/// The kinds of object a task can name (file: "mesh", "box", "rectangle", "sphere", "cylinder").
enum class ObjectKind { Mesh, Box, Rectangle, Sphere, Cylinder };

/// The file name of a kind ("mesh", "box", ...).
std::string_view objectKindName(ObjectKind kind);

/// The kind of a file name, or nothing if unknown.
std::optional<ObjectKind> objectKindFromName(std::string_view name);

/// How to make an object (what a task file says). Primitives are centred at their frame's origin:
/// a box or rectangle with its faces along the axes, a cylinder along z.
struct ObjectSpec {
    ObjectKind kind = ObjectKind::Box;
    std::filesystem::path mesh;           ///< Mesh: absolute after reading a task
    Vec3 scale = Vec3::Ones();            ///< Mesh: scale applied to vertices
    Vec3 size = Vec3::Zero();             ///< Box: full extents (m); Rectangle: (width x, height y, thickness z)
    double radius = 0.0;                  ///< Sphere, Cylinder (m)
    double length = 0.0;                  ///< Cylinder length along its z axis (m)
    double mass = 0.0;                    ///< kg; 0 means: from volume × density
    double density = 1000.0;              ///< kg/m³, used when mass is 0
    std::optional<Vec3> centerOfMass;     ///< in the mesh/primitive frame (m); default: volume centroid
    double spacing = 0.01;                ///< point shell spacing (m)
    std::size_t maxPoints = 20000;        ///< point shell cap

    bool operator==(const ObjectSpec&) const = default;
};

/// An object: its surface, point shell, mass and collision geometry, all in O (the frame at its CM,
/// axes parallel to the mesh/primitive frame M). Immutable after creation; copies share the data;
/// safe to share between threads.
class ObjectModel {
public:
    /// Makes the object a spec describes. Errors name the mesh file (for mesh problems) or the task
    /// file's field (e.g. "object.radius") and what was expected. A mesh is welded and oriented
    /// outward first (see repairObjectMesh()); its mass may come from its volume only if it is closed.
    static Expected<ObjectModel> create(const ObjectSpec& spec);

    /// The same for a mesh already in memory, in M (spec.kind must be Mesh; spec.mesh only names it
    /// in errors).
    static Expected<ObjectModel> fromMesh(const TriangleMesh& mesh_M, const ObjectSpec& spec);

    const ObjectSpec& spec() const;
    ObjectKind kind() const;
    bool planar() const;                  ///< Rectangle: shell only on the four side faces, normals in the x–y plane
    const TriangleMesh& surface() const;  ///< closed surface in O (for drawing and collision), outward wound
    const PointShell& shell() const;      ///< in O
    double mass() const;                  ///< kg
    double volume() const;                ///< m³ of the solid (of the primitive; of a closed mesh; 0 if unknown)
    bool volumeReliable() const;          ///< false for a mesh that is not closed
    Pose X_MO() const;                    ///< O (the CM) in the mesh/primitive frame
    double maxRadius() const;             ///< largest distance from the CM to a shell point (default torque scale ρ), m
    Eigen::AlignedBox3d bounds() const;   ///< of the surface, in O (m)
    const MeshRepairReport& repairReport() const; ///< Mesh: what loading found and repaired (zeros for primitives)

    /// In O: fcl::Box/Sphere/Cylinder for primitives centred on their CM, BVHModel<OBBRSS> for meshes
    /// and for primitives with an off-centre CM (their tessellated surface). Shared by all copies:
    /// fcl reads it concurrently, but making an fcl::CollisionObject from it rewrites its cached
    /// local AABB, so make collision objects from cloneCollisionGeometry() when threads do that.
    std::shared_ptr<fcl::CollisionGeometryd> collisionGeometry() const;

    /// A private copy of collisionGeometry(), for one thread's collision objects.
    std::shared_ptr<fcl::CollisionGeometryd> cloneCollisionGeometry() const;

private:
    struct Data;
    explicit ObjectModel(std::shared_ptr<const Data> data);
    std::shared_ptr<const Data> m_data;
};

/// A closed, outward-wound triangulation of a box of full extents `size` centred at the origin.
TriangleMesh boxSurface(const Vec3& size);

/// A closed UV-sphere triangulation (vertices on the sphere) with `segments` around z and
/// segments / 2 from pole to pole.
TriangleMesh sphereSurface(double radius, int segments = 32);

/// A closed triangulation of a cylinder along z centred at the origin, with `segments` around.
TriangleMesh cylinderSurface(double radius, double length, int segments = 32);

} // namespace dexplan

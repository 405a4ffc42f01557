#pragma once

#include "core/common/error.h"
#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dexplan {

/// The kind of a URDF joint as the hand model sees it (continuous joints are revolute with ±π).
enum class JointType { Revolute, Prismatic, Fixed };

/// One URDF joint on a finger's chain, base to tip.
struct ChainJoint {
    std::string name;
    JointType type = JointType::Fixed;
    Pose X_PJ = Pose::Identity();   ///< joint frame in its parent link's frame (URDF origin)
    bool translationOnly = false;   ///< X_PJ's rotation is exactly the identity (the usual rpy="0 0 0")
    Vec3 axis = Vec3::UnitZ();      ///< unit axis in the joint frame
    int dof = -1;                   ///< index of the finger DOF that drives it, -1 if fixed
    double multiplier = 1.0;        ///< joint value = multiplier * q[dof] + offset (mimic joints)
    double offset = 0.0;            ///< rad or m
    std::string childLink;
};

/// One actuated degree of freedom of a finger: a non-mimic joint, or a mimic joint whose master
/// is not on the same chain (then it is driven on its own; see docs/hand-profile.md).
struct FingerDof {
    std::string joint;              ///< the URDF joint whose value this DOF is
    double lower = 0, upper = 0;    ///< rad or m; intersected with the ranges of its mimic joints
    double effort = 0;              ///< N·m or N, > 0
    std::string mimicOf;            ///< the master joint off this chain, if the DOF is a mimic joint; else empty
};

/// A finger: the chain of joints from a palm link to its tip link, and its fingertip sphere.
struct Finger {
    std::string name, baseLink, tipLink;
    Pose X_HB = Pose::Identity();   ///< base link (a palm link) in H, joints above it at their reference values
    std::vector<ChainJoint> chain;  ///< base to tip
    std::vector<FingerDof> dofs;    ///< actuated DOFs, in the order they first appear on the chain
    Vec3 tipCenter_L = Vec3::Zero(); ///< fingertip sphere centre in the tip link frame, m
    double tipRadius = 0.0;         ///< m
    Vec3 padNormal_L = Vec3::UnitX(); ///< unit pad normal in the tip link frame
    double contactAngle = 0.0;      ///< usable contact angle γ around the pad normal, rad (π: whole sphere)

    int dofCount() const { return static_cast<int>(dofs.size()); }
    Eigen::VectorXd lower() const;  ///< lower DOF limits, rad or m
    Eigen::VectorXd upper() const;  ///< upper DOF limits, rad or m
    Eigen::VectorXd effort() const; ///< DOF effort limits, N·m or N
    Eigen::VectorXd middle() const; ///< middle of the joint ranges
    int jointCount() const;         ///< number of non-fixed joints on the chain (mimic joints included)
};

/// The kind of a collision or visual shape.
enum class ShapeKind { Box, Cylinder, Sphere, Mesh };

/// One collision or visual shape of a link.
struct Shape {
    ShapeKind kind = ShapeKind::Box;
    Pose X_LS = Pose::Identity();   ///< shape in its link frame (URDF origin; cylinder axis along z)
    Vec3 size = Vec3::Zero();       ///< box: full extents; cylinder: (radius, length, 0); sphere: (radius, 0, 0); m
    std::shared_ptr<const TriangleMesh> mesh; ///< Mesh only: in the link frame's units (scale applied), before X_LS
    Vec3 color = Vec3(0.7, 0.7, 0.75); ///< visual colour, RGB in [0,1]
    std::string source;             ///< Mesh only: the resolved mesh file
};

/// One link that has geometry. Geometry of links rigidly attached to it (fixed joints, or joints
/// off every finger chain, held at their reference values) is merged in, expressed in its frame.
struct LinkBody {
    std::string link;
    int finger = -1;                ///< -1: palm (or any link not on a finger chain, fixed in H)
    int chainIndex = -1;            ///< for finger links: index in Finger::chain whose childLink it is; -1 for the base
    Pose X_HL_fixed = Pose::Identity(); ///< for palm links: the link in H
    std::vector<Shape> collision;
    std::vector<Shape> visual;
};

/// How to load a hand.
struct HandLoadOptions {
    std::vector<std::filesystem::path> packagePaths; ///< extra folders to search for package:// URIs
};

/// Immutable kinematic tree of one hand with its fingers, read from a hand profile and its URDF.
/// Safe to share between threads.
class HandModel {
public:
    /// Reads the profile, its URDF and meshes. Errors name the file and the place (field, link, joint).
    static Expected<HandModel> load(const std::filesystem::path& profile, const HandLoadOptions& options = {});

    const std::string& name() const { return m_name; }
    std::span<const Finger> fingers() const { return m_fingers; }
    int fingerIndex(std::string_view name) const;          ///< -1 if none
    std::span<const LinkBody> bodies() const { return m_bodies; }
    bool planar() const { return m_planar; }               ///< profile says the hand works in H's x–y plane
    const std::string& contentHash() const { return m_hash; } ///< hex hash of URDF text + profile text + mesh file sizes, for caches
    const std::filesystem::path& profilePath() const { return m_profilePath; }
    const std::filesystem::path& urdfPath() const { return m_urdfPath; }
    const std::string& rootLink() const { return m_rootLink; } ///< the URDF root link, frame H
    std::span<const std::string> palmLinks() const { return m_palmLinks; }
    /// Non-fatal findings while loading (URDF parser warnings such as undefined materials).
    std::span<const std::string> warnings() const { return m_warnings; }

private:
    friend class HandModelBuilder;

    std::string m_name;
    std::vector<Finger> m_fingers;
    std::vector<LinkBody> m_bodies;
    bool m_planar = false;
    std::string m_hash;
    std::filesystem::path m_profilePath;
    std::filesystem::path m_urdfPath;
    std::string m_rootLink;
    std::vector<std::string> m_palmLinks;
    std::vector<std::string> m_warnings;
};

} // namespace dexplan

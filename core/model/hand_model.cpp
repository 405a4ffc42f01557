#include "core/model/hand_model.h"

#include "core/model/hand_profile.h"
#include "core/model/hand_urdf.h"
#include "core/model/mesh_loader.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

namespace dexplan {

Eigen::VectorXd Finger::lower() const
{
    Eigen::VectorXd v(dofCount());
    for (int i = 0; i < dofCount(); ++i)
        v[i] = dofs[static_cast<std::size_t>(i)].lower;
    return v;
}

Eigen::VectorXd Finger::upper() const
{
    Eigen::VectorXd v(dofCount());
    for (int i = 0; i < dofCount(); ++i)
        v[i] = dofs[static_cast<std::size_t>(i)].upper;
    return v;
}

Eigen::VectorXd Finger::effort() const
{
    Eigen::VectorXd v(dofCount());
    for (int i = 0; i < dofCount(); ++i)
        v[i] = dofs[static_cast<std::size_t>(i)].effort;
    return v;
}

Eigen::VectorXd Finger::middle() const
{
    return 0.5 * (lower() + upper());
}

int Finger::jointCount() const
{
    int n = 0;
    for (const ChainJoint& j : chain)
        n += j.type != JointType::Fixed ? 1 : 0;
    return n;
}

int HandModel::fingerIndex(std::string_view name) const
{
    for (std::size_t i = 0; i < m_fingers.size(); ++i)
        if (m_fingers[i].name == name)
            return static_cast<int>(i);
    return -1;
}

namespace {

namespace fs = std::filesystem;
using detail::UrdfDocument;

std::string inQuotes(const std::string& s)
{
    return "'" + s + "'";
}

std::string num(double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

Pose toPose(const urdf::Pose& p)
{
    Pose X = Pose::Identity();
    X.translation() = Vec3(p.position.x, p.position.y, p.position.z);
    Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
    if (q.norm() > 0)
        X.linear() = q.normalized().toRotationMatrix();
    return X;
}

/// Motion of a joint by value v (rad or m) about / along its unit axis.
Pose jointMotion(JointType type, const Vec3& axis, double v)
{
    Pose M = Pose::Identity();
    if (type == JointType::Revolute)
        M.linear() = Eigen::AngleAxisd(v, axis).toRotationMatrix();
    else if (type == JointType::Prismatic)
        M.translation() = v * axis;
    return M;
}

class Fnv1a {
public:
    void add(std::string_view s)
    {
        for (unsigned char c : s) {
            m_h ^= c;
            m_h *= 0x100000001b3ULL;
        }
        add64(s.size());
    }
    void add64(std::uint64_t v)
    {
        for (int i = 0; i < 8; ++i) {
            m_h ^= (v >> (8 * i)) & 0xffu;
            m_h *= 0x100000001b3ULL;
        }
    }
    std::string hex() const
    {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(m_h));
        return buf;
    }

private:
    std::uint64_t m_h = 0xcbf29ce484222325ULL;
};

} // namespace

/// Builds a HandModel from a profile and its URDF; one instance per load.
class HandModelBuilder {
public:
    HandModelBuilder(HandProfile profile, const HandLoadOptions& options)
        : m_profile(std::move(profile)), m_options(options)
    {
    }

    Expected<HandModel> build();

private:
    struct JointInfo {
        const urdf::Joint* joint = nullptr;
        JointType type = JointType::Fixed;
        Vec3 axis = Vec3::UnitZ();
        double lower = 0, upper = 0, effort = 0;
    };

    std::string profileFile() const { return m_profile.file.string(); }
    std::string urdfFile() const { return m_profile.urdf.string(); }

    Expected<JointInfo> jointInfo(const urdf::Joint& j, bool onChain) const;
    Expected<void> computeReferencePoses();
    Expected<Finger> buildFinger(std::size_t index);
    Expected<void> buildBodies();
    Expected<Shape> makeShape(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& link);

    HandProfile m_profile;
    const HandLoadOptions& m_options;
    UrdfDocument m_doc;
    std::string m_urdfText;
    std::map<std::string, Pose> m_refPose;            ///< link → X_HL with every joint at its reference value
    std::map<std::string, double> m_refValue;         ///< joint → reference value
    std::set<std::string> m_palm;
    std::map<std::string, std::pair<int, int>> m_chainLink; ///< chain child link → (finger, chain index)
    std::map<std::string, std::string> m_chainJointOwner;   ///< joint → finger name
    std::map<std::string, std::shared_ptr<const TriangleMesh>> m_meshCache; ///< resolved path + scale → mesh
    std::vector<std::uint64_t> m_meshSizes;
    HandModel m_model;
};

Expected<HandModelBuilder::JointInfo> HandModelBuilder::jointInfo(const urdf::Joint& j, bool onChain) const
{
    JointInfo info;
    info.joint = &j;
    const std::string place = detail::jointPlace(m_doc, j.name);
    switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
        info.type = JointType::Revolute;
        break;
    case urdf::Joint::PRISMATIC:
        info.type = JointType::Prismatic;
        break;
    case urdf::Joint::FIXED:
        info.type = JointType::Fixed;
        return info;
    default:
        if (onChain)
            return fail(urdfFile(), place,
                        "joint type not supported on a finger chain (expected revolute, continuous, prismatic or fixed)");
        info.type = JointType::Fixed; // floating or planar joints off the fingers stay at their origin
        return info;
    }
    const Vec3 axis(j.axis.x, j.axis.y, j.axis.z);
    if (!(axis.norm() > 1e-12) || !axis.allFinite())
        return fail(urdfFile(), place, "joint axis must be a non-zero vector, found (" + num(axis.x()) + " "
                                           + num(axis.y()) + " " + num(axis.z()) + ")");
    info.axis = axis.normalized();
    if (j.type == urdf::Joint::CONTINUOUS) {
        info.lower = -std::numbers::pi;
        info.upper = std::numbers::pi;
    } else if (j.limits) {
        info.lower = j.limits->lower;
        info.upper = j.limits->upper;
    }
    if (j.limits)
        info.effort = j.limits->effort;
    if (!onChain)
        return info;
    if (!std::isfinite(info.lower) || !std::isfinite(info.upper))
        return fail(urdfFile(), place, "joint limits must be finite numbers");
    if (info.lower > info.upper)
        return fail(urdfFile(), place, "lower limit " + num(info.lower) + " is above upper limit " + num(info.upper)
                                           + " (expected lower <= upper)");
    if (!j.limits)
        return fail(urdfFile(), place, "no effort limit: a finger joint needs <limit effort=\"...\"> (N·m or N)");
    if (!(info.effort > 0) || !std::isfinite(info.effort))
        return fail(urdfFile(), place, "effort limit must be > 0 (N·m or N), found " + num(info.effort));
    return info;
}

Expected<void> HandModelBuilder::computeReferencePoses()
{
    // Reference values: as given in the profile, else derived from a mimicked joint's given value, else 0.
    for (const auto& [name, value] : m_profile.baseJointValues) {
        if (!m_doc.model->getJoint(name))
            return fail(profileFile(), "base_joint_values." + name,
                        "joint " + inQuotes(name) + " is not in the URDF " + inQuotes(urdfFile()));
    }
    for (const auto& [name, joint] : m_doc.model->joints_) {
        double v = 0;
        if (const auto it = m_profile.baseJointValues.find(name); it != m_profile.baseJointValues.end())
            v = it->second;
        else if (joint->mimic && m_profile.baseJointValues.contains(joint->mimic->joint_name))
            v = joint->mimic->multiplier * m_profile.baseJointValues.at(joint->mimic->joint_name) + joint->mimic->offset;
        m_refValue[name] = v;
    }

    // Depth-first from the root.
    const std::string root = m_doc.model->getRoot()->name;
    m_refPose[root] = Pose::Identity();
    std::vector<std::string> stack{root};
    while (!stack.empty()) {
        const std::string link = stack.back();
        stack.pop_back();
        const auto l = m_doc.model->getLink(link);
        for (const auto& j : l->child_joints) {
            auto info = jointInfo(*j, false);
            if (!info)
                return std::unexpected(info.error());
            const Pose X = m_refPose[link] * toPose(j->parent_to_joint_origin_transform)
                           * jointMotion(info->type, info->axis, m_refValue[j->name]);
            if (m_refPose.contains(j->child_link_name))
                return fail(urdfFile(), detail::linkPlace(m_doc, j->child_link_name), "link reached twice: the joints form a loop");
            m_refPose[j->child_link_name] = X;
            stack.push_back(j->child_link_name);
        }
    }
    return {};
}

Expected<Finger> HandModelBuilder::buildFinger(std::size_t index)
{
    const FingerProfile& fp = m_profile.fingers[index];
    const std::string path = "fingers[" + std::to_string(index) + "]";
    Finger f;
    f.name = fp.name;
    f.tipLink = fp.tipLink;
    f.tipCenter_L = fp.tipCenter_L;
    f.tipRadius = fp.tipRadius;
    f.padNormal_L = fp.padNormal_L;
    f.contactAngle = fp.contactAngle;

    if (!m_doc.model->getLink(fp.tipLink))
        return fail(profileFile(), path + ".tip_link",
                    "link " + inQuotes(fp.tipLink) + " is not in the URDF " + inQuotes(urdfFile()));
    if (m_palm.contains(fp.tipLink))
        return fail(profileFile(), path + ".tip_link", "link " + inQuotes(fp.tipLink) + " is a palm link, not a fingertip");

    // Walk up from the tip to the first palm link.
    std::vector<urdf::JointConstSharedPtr> up;
    std::string link = fp.tipLink;
    while (!m_palm.contains(link)) {
        const auto l = m_doc.model->getLink(link);
        if (!l->parent_joint) {
            std::string palms;
            for (const std::string& p : m_profile.palmLinks)
                palms += (palms.empty() ? "" : ", ") + p;
            return fail(profileFile(), path + ".tip_link",
                        "link " + inQuotes(fp.tipLink) + " is not below any palm link (palm_links: " + palms + ")");
        }
        up.push_back(l->parent_joint);
        link = l->parent_joint->parent_link_name;
        if (up.size() > m_doc.model->joints_.size())
            return fail(urdfFile(), detail::linkPlace(m_doc, fp.tipLink), "the joints above this link form a loop");
    }
    f.baseLink = link;
    f.X_HB = m_refPose.at(link);

    // Chain base to tip; joint drivers resolved through (possibly nested) mimic tags.
    std::set<std::string> onChain;
    for (const auto& j : up)
        onChain.insert(j->name);
    std::map<std::string, int> dofOfDriver;
    for (auto it = up.rbegin(); it != up.rend(); ++it) {
        const urdf::Joint& j = **it;
        if (const auto owner = m_chainJointOwner.find(j.name); owner != m_chainJointOwner.end())
            return fail(profileFile(), path + ".tip_link",
                        "joint " + inQuotes(j.name) + " lies on the chains of fingers " + inQuotes(owner->second) + " and "
                            + inQuotes(f.name) + "; a joint drives one finger only (make the link below it a palm link)");
        m_chainJointOwner[j.name] = f.name;

        auto info = jointInfo(j, true);
        if (!info)
            return std::unexpected(info.error());
        ChainJoint cj;
        cj.name = j.name;
        cj.type = info->type;
        cj.X_PJ = toPose(j.parent_to_joint_origin_transform);
        cj.translationOnly = cj.X_PJ.linear() == Mat3::Identity();
        cj.axis = info->axis;
        cj.childLink = j.child_link_name;
        if (cj.type != JointType::Fixed) {
            // Resolve the mimic chain: value = m * master + o, master possibly a mimic itself.
            std::string driver = j.name;
            double m = 1.0, o = 0.0;
            std::string mimicOf;
            std::set<std::string> seen{j.name};
            for (auto cur = m_doc.model->getJoint(j.name); cur && cur->mimic;) {
                const auto master = m_doc.model->getJoint(cur->mimic->joint_name);
                if (!master)
                    return fail(urdfFile(), detail::jointPlace(m_doc, cur->name),
                                "mimics joint " + inQuotes(cur->mimic->joint_name) + ", which is not in the URDF");
                if (!seen.insert(master->name).second)
                    return fail(urdfFile(), detail::jointPlace(m_doc, j.name), "mimic joints mimic each other in a circle");
                if (!onChain.contains(master->name)) {
                    mimicOf = master->name; // master off this chain: this joint is its own DOF
                    break;
                }
                o = m * cur->mimic->offset + o;
                m = m * cur->mimic->multiplier;
                driver = master->name;
                cur = master;
            }
            if (!mimicOf.empty()) {
                driver = j.name;
                m = 1.0;
                o = 0.0;
            }
            auto found = dofOfDriver.find(driver);
            if (found == dofOfDriver.end()) {
                auto dinfo = jointInfo(*m_doc.model->getJoint(driver), true);
                if (!dinfo)
                    return std::unexpected(dinfo.error());
                FingerDof dof;
                dof.joint = driver;
                dof.lower = dinfo->lower;
                dof.upper = dinfo->upper;
                dof.effort = dinfo->effort;
                dof.mimicOf = mimicOf;
                f.dofs.push_back(dof);
                found = dofOfDriver.emplace(driver, f.dofCount() - 1).first;
            }
            cj.dof = found->second;
            cj.multiplier = m;
            cj.offset = o;
            // The DOF may only take values for which this joint stays within its own limits.
            if (driver != j.name && std::abs(m) > 1e-12) {
                FingerDof& dof = f.dofs[static_cast<std::size_t>(cj.dof)];
                double lo = (info->lower - o) / m, hi = (info->upper - o) / m;
                if (lo > hi)
                    std::swap(lo, hi);
                const double newLower = std::max(dof.lower, lo), newUpper = std::min(dof.upper, hi);
                if (newLower > newUpper + 1e-12)
                    return fail(urdfFile(), detail::jointPlace(m_doc, j.name),
                                "mimics " + inQuotes(driver) + " with multiplier " + num(m) + " and offset " + num(o)
                                    + ", but its limits [" + num(info->lower) + ", " + num(info->upper)
                                    + "] allow no value of " + inQuotes(driver) + " within [" + num(dof.lower) + ", "
                                    + num(dof.upper) + "]");
                dof.lower = newLower;
                dof.upper = std::max(newLower, newUpper);
            }
        }
        f.chain.push_back(cj);
    }
    if (f.dofs.empty())
        return fail(profileFile(), path + ".tip_link",
                    "the chain from palm link " + inQuotes(f.baseLink) + " to " + inQuotes(fp.tipLink) + " has no movable joint");

    if (m_profile.planar) {
        // In a planar hand every finger joint moves in H's x–y plane.
        Pose X = f.X_HB;
        for (const ChainJoint& cj : f.chain) {
            X = X * cj.X_PJ;
            const Vec3 a = X.linear() * cj.axis;
            if (cj.type == JointType::Revolute && std::abs(std::abs(a.z()) - 1.0) > 1e-9)
                return fail(urdfFile(), detail::jointPlace(m_doc, cj.name),
                            "the profile says planar, but this revolute joint's axis is not along H's z axis");
            if (cj.type == JointType::Prismatic && std::abs(a.z()) > 1e-9)
                return fail(urdfFile(), detail::jointPlace(m_doc, cj.name),
                            "the profile says planar, but this prismatic joint moves out of H's x–y plane");
        }
    }
    return f;
}

Expected<Shape> HandModelBuilder::makeShape(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& link)
{
    Shape s;
    s.X_LS = toPose(origin);
    const std::string place = detail::linkPlace(m_doc, link);
    auto positive = [&](double v, const char* what) -> Expected<void> {
        if (!(v > 0) || !std::isfinite(v))
            return fail(urdfFile(), place, std::string(what) + " must be > 0, found " + num(v));
        return {};
    };
    switch (g.type) {
    case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        s.kind = ShapeKind::Box;
        s.size = Vec3(b.dim.x, b.dim.y, b.dim.z);
        for (int i = 0; i < 3; ++i)
            if (auto ok = positive(s.size[i], "box size"); !ok)
                return std::unexpected(ok.error());
        break;
    }
    case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        s.kind = ShapeKind::Cylinder;
        s.size = Vec3(c.radius, c.length, 0);
        if (auto ok = positive(c.radius, "cylinder radius"); !ok)
            return std::unexpected(ok.error());
        if (auto ok = positive(c.length, "cylinder length"); !ok)
            return std::unexpected(ok.error());
        break;
    }
    case urdf::Geometry::SPHERE: {
        const auto& sp = static_cast<const urdf::Sphere&>(g);
        s.kind = ShapeKind::Sphere;
        s.size = Vec3(sp.radius, 0, 0);
        if (auto ok = positive(sp.radius, "sphere radius"); !ok)
            return std::unexpected(ok.error());
        break;
    }
    case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        s.kind = ShapeKind::Mesh;
        std::vector<fs::path> search = m_profile.packagePaths;
        search.insert(search.end(), m_options.packagePaths.begin(), m_options.packagePaths.end());
        auto resolved = detail::resolveMeshUri(m.filename, m_profile.urdf.parent_path(), search);
        if (!resolved)
            return fail(urdfFile(), place, resolved.error().message);
        std::error_code ec;
        if (!fs::is_regular_file(*resolved, ec))
            return fail(urdfFile(), place,
                        "mesh " + inQuotes(m.filename) + " not found (looked for " + resolved->string() + ")");
        const Vec3 scale(m.scale.x, m.scale.y, m.scale.z);
        for (int i = 0; i < 3; ++i)
            if (!(std::abs(scale[i]) > 0) || !std::isfinite(scale[i]))
                return fail(urdfFile(), place, "mesh " + inQuotes(m.filename) + ": scale must be non-zero, found " + num(scale[i]));
        s.source = resolved->string();
        const std::string key = s.source + "|" + num(scale.x()) + " " + num(scale.y()) + " " + num(scale.z());
        if (const auto it = m_meshCache.find(key); it != m_meshCache.end()) {
            s.mesh = it->second;
        } else {
            MeshLoadOptions options;
            options.scale = scale;
            auto mesh = loadMesh(*resolved, options);
            if (!mesh)
                return fail(urdfFile(), place, "mesh " + inQuotes(m.filename) + ": " + mesh.error().toString());
            s.mesh = std::make_shared<const TriangleMesh>(std::move(*mesh));
            m_meshCache.emplace(key, s.mesh);
            m_meshSizes.push_back(fs::file_size(*resolved, ec));
        }
        break;
    }
    }
    return s;
}

Expected<void> HandModelBuilder::buildBodies()
{
    std::map<std::string, std::size_t> bodyOf; // owner link → index in m_model.m_bodies
    for (const std::string& name : m_doc.linkOrder) {
        const auto l = m_doc.model->getLink(name);
        if (!l || (l->collision_array.empty() && l->visual_array.empty()))
            continue;
        // The owner: the nearest chain link at or above this link; none means fixed in H.
        std::string owner = name;
        Pose X_OL = Pose::Identity();
        while (!m_chainLink.contains(owner)) {
            const auto o = m_doc.model->getLink(owner);
            if (!o->parent_joint || m_palm.contains(owner))
                break;
            const auto& j = *o->parent_joint;
            auto info = jointInfo(j, false);
            if (!info)
                return std::unexpected(info.error());
            X_OL = toPose(j.parent_to_joint_origin_transform) * jointMotion(info->type, info->axis, m_refValue[j.name])
                   * X_OL;
            owner = j.parent_link_name;
        }
        const bool onFinger = m_chainLink.contains(owner);
        if (!onFinger) {
            owner = name;
            X_OL = Pose::Identity();
        }
        auto it = bodyOf.find(owner);
        if (it == bodyOf.end()) {
            LinkBody body;
            body.link = owner;
            if (onFinger) {
                body.finger = m_chainLink.at(owner).first;
                body.chainIndex = m_chainLink.at(owner).second;
            } else {
                body.X_HL_fixed = m_refPose.at(owner);
            }
            m_model.m_bodies.push_back(std::move(body));
            it = bodyOf.emplace(owner, m_model.m_bodies.size() - 1).first;
        }
        LinkBody& body = m_model.m_bodies[it->second];
        for (const auto& c : l->collision_array) {
            if (!c || !c->geometry)
                continue;
            auto s = makeShape(*c->geometry, c->origin, name);
            if (!s)
                return std::unexpected(s.error());
            s->X_LS = X_OL * s->X_LS;
            body.collision.push_back(std::move(*s));
        }
        for (const auto& v : l->visual_array) {
            if (!v || !v->geometry)
                continue;
            auto s = makeShape(*v->geometry, v->origin, name);
            if (!s)
                return std::unexpected(s.error());
            s->X_LS = X_OL * s->X_LS;
            if (v->material && v->material->texture_filename.empty())
                s->color = Vec3(v->material->color.r, v->material->color.g, v->material->color.b);
            body.visual.push_back(std::move(*s));
        }
    }
    return {};
}

Expected<HandModel> HandModelBuilder::build()
{
    {
        std::ifstream in(m_profile.urdf, std::ios::binary);
        std::error_code ec;
        if (!fs::is_regular_file(m_profile.urdf, ec) || !in)
            return fail(profileFile(), "urdf", "URDF file " + inQuotes(urdfFile()) + " not found");
        std::ostringstream buffer;
        buffer << in.rdbuf();
        m_urdfText = buffer.str();
    }
    auto doc = detail::parseUrdf(m_urdfText, urdfFile());
    if (!doc)
        return std::unexpected(doc.error());
    m_doc = std::move(*doc);

    for (std::size_t i = 0; i < m_profile.palmLinks.size(); ++i) {
        if (!m_doc.model->getLink(m_profile.palmLinks[i]))
            return fail(profileFile(), "palm_links[" + std::to_string(i) + "]",
                        "link " + inQuotes(m_profile.palmLinks[i]) + " is not in the URDF " + inQuotes(urdfFile()));
        m_palm.insert(m_profile.palmLinks[i]);
    }

    // Every link at the reference values (for palm links and X_HB), then the fingers.
    if (auto ok = computeReferencePoses(); !ok)
        return std::unexpected(ok.error());
    for (std::size_t i = 0; i < m_profile.fingers.size(); ++i) {
        auto f = buildFinger(i);
        if (!f)
            return std::unexpected(f.error());
        for (std::size_t k = 0; k < f->chain.size(); ++k)
            m_chainLink[f->chain[k].childLink] = {static_cast<int>(i), static_cast<int>(k)};
        m_model.m_fingers.push_back(std::move(*f));
    }
    for (const auto& [name, value] : m_profile.baseJointValues) {
        if (m_chainJointOwner.contains(name))
            return fail(profileFile(), "base_joint_values." + name,
                        "joint " + inQuotes(name) + " lies on the chain of finger " + inQuotes(m_chainJointOwner.at(name))
                            + "; only joints off the fingers take reference values");
    }
    if (auto ok = buildBodies(); !ok)
        return std::unexpected(ok.error());

    m_model.m_name = m_profile.name;
    m_model.m_planar = m_profile.planar;
    m_model.m_profilePath = m_profile.file;
    m_model.m_urdfPath = m_profile.urdf;
    m_model.m_rootLink = m_doc.model->getRoot()->name;
    m_model.m_palmLinks = m_profile.palmLinks;
    m_model.m_warnings = m_doc.warnings;

    Fnv1a hash;
    hash.add(m_urdfText);
    hash.add(m_profile.text);
    for (std::uint64_t size : m_meshSizes)
        hash.add64(size);
    m_model.m_hash = hash.hex();
    return std::move(m_model);
}

Expected<HandModel> HandModel::load(const std::filesystem::path& profile, const HandLoadOptions& options)
{
    auto p = readHandProfile(profile);
    if (!p)
        return std::unexpected(p.error());
    HandModelBuilder builder(std::move(*p), options);
    return builder.build();
}

} // namespace dexplan

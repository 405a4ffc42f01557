#include "core/collision/hand_collision.h"

#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"

#include <fcl/fcl.h>

#include <utility>

namespace dexplan {

namespace {

using Geometry = fcl::CollisionGeometryd;

struct Part {
    std::shared_ptr<Geometry> geometry;
    Pose X_LS = Pose::Identity();
    Vec3 sphereCenter_L = Vec3::Zero(); ///< the bounding sphere's centre in the link frame
    double sphereRadius = 0.0;          ///< 0: not known, never ruled out by it
};

/// A geometry's bounding sphere (that of its local box) placed in H.
struct Sphere {
    Vec3 center;
    double radius;
};

struct Body {
    std::string link;
    int finger = -1;
    int chainIndex = -1; // -1: fixed in H (palm or a finger's base)
    bool isTip = false;
    Pose X_HL_fixed = Pose::Identity();
    std::vector<Part> parts;
};

std::shared_ptr<Geometry> makeGeometry(const Shape& shape)
{
    switch (shape.kind) {
    case ShapeKind::Box:
        return std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
    case ShapeKind::Cylinder:
        return std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
    case ShapeKind::Sphere:
        return std::make_shared<fcl::Sphered>(shape.size.x());
    case ShapeKind::Mesh: {
        if (!shape.mesh || shape.mesh->empty())
            return nullptr;
        auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Vector3d> vertices(shape.mesh->vertices.begin(), shape.mesh->vertices.end());
        std::vector<fcl::Triangle> triangles;
        triangles.reserve(shape.mesh->triangles.size());
        for (const Eigen::Vector3i& t : shape.mesh->triangles)
            triangles.emplace_back(t[0], t[1], t[2]);
        model->beginModel();
        model->addSubModel(vertices, triangles);
        model->endModel();
        return model;
    }
    }
    return nullptr;
}

const Pose& bodyPose(const Body& body, std::span<const Pose> X_HL)
{
    if (body.chainIndex < 0)
        return body.X_HL_fixed;
    return X_HL[static_cast<std::size_t>(body.chainIndex)];
}

/// True when two bounding spheres are apart by more than kSphereMargin: no narrow phase can
/// then find contact. A sphere of radius 0 (a box not computed) is never ruled out.
bool spheresApart(const Sphere& a, const Sphere& b)
{
    constexpr double kSphereMargin = 1e-6; // m, well beyond the narrow phase's tolerance
    if (!(a.radius > 0.0) || !(b.radius > 0.0))
        return false;
    const double reach = a.radius + b.radius + kSphereMargin;
    return (a.center - b.center).squaredNorm() > reach * reach;
}

Sphere sphereOf(const Part& part, const Pose& X_HL)
{
    return {X_HL * part.sphereCenter_L, part.sphereRadius};
}

Sphere sphereOf(const Geometry& g, const Pose& X_HG)
{
    return {X_HG * g.aabb_center, g.aabb_radius};
}

/// Part a of a link at X_HA against geometry b at X_HB_geom, whose bounding sphere is bSphere.
/// Most pairs are far apart; the sphere test costs a fraction of FCL's narrow phase, and the
/// part's pose is composed only when it cannot rule the pair out.
bool collide(const Part& a, const Pose& X_HA, const Geometry& b, const Pose& X_HB_geom, const Sphere& bSphere,
             fcl::CollisionResultd* contacts = nullptr, std::size_t maxContacts = 1)
{
    if (spheresApart(sphereOf(a, X_HA), bSphere))
        return false;
    const Pose X_HS = X_HA * a.X_LS;
    fcl::CollisionRequestd request(maxContacts, contacts != nullptr);
    fcl::CollisionResultd local;
    fcl::CollisionResultd& result = contacts ? *contacts : local;
    fcl::collide(a.geometry.get(), X_HS, &b, X_HB_geom, request, result);
    return result.isCollision();
}

/// Two parts of links at X_HA and X_HB.
bool collide(const Part& a, const Pose& X_HA, const Part& b, const Pose& X_HB)
{
    const Sphere bSphere = sphereOf(b, X_HB);
    if (spheresApart(sphereOf(a, X_HA), bSphere))
        return false;
    return collide(a, X_HA, *b.geometry, X_HB * b.X_LS, bSphere);
}

} // namespace

struct HandCollisionModel::Impl {
    std::vector<Body> bodies;
    std::vector<std::vector<int>> fingerBodies; // indices into bodies, per finger (finger links only)
    std::vector<int> palmBodies;
    std::vector<char> disabled;                 // bodies × bodies, 1 for a pair never checked
    std::size_t disabledPairs = 0;
    std::size_t pair(int a, int b) const { return static_cast<std::size_t>(a) * bodies.size() + static_cast<std::size_t>(b); }
    bool isDisabled(int a, int b) const { return disabled[pair(a, b)] != 0; }
};

HandCollisionModel::HandCollisionModel()
    : m(std::make_unique<Impl>())
{
}
HandCollisionModel::HandCollisionModel(HandCollisionModel&&) noexcept = default;
HandCollisionModel& HandCollisionModel::operator=(HandCollisionModel&&) noexcept = default;
HandCollisionModel::~HandCollisionModel() = default;

HandCollisionModel HandCollisionModel::build(const HandModel& hand)
{
    HandCollisionModel model;
    Impl& d = *model.m;
    const auto fingers = hand.fingers();
    d.fingerBodies.resize(fingers.size());
    for (const LinkBody& lb : hand.bodies()) {
        Body body;
        body.link = lb.link;
        body.finger = lb.finger;
        body.chainIndex = lb.chainIndex;
        body.X_HL_fixed = lb.X_HL_fixed;
        for (const Shape& shape : lb.collision) {
            if (auto g = makeGeometry(shape)) {
                g->computeLocalAABB(); // for the bounding-sphere test
                Part part;
                part.sphereCenter_L = shape.X_LS * g->aabb_center;
                part.sphereRadius = g->aabb_radius;
                part.geometry = std::move(g);
                part.X_LS = shape.X_LS;
                body.parts.push_back(std::move(part));
            }
        }
        if (body.parts.empty())
            continue;
        if (lb.finger >= 0) {
            const Finger& f = fingers[static_cast<std::size_t>(lb.finger)];
            body.isTip = lb.link == f.tipLink;
            if (lb.chainIndex < 0) {
                // A finger's base link is fixed in H: treat it as palm.
                body.finger = -1;
            }
        }
        const int index = static_cast<int>(d.bodies.size());
        if (body.finger >= 0)
            d.fingerBodies[static_cast<std::size_t>(body.finger)].push_back(index);
        else
            d.palmBodies.push_back(index);
        d.bodies.push_back(std::move(body));
    }

    d.disabled.assign(d.bodies.size() * d.bodies.size(), 0);
    // Reference pose: every finger at the middle of its ranges.
    std::vector<std::vector<Pose>> poses;
    for (const Finger& f : fingers)
        poses.push_back(linkPoses(f, f.middle()));
    for (std::size_t fa = 0; fa < fingers.size(); ++fa) {
        for (std::size_t fb = fa + 1; fb < fingers.size(); ++fb) {
            for (int ia : d.fingerBodies[fa]) {
                for (int ib : d.fingerBodies[fb]) {
                    const Body& a = d.bodies[static_cast<std::size_t>(ia)];
                    const Body& b = d.bodies[static_cast<std::size_t>(ib)];
                    const Pose Xa = bodyPose(a, poses[fa]);
                    const Pose Xb = bodyPose(b, poses[fb]);
                    bool touching = false;
                    for (const Part& pa : a.parts)
                        for (const Part& pb : b.parts)
                            touching = touching || collide(pa, Xa, pb, Xb);
                    if (touching) {
                        d.disabled[d.pair(ia, ib)] = 1;
                        d.disabled[d.pair(ib, ia)] = 1;
                        ++d.disabledPairs;
                    }
                }
            }
        }
    }
    return model;
}

std::optional<std::string> HandCollisionModel::palmVsObject(const Geometry& object, const Pose& X_HO) const
{
    const Sphere objectSphere = sphereOf(object, X_HO);
    for (int i : m->palmBodies) {
        const Body& body = m->bodies[static_cast<std::size_t>(i)];
        for (const Part& part : body.parts) {
            if (collide(part, body.X_HL_fixed, object, X_HO, objectSphere))
                return body.link;
        }
    }
    return std::nullopt;
}

std::optional<std::string> HandCollisionModel::fingerVsObject(int finger, std::span<const Pose> X_HL,
                                                              const Geometry& object, const Pose& X_HO,
                                                              const Vec3& tipCenter_H, double tipRadius,
                                                              double tolerance) const
{
    const double allowed = 1.25 * tipRadius + tolerance;
    const Sphere objectSphere = sphereOf(object, X_HO);
    for (int i : m->fingerBodies[static_cast<std::size_t>(finger)]) {
        const Body& body = m->bodies[static_cast<std::size_t>(i)];
        const Pose X = bodyPose(body, X_HL);
        for (const Part& part : body.parts) {
            if (!body.isTip) {
                if (collide(part, X, object, X_HO, objectSphere))
                    return body.link;
                continue;
            }
            fcl::CollisionResultd result;
            if (!collide(part, X, object, X_HO, objectSphere, &result, 16))
                continue;
            for (std::size_t c = 0; c < result.numContacts(); ++c) {
                if ((result.getContact(c).pos - tipCenter_H).norm() > allowed)
                    return body.link;
            }
        }
    }
    // The fingertip sphere, shrunk by the tolerance, must stay outside the object.
    const double r = tipRadius - tolerance;
    if (r > 0.0) {
        const fcl::Sphered sphere(r);
        Pose X_HC = Pose::Identity();
        X_HC.translation() = tipCenter_H;
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(&sphere, X_HC, &object, X_HO, request, result);
        if (result.isCollision())
            return std::string("fingertip");
    }
    return std::nullopt;
}

std::optional<std::string> HandCollisionModel::fingerVsFinger(int fingerA, std::span<const Pose> X_HL_a, int fingerB,
                                                              std::span<const Pose> X_HL_b) const
{
    for (int ia : m->fingerBodies[static_cast<std::size_t>(fingerA)]) {
        const Body& a = m->bodies[static_cast<std::size_t>(ia)];
        const Pose& Xa = bodyPose(a, X_HL_a);
        for (int ib : m->fingerBodies[static_cast<std::size_t>(fingerB)]) {
            if (m->isDisabled(ia, ib))
                continue;
            const Body& b = m->bodies[static_cast<std::size_t>(ib)];
            const Pose& Xb = bodyPose(b, X_HL_b);
            for (const Part& pa : a.parts)
                for (const Part& pb : b.parts)
                    if (collide(pa, Xa, pb, Xb))
                        return a.link + "/" + b.link;
        }
    }
    return std::nullopt;
}

std::size_t HandCollisionModel::disabledPairCount() const
{
    return m->disabledPairs;
}

} // namespace dexplan

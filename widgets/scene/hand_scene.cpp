#include "widgets/scene/hand_scene.h"

#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"
#include "widgets/scene/coin_nodes.h"
#include "widgets/viewer/coin_init.h"

#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSphere.h>
#include <Inventor/nodes/SoTransform.h>

#include <algorithm>
#include <numbers>

namespace dexplan::ui {
namespace {

QColor toQColor(const Vec3& rgb)
{
    return QColor::fromRgbF(float(std::clamp(rgb.x(), 0.0, 1.0)), float(std::clamp(rgb.y(), 0.0, 1.0)),
                            float(std::clamp(rgb.z(), 0.0, 1.0)));
}

SoSeparator* makeShape(const Shape& shape)
{
    auto* root = new SoSeparator;
    root->addChild(makeTransform(shape.X_LS));
    switch (shape.kind) {
    case ShapeKind::Box: {
        root->addChild(makeMaterial(toQColor(shape.color)));
        auto* cube = new SoCube;
        cube->width = float(shape.size.x());
        cube->height = float(shape.size.y());
        cube->depth = float(shape.size.z());
        root->addChild(cube);
        break;
    }
    case ShapeKind::Cylinder: {
        root->addChild(makeMaterial(toQColor(shape.color)));
        // URDF cylinders lie along z, Coin's along y.
        root->addChild(makeTransform(Pose(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()))));
        auto* cylinder = new SoCylinder;
        cylinder->radius = float(shape.size.x());
        cylinder->height = float(shape.size.y());
        root->addChild(cylinder);
        break;
    }
    case ShapeKind::Sphere: {
        root->addChild(makeMaterial(toQColor(shape.color)));
        auto* sphere = new SoSphere;
        sphere->radius = float(shape.size.x());
        root->addChild(sphere);
        break;
    }
    case ShapeKind::Mesh:
        if (shape.mesh)
            root->addChild(makeMesh(*shape.mesh, toQColor(shape.color)));
        break;
    }
    return root;
}

} // namespace

HandScene::HandScene(const HandModel& hand, const HandSceneOptions& options) : m_hand(hand), m_options(options)
{
    ensureCoin();
    m_root = new SoSeparator;
    m_root->ref();
    setTag(m_root, "hand");

    const auto fingers = hand.fingers();
    m_q.resize(fingers.size());
    m_scale = 0.0;
    for (std::size_t f = 0; f < fingers.size(); ++f) {
        m_q[f] = fingers[f].middle();
        double reach = fingers[f].tipCenter_L.norm();
        for (const ChainJoint& joint : fingers[f].chain)
            reach += joint.X_PJ.translation().norm();
        m_scale = std::max(m_scale, reach);
    }
    m_scale = std::max(m_scale, 1e-3);

    for (const LinkBody& body : hand.bodies()) {
        const auto& shapes = m_options.collisionShapes || body.visual.empty() ? body.collision : body.visual;
        if (shapes.empty())
            continue;
        Node node;
        node.link = body.link;
        node.finger = body.finger;
        node.chainIndex = body.chainIndex;
        node.X_HL = body.finger >= 0 && body.chainIndex < 0 ? fingers[std::size_t(body.finger)].X_HB : body.X_HL_fixed;
        auto* separator = new SoSeparator;
        setTag(separator, "link_" + body.link);
        node.transform = makeTransform(node.X_HL);
        separator->addChild(node.transform);
        for (const Shape& shape : shapes)
            separator->addChild(makeShape(shape));
        m_root->addChild(separator);
        m_nodes.push_back(node);
    }

    for (std::size_t f = 0; f < fingers.size(); ++f) {
        const Finger& finger = fingers[f];
        const bool used = m_options.usedFingers.empty()
            || std::find(m_options.usedFingers.begin(), m_options.usedFingers.end(), int(f)) != m_options.usedFingers.end();
        auto* tip = new SoSeparator;
        setTag(tip, "tip_" + finger.name);
        auto* transform = makeTransform(Pose::Identity());
        tip->addChild(transform);
        m_tipTransforms.push_back(transform);
        tip->addChild(makeSphere(finger.tipCenter_L, displayTipRadius(int(f)),
                                 used ? fingerColour(int(f)) : QColor(150, 150, 150)));
        m_root->addChild(tip);
        auto* skeleton = new SoSeparator;
        setTag(skeleton, "link_" + finger.name);
        m_skeletons.push_back(skeleton);
        m_root->addChild(skeleton);
    }
    for (std::size_t f = 0; f < fingers.size(); ++f)
        update(int(f));
}

HandScene::~HandScene()
{
    m_root->unref();
}

double HandScene::displayTipRadius(int finger) const
{
    return std::max(m_hand.fingers()[std::size_t(finger)].tipRadius, 0.012 * m_scale);
}

void HandScene::setConfiguration(const std::vector<Eigen::VectorXd>& q)
{
    const auto fingers = m_hand.fingers();
    for (std::size_t f = 0; f < fingers.size(); ++f) {
        if (f < q.size() && q[f].size() == fingers[f].dofCount())
            m_q[f] = q[f];
        else
            m_q[f] = fingers[f].middle();
        update(int(f));
    }
}

void HandScene::setFingerConfiguration(int finger, const Eigen::VectorXd& q)
{
    const Finger& f = m_hand.fingers()[std::size_t(finger)];
    m_q[std::size_t(finger)] = q.size() == f.dofCount() ? q : f.middle();
    update(finger);
}

Pose HandScene::linkPose(std::string_view link) const
{
    for (const Node& node : m_nodes)
        if (node.link == link)
            return node.X_HL;
    return Pose::Identity();
}

void HandScene::update(int finger)
{
    const Finger& f = m_hand.fingers()[std::size_t(finger)];
    const Eigen::VectorXd& q = m_q[std::size_t(finger)];
    const std::vector<Pose> poses = linkPoses(f, q);
    for (Node& node : m_nodes) {
        if (node.finger != finger)
            continue;
        node.X_HL = node.chainIndex < 0 ? f.X_HB : poses[std::size_t(node.chainIndex)];
        setPose(node.transform, node.X_HL);
    }
    setPose(m_tipTransforms[std::size_t(finger)], tipLinkPose(f, q));

    SoSeparator* skeleton = m_skeletons[std::size_t(finger)];
    skeleton->removeAllChildren();
    if (!m_options.skeleton)
        return;
    // Joint origins base to tip, then the fingertip centre: the finger as a chain of segments.
    std::vector<Vec3> points;
    for (std::size_t k = 0; k < f.chain.size(); ++k)
        if (f.chain[k].type != JointType::Fixed)
            points.push_back(poses[k].translation());
    points.push_back(fingertipCenter(f, q));
    const double r = 0.006 * m_scale;
    const QColor colour(95, 100, 112);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        if ((points[i + 1] - points[i]).norm() > 1e-9)
            skeleton->addChild(makeCylinder(points[i], points[i + 1], r, colour));
        skeleton->addChild(makeSphere(points[i], r * 1.8, colour.darker(130)));
    }
}

} // namespace dexplan::ui

#include "widgets/scene/task_scene.h"

#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "widgets/scene/coin_nodes.h"
#include "widgets/viewer/coin_init.h"

#include <Inventor/draggers/SoDragPointDragger.h>
#include <Inventor/draggers/SoTranslate2Dragger.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoPickStyle.h>
#include <Inventor/nodes/SoScale.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSphere.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoTransform.h>
#include <Inventor/nodes/SoTranslation.h>

#include <QMetaObject>

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <map>

namespace dexplan::ui {
namespace {

const QColor kObjectColour(86, 140, 196);
const QColor kPathColour(214, 120, 30);
const QColor kForceColour(170, 40, 160);
const QColor kRegionColour(20, 150, 140);

SoSwitch* addSwitch(SoSeparator* parent, SoSeparator** layer)
{
    auto* sw = new SoSwitch;
    *layer = new SoSeparator;
    sw->addChild(*layer);
    sw->whichChild = SO_SWITCH_ALL;
    parent->addChild(sw);
    return sw;
}

void show(SoSwitch* sw, bool on)
{
    sw->whichChild = on ? SO_SWITCH_ALL : SO_SWITCH_NONE;
}

// Marker points are not pickable shapes of their own; a pick style keeps lines from stealing clicks.
SoPickStyle* unpickable()
{
    auto* style = new SoPickStyle;
    style->style = SoPickStyle::UNPICKABLE;
    return style;
}

} // namespace

TaskScene::TaskScene(QObject* parent) : QObject(parent)
{
    ensureCoin();
    m_root = new SoSeparator;
    m_root->ref();
    m_handSwitch = addSwitch(m_root, &m_handLayer);
    m_objectLayer = new SoSeparator;
    m_root->addChild(m_objectLayer);
    m_ghostSwitch = addSwitch(m_root, &m_ghostLayer);
    m_pathSwitch = addSwitch(m_root, &m_pathLayer);
    m_forceSwitch = addSwitch(m_root, &m_forceLayer);
    m_regionSwitch = addSwitch(m_root, &m_regionLayer);
    m_graspLayer = new SoSeparator;
    m_root->addChild(m_graspLayer);
    m_conesSwitch = addSwitch(m_root, &m_conesLayer);
    m_markersSwitch = addSwitch(m_root, &m_markersLayer);
    m_workspaceSwitch = addSwitch(m_root, &m_workspaceLayer);
    // Kept across rebuilds of the object layer, so held by a reference of their own.
    m_objectTransform = new SoTransform;
    m_objectTransform->ref();
    m_shellSwitch = new SoSwitch;
    m_shellSwitch->ref();
    applyVisibility();
}

TaskScene::~TaskScene()
{
    m_hand.reset();
    m_root->unref();
    m_objectTransform->unref();
    m_shellSwitch->unref();
}

double TaskScene::scale() const
{
    double s = m_hand ? m_hand->scale() : 0.0;
    if (m_object)
        s = std::max(s, m_object->bounds().diagonal().norm());
    return s > 0 ? s : 0.1;
}

double TaskScene::markerRadius() const
{
    double s = 0.012 * scale();
    if (m_object)
        s = std::min(s, 0.08 * m_object->bounds().diagonal().norm());
    return std::max(s, 1e-4);
}

void TaskScene::setModels(std::shared_ptr<const HandModel> hand, std::shared_ptr<const ObjectModel> object,
                          const HandSceneOptions& handOptions)
{
    m_candidate.reset();
    m_handLayer->removeAllChildren();
    m_hand.reset();
    m_handModel = std::move(hand);
    m_handOptions = handOptions;
    if (m_handModel) {
        m_hand = std::make_unique<HandScene>(*m_handModel, handOptions);
        m_handLayer->addChild(m_hand->root());
    }
    m_object = std::move(object);
    updateForceScale(true);
    rebuildObject();
    rebuildPath();
    rebuildForce();
    rebuildRegion();
    rebuildGrasp();
    rebuildWorkspace();
}

void TaskScene::setTask(const Task& task)
{
    m_task = task;
    if (m_selectedGrasp >= int(m_task.grasps.size()))
        m_selectedGrasp = m_task.grasps.empty() ? -1 : int(m_task.grasps.size()) - 1;
    updateForceScale(false);
    rebuildObject();
    rebuildPath();
    rebuildForce();
    rebuildRegion();
    rebuildGrasp();
}

void TaskScene::setObjectPose(const Pose& X_HO)
{
    m_X_HO = X_HO;
    rebuildObject();
    rebuildPath();
    rebuildForce();
    rebuildGrasp();
}

void TaskScene::setSelectedGrasp(int grasp)
{
    m_selectedGrasp = grasp;
    rebuildGrasp();
}

void TaskScene::setHandConfiguration(const std::vector<Eigen::VectorXd>& q)
{
    if (m_hand)
        m_hand->setConfiguration(q);
}

void TaskScene::showCandidate(const CandidateResult* candidate, int via)
{
    if (candidate)
        m_candidate = *candidate;
    else
        m_candidate.reset();
    m_candidateVia = via;
    if (m_candidate && !m_candidate->via.empty()) {
        const int t = std::clamp(via, 0, int(m_candidate->via.size()) - 1);
        const ViaPointResult& point = m_candidate->via[std::size_t(t)];
        m_objectTransform->translation.setValue(toSb(point.X_HO.translation()));
        m_objectTransform->rotation.setValue(toSbRotation(point.X_HO.linear()));
        if (m_hand && m_handModel) {
            std::vector<Eigen::VectorXd> q(m_handModel->fingers().size());
            for (std::size_t k = 0; k < m_candidate->contacts.size() && k < point.fingers.size(); ++k) {
                const int f = m_candidate->contacts[k].finger;
                if (f >= 0 && std::size_t(f) < q.size())
                    q[std::size_t(f)] = point.fingers[k].q;
            }
            m_hand->setConfiguration(q);
        }
    } else {
        setPose(m_objectTransform, m_X_HO);
    }
    rebuildGrasp();
}

void TaskScene::setLayers(const SceneLayers& layers)
{
    const bool rebuild = layers.seeThrough != m_layers.seeThrough;
    m_layers = layers;
    if (rebuild)
        rebuildObject();
    applyVisibility();
}

void TaskScene::setObjectPickable(bool pickable)
{
    if (pickable == m_objectPickable)
        return;
    m_objectPickable = pickable;
    rebuildObject();
}

void TaskScene::setEditable(bool editable)
{
    if (editable == m_editable)
        return;
    m_editable = editable;
    rebuildPath();
    rebuildForce();
}

void TaskScene::applyVisibility()
{
    show(m_shellSwitch, m_layers.pointShell);
    show(m_ghostSwitch, m_layers.ghosts);
    show(m_pathSwitch, m_layers.path);
    show(m_forceSwitch, m_layers.force);
    show(m_regionSwitch, m_layers.region);
    show(m_conesSwitch, m_layers.frictionCones);
    show(m_markersSwitch, m_layers.markers);
    show(m_workspaceSwitch, m_layers.workspace);
}

void TaskScene::updateForceScale(bool reset)
{
    if (!reset && m_forceScale > 0)
        return;
    const double mass = m_object ? m_object->mass() : 0.0;
    double reference = m_task.externalForce(mass).norm();
    if (reference <= 1e-12)
        reference = std::max(mass * m_task.gravity, 1e-12);
    const double length = 0.3 * (m_object ? m_object->bounds().diagonal().norm() * 1.5 : scale());
    m_forceScale = length / reference;
}

void TaskScene::rebuildObject()
{
    m_objectLayer->removeAllChildren();
    m_ghostLayer->removeAllChildren();
    if (!m_object)
        return;
    const Pose X = m_candidate && !m_candidate->via.empty()
        ? m_candidate->via[std::size_t(std::clamp(m_candidateVia, 0, int(m_candidate->via.size()) - 1))].X_HO
        : m_X_HO;
    setPose(m_objectTransform, X);
    m_objectLayer->addChild(m_objectTransform);
    // A planar task lives in the plane z = 0, inside the thin object: draw it see-through.
    QColor colour = kObjectColour;
    if (m_task.planar() || m_layers.seeThrough)
        colour.setAlphaF(0.55f);
    SoSeparator* surface = makeMesh(m_object->surface(), colour);
    setTag(surface, "object");
    if (!m_objectPickable)
        surface->insertChild(unpickable(), 0);
    m_objectLayer->addChild(surface);

    // The point shell with its inward normals as short lines.
    m_shellSwitch->removeAllChildren();
    auto* shell = new SoSeparator;
    shell->addChild(unpickable());
    const PointShell& points = m_object->shell();
    const double normalLength = std::max(points.spacing, 0.02 * m_object->bounds().diagonal().norm());
    std::vector<Vec3> tips;
    tips.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        tips.push_back(points.points[i] + points.normals[i] * normalLength);
    shell->addChild(makePoints(points.points, {QColor(30, 30, 30)}, 3.0f));
    shell->addChild(makeSegments(points.points, tips, QColor(60, 60, 200), 1.0f));
    m_shellSwitch->addChild(shell);
    m_objectLayer->addChild(m_shellSwitch);
    applyVisibility();

    // Ghosts at the waypoints.
    for (std::size_t i = 0; i < m_task.waypoints.size(); ++i) {
        const Pose Xw = applyMotion(m_X_HO, m_task.waypoints[i]);
        auto* ghost = new SoSeparator;
        ghost->addChild(unpickable());
        ghost->addChild(makeTransform(Xw));
        QColor ghostColour = kObjectColour.lighter(130);
        ghostColour.setAlphaF(i + 1 == m_task.waypoints.size() ? 0.3f : 0.15f);
        ghost->addChild(makeMesh(m_object->surface(), ghostColour));
        m_ghostLayer->addChild(ghost);
    }
}

void TaskScene::rebuildPath()
{
    m_pathLayer->removeAllChildren();
    m_pathCoordinates = nullptr;
    std::erase_if(m_drags, [](const auto& d) { return d->index >= 0; });
    const Vec3 start = m_X_HO.translation();
    std::vector<Vec3> corners{start};
    for (const Motion& w : m_task.waypoints)
        corners.push_back(start + w.dp);
    const double r = markerRadius();

    SoSeparator* line = makePolyline(corners, kPathColour, 2.0f);
    line->insertChild(unpickable(), 0);
    // Keep the line's coordinates to follow a dragged waypoint without rebuilding.
    for (int i = 0; i < line->getNumChildren(); ++i)
        if (line->getChild(i)->isOfType(SoCoordinate3::getClassTypeId()))
            m_pathCoordinates = static_cast<SoCoordinate3*>(line->getChild(i));
    m_pathLayer->addChild(line);

    if (!m_task.waypoints.empty() && m_task.viaPoints >= 2) {
        const double rotationScale = m_object ? std::max(m_object->maxRadius(), 1e-6) : 1.0;
        const auto via = interpolateMotion(m_task.waypoints, m_task.viaPoints, rotationScale);
        for (std::size_t t = 0; t < via.size(); ++t) {
            SoSeparator* sphere = makeSphere(start + via[t].dp, r * 0.45, kPathColour.lighter(120));
            setTag(sphere, "via_" + std::to_string(t));
            m_pathLayer->addChild(sphere);
        }
    }
    SoSeparator* origin = makeSphere(start, r * 0.8, kPathColour.darker(130));
    setTag(origin, "start");
    m_pathLayer->addChild(origin);
    for (std::size_t i = 0; i < m_task.waypoints.size(); ++i) {
        const Vec3 p = start + m_task.waypoints[i].dp;
        if (m_editable)
            m_pathLayer->addChild(makeDragHandle(p, r, kPathColour, int(i)));
        else {
            SoSeparator* sphere = makeSphere(p, r, kPathColour);
            setTag(sphere, "waypoint_" + std::to_string(i));
            m_pathLayer->addChild(sphere);
        }
    }
}

SoSeparator* TaskScene::makeDragHandle(const Vec3& position, double radius, const QColor& colour, int index)
{
    auto* root = new SoSeparator;
    setTag(root, index >= 0 ? "waypoint_" + std::to_string(index) : std::string("force"));
    // Coin's point dragger is drawn about 2 units across: in space it is sized to be grabbed
    // easily next to the object; the planar handle is the sphere itself.
    double scale = radius;
    if (!m_task.planar())
        scale = std::max(4.0 * radius, m_object ? 0.08 * m_object->bounds().diagonal().norm() : 0.0);
    auto context = std::make_unique<DragContext>();
    context->scene = this;
    context->index = index;
    context->scale = scale;
    auto* scaleNode = new SoScale;
    scaleNode->scaleFactor.setValue(float(scale), float(scale), float(scale));
    root->addChild(scaleNode);
    const SbVec3f local = toSb(position / scale);
    auto makeBall = [&](const QColor& c) {
        auto* ball = new SoSeparator;
        ball->addChild(makeMaterial(c, 0.6f));
        ball->addChild(new SoSphere);
        return ball;
    };
    if (m_task.planar()) {
        // In the plane the handle is a sphere that moves in x–y.
        auto* dragger = new SoTranslate2Dragger;
        dragger->setPart("translator", makeBall(colour));
        dragger->setPart("translatorActive", makeBall(colour.lighter(140)));
        dragger->setPart("feedback", new SoSeparator);
        dragger->setPart("feedbackActive", new SoSeparator);
        dragger->setPart("xAxisFeedback", new SoSeparator);
        dragger->setPart("yAxisFeedback", new SoSeparator);
        dragger->translation.setValue(local);
        context->dragger = dragger;
        root->addChild(dragger);
    } else {
        // In space: Coin's point dragger (drag in a plane, Ctrl switches to the line across it).
        auto* dragger = new SoDragPointDragger;
        dragger->translation.setValue(local);
        context->dragger = dragger;
        root->addChild(dragger);
        auto* ball = new SoSeparator;
        auto* follow = new SoTranslation;
        follow->translation.connectFrom(&dragger->translation);
        ball->addChild(follow);
        auto* small = new SoScale;
        const float size = float(radius / scale);
        small->scaleFactor.setValue(size, size, size);
        ball->addChild(small);
        ball->addChild(makeBall(colour));
        root->addChild(ball);
    }
    context->dragger->addStartCallback(&TaskScene::dragStart, context.get());
    context->dragger->addMotionCallback(&TaskScene::dragMotion, context.get());
    context->dragger->addFinishCallback(&TaskScene::dragFinish, context.get());
    m_drags.push_back(std::move(context));
    return root;
}

Vec3 TaskScene::draggerPosition(const DragContext& context) const
{
    SbVec3f t(0, 0, 0);
    if (auto* d2 = dynamic_cast<SoTranslate2Dragger*>(context.dragger))
        t = d2->translation.getValue();
    else if (auto* dp = dynamic_cast<SoDragPointDragger*>(context.dragger))
        t = dp->translation.getValue();
    return fromSb(t) * context.scale;
}

void TaskScene::dragStart(void* data, SoDragger*)
{
    auto* context = static_cast<DragContext*>(data);
    context->startPosition = context->scene->draggerPosition(*context);
}

void TaskScene::dragMotion(void* data, SoDragger*)
{
    auto* context = static_cast<DragContext*>(data);
    TaskScene* self = context->scene;
    const Vec3 p = self->draggerPosition(*context);
    if (context->index >= 0) {
        if (self->m_pathCoordinates)
            self->m_pathCoordinates->point.set1Value(context->index + 1, toSb(p));
        emit self->waypointDragging(context->index, p - self->m_X_HO.translation());
    } else if (self->m_forceArrow) {
        // Redraw the arrow to follow its tip.
        self->m_forceArrow->removeAllChildren();
        const Vec3 cm = self->m_X_HO.translation();
        self->m_forceArrow->addChild(makeArrow(cm, p - cm, self->markerRadius() * 0.35, kForceColour));
    }
}

void TaskScene::dragFinish(void* data, SoDragger*)
{
    auto* context = static_cast<DragContext*>(data);
    TaskScene* self = context->scene;
    const Vec3 p = self->draggerPosition(*context);
    // A click without a move is no edit (and must not round the value through the dragger's floats).
    if (p == context->startPosition)
        return;
    const int index = context->index;
    const Vec3 start = self->m_X_HO.translation();
    const double forceScale = self->m_forceScale;
    // Listeners rebuild the scene, which deletes this dragger: not from inside its own callback.
    QMetaObject::invokeMethod(self, [self, index, p, start, forceScale] {
        if (index >= 0)
            emit self->waypointMoved(index, p - start);
        else
            emit self->forceMoved((p - start) / forceScale);
    }, Qt::QueuedConnection);
}

void TaskScene::rebuildForce()
{
    m_forceLayer->removeAllChildren();
    m_forceArrow = nullptr;
    std::erase_if(m_drags, [](const auto& d) { return d->index < 0; });
    const double mass = m_object ? m_object->mass() : 0.0;
    const Vec3 force = m_task.externalForce(mass);
    const Vec3 cm = m_X_HO.translation();
    const Vec3 tip = cm + force * m_forceScale;
    m_forceArrow = new SoSeparator;
    m_forceArrow->addChild(makeArrow(cm, tip - cm, markerRadius() * 0.35, kForceColour));
    auto* arrow = new SoSeparator;
    setTag(arrow, "force");
    arrow->addChild(m_forceArrow);
    m_forceLayer->addChild(arrow);
    if (m_editable)
        m_forceLayer->addChild(makeDragHandle(tip, markerRadius() * 0.8, kForceColour, -1));
}

void TaskScene::rebuildRegion()
{
    m_regionLayer->removeAllChildren();
    const double r = markerRadius();
    if (m_task.problem == 1) {
        for (std::size_t i = 0; i < m_task.startPoses.size(); ++i) {
            auto* pose = new SoSeparator;
            setTag(pose, "start_" + std::to_string(i));
            pose->addChild(makeTriad(m_task.startPoses[i], 3.0 * r));
            pose->addChild(makeSphere(m_task.startPoses[i].translation(), r * 0.5, kRegionColour));
            m_regionLayer->addChild(pose);
        }
        return;
    }
    if (m_task.region.automatic)
        return;
    const StartRegion& region = m_task.region;
    auto* box = new SoSeparator;
    box->addChild(unpickable());
    box->addChild(makeBox(region.min, region.max, kRegionColour, 1.5f));
    // The position grid as points.
    std::vector<Vec3> grid;
    const std::size_t nx = gridCount(region.min.x(), region.max.x(), region.step.x());
    const std::size_t ny = gridCount(region.min.y(), region.max.y(), region.step.y());
    const std::size_t nz = gridCount(region.min.z(), region.max.z(), region.step.z());
    if (nx * ny * nz <= 200'000) {
        for (std::size_t k = 0; k < nz; ++k)
            for (std::size_t j = 0; j < ny; ++j)
                for (std::size_t i = 0; i < nx; ++i)
                    grid.emplace_back(region.min.x() + double(i) * region.step.x(),
                                      region.min.y() + double(j) * region.step.y(),
                                      region.min.z() + double(k) * region.step.z());
        box->addChild(makePoints(grid, {kRegionColour.darker(120)}, 2.0f));
    }
    m_regionLayer->addChild(box);
}

void TaskScene::rebuildGrasp()
{
    m_graspLayer->removeAllChildren();
    m_conesLayer->removeAllChildren();
    if (!m_object)
        return;
    struct Drawn {
        Vec3 p_H, n_H;
        int finger;
        std::optional<Vec3> force_H;
    };
    std::vector<Drawn> contacts;
    Pose X = m_X_HO;
    if (m_candidate) {
        const int t = m_candidate->via.empty() ? -1 : std::clamp(m_candidateVia, 0, int(m_candidate->via.size()) - 1);
        if (t >= 0)
            X = m_candidate->via[std::size_t(t)].X_HO;
        for (std::size_t k = 0; k < m_candidate->contacts.size(); ++k) {
            const GraspContact& c = m_candidate->contacts[k];
            Drawn d{X * c.p_O, X.linear() * c.n_O, c.finger, std::nullopt};
            if (t >= 0 && k < m_candidate->via[std::size_t(t)].fingers.size())
                d.force_H = m_candidate->via[std::size_t(t)].fingers[k].force_H;
            contacts.push_back(d);
        }
    } else if (m_selectedGrasp >= 0 && m_selectedGrasp < int(m_task.grasps.size())) {
        const PointShell& shell = m_object->shell();
        for (const CandidateContact& c : m_task.grasps[std::size_t(m_selectedGrasp)].contacts) {
            Vec3 n = c.normal.value_or(Vec3::Zero());
            if (!c.normal && !shell.empty()) {
                // As the planner does: the normal of the nearest shell point.
                std::size_t best = 0;
                double bestDistance = std::numeric_limits<double>::max();
                for (std::size_t i = 0; i < shell.size(); ++i) {
                    const double d = (shell.points[i] - c.point).squaredNorm();
                    if (d < bestDistance) {
                        bestDistance = d;
                        best = i;
                    }
                }
                n = shell.normals[best];
            }
            const int finger = m_handModel ? m_handModel->fingerIndex(c.finger) : -1;
            contacts.push_back({X * c.point, X.linear() * n, finger, std::nullopt});
        }
    }
    const double r = markerRadius();
    const double coneHeight = 0.12 * std::max(m_object->bounds().diagonal().norm(), 1e-6);
    const double halfAngle = std::atan(std::max(m_task.mu, 0.0));
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        const Drawn& d = contacts[k];
        const QColor colour = fingerColour(std::max(d.finger, 0));
        SoSeparator* point = makeSphere(d.p_H, r * 0.55, colour);
        setTag(point, "contact_" + std::to_string(k));
        m_graspLayer->addChild(point);
        if (d.force_H && d.force_H->norm() > 0) {
            auto* arrow = new SoSeparator;
            arrow->addChild(unpickable());
            // The force the finger applies, drawn ending at the contact so it pushes into the object.
            const Vec3 v = *d.force_H * m_forceScale;
            arrow->addChild(makeArrow(d.p_H - v, v, r * 0.25, colour.darker(140)));
            m_graspLayer->addChild(arrow);
        }
        if (d.n_H.norm() > 0) {
            QColor translucent = colour;
            translucent.setAlphaF(0.35f);
            auto* cone = new SoSeparator;
            cone->addChild(unpickable());
            // Outside the object, apex at the contact, opening against the inward normal.
            cone->addChild(makeCone(d.p_H, d.n_H.normalized(), halfAngle, coneHeight, translucent));
            m_conesLayer->addChild(cone);
        }
    }
}

void TaskScene::setResultMarkers(const PlanResult* result)
{
    m_markersLayer->removeAllChildren();
    m_markerPoses.clear();
    if (!result || result->poses.empty())
        return;
    // One marker per distinct position: the pose with the lowest penalty there.
    std::map<std::array<int, 3>, int> best;
    for (std::size_t i = 0; i < result->poses.size(); ++i) {
        const StartPoseResult& pose = result->poses[i];
        const auto key = result->problem == 1 ? std::array<int, 3>{int(i), 0, 0} : pose.gridIndex;
        auto [it, inserted] = best.try_emplace(key, int(i));
        if (!inserted && pose.bestPenalty < result->poses[std::size_t(it->second)].bestPenalty)
            it->second = int(i);
    }
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const auto& [key, index] : best) {
        const double p = result->poses[std::size_t(index)].bestPenalty;
        if (std::isfinite(p)) {
            lo = std::min(lo, p);
            hi = std::max(hi, p);
        }
    }
    std::vector<Vec3> points;
    std::vector<QColor> colours;
    for (const auto& [key, index] : best) {
        const StartPoseResult& pose = result->poses[std::size_t(index)];
        points.push_back(pose.X_HO.translation());
        colours.push_back(std::isfinite(pose.bestPenalty) ? penaltyColour(pose.bestPenalty, lo, hi)
                                                          : QColor(150, 150, 150));
        m_markerPoses.push_back(index);
    }
    SoSeparator* markers = makePoints(points, colours, 6.0f);
    setTag(markers, "marker");
    m_markersLayer->addChild(markers);
}

int TaskScene::markerPose(int markerIndex) const
{
    return markerIndex >= 0 && markerIndex < int(m_markerPoses.size()) ? m_markerPoses[std::size_t(markerIndex)] : -1;
}

void TaskScene::setWorkspace(const std::vector<std::vector<Vec3>>& pointsPerFinger)
{
    m_workspace = pointsPerFinger;
    rebuildWorkspace();
}

void TaskScene::rebuildWorkspace()
{
    m_workspaceLayer->removeAllChildren();
    m_workspaceLayer->addChild(unpickable());
    for (std::size_t f = 0; f < m_workspace.size(); ++f) {
        QColor colour = fingerColour(int(f));
        m_workspaceLayer->addChild(makePoints(m_workspace[f], {colour}, 2.0f));
    }
}

} // namespace dexplan::ui

#pragma once

#include "core/geometry/pose.h"
#include "core/model/task.h"
#include "core/planning/plan_result.h"
#include "widgets/scene/hand_scene.h"

#include <QObject>

#include <memory>
#include <optional>
#include <vector>

class SoSeparator;
class SoSwitch;
class SoCoordinate3;
class SoTransform;
class SoDragger;

namespace dexplan {
class HandModel;
class ObjectModel;
}

namespace dexplan::ui {

/// Which optional layers a task scene shows.
struct SceneLayers {
    bool pointShell = false;      ///< the object's point shell with its inward normals
    bool frictionCones = true;    ///< friction cones at the contacts
    bool workspace = false;       ///< each finger's reachable fingertip centres
    bool ghosts = true;           ///< the object, translucent, at each waypoint
    bool path = true;             ///< the motion path with via points and waypoints
    bool force = true;            ///< the external force at the CM
    bool region = true;           ///< start region box (Problems 2, 3) or the given start poses (Problem 1)
    bool markers = true;          ///< result start poses coloured by their best penalty
    bool seeThrough = false;      ///< the object translucent (always so in planar tasks)
};

/// The 3-D scene of a task: the hand at a configuration, the object at a pose, the motion path
/// with via points and draggable waypoints, the external force as a draggable arrow at the CM,
/// grasp contacts with friction cones, the start region, workspace points and result markers.
/// Everything is in H, metres. Tags for picking: "object", "waypoint_<i>", "via_<i>", "force",
/// "contact_<i>", "start_<i>" (given start poses), "marker" (result poses; see markerAt()),
/// "tip_<finger>", "link_<link>".
class TaskScene : public QObject {
    Q_OBJECT
public:
    explicit TaskScene(QObject* parent = nullptr);
    ~TaskScene() override;

    SoSeparator* root() const { return m_root; }

    /// The hand and object drawn (either may be null); the scene keeps them alive while shown.
    void setModels(std::shared_ptr<const HandModel> hand, std::shared_ptr<const ObjectModel> object,
                   const HandSceneOptions& handOptions = {});

    /// The task whose motion, load, region and grasps are drawn (copied).
    void setTask(const Task& task);
    const Task& task() const { return m_task; }

    /// The object pose the design is drawn at (the motion starts there).
    void setObjectPose(const Pose& X_HO);
    const Pose& objectPose() const { return m_X_HO; }

    /// The given grasp whose contacts are drawn in the design view, -1 for none.
    void setSelectedGrasp(int grasp);

    /// Hand configuration per finger (see HandScene::setConfiguration).
    void setHandConfiguration(const std::vector<Eigen::VectorXd>& q);

    /// Shows one via point of an evaluated candidate: object pose, hand configuration, contacts,
    /// contact forces and friction cones; nullptr returns to the design view.
    void showCandidate(const CandidateResult* candidate, int via);

    /// Result markers: one per distinct start position, coloured by the best penalty over its
    /// orientations (grey where none is valid); nullptr removes them.
    void setResultMarkers(const PlanResult* result);

    /// The result pose index of a marker point (the pick detail index), -1 if none.
    int markerPose(int markerIndex) const;

    /// Fingertip-centre samples per finger (H), drawn when the workspace layer is on.
    void setWorkspace(const std::vector<std::vector<Vec3>>& pointsPerFinger);

    void setLayers(const SceneLayers& layers);
    const SceneLayers& layers() const { return m_layers; }

    /// Whether clicks can hit the object; a see-through object lets clicks reach what is inside it.
    void setObjectPickable(bool pickable);

    /// Whether waypoints and the force arrow can be dragged.
    void setEditable(bool editable);

    /// Length scale of the scene (m): the larger of the hand's reach and the object's size.
    double scale() const;

    /// Metres of arrow per newton for the external and contact forces.
    double forceScale() const { return m_forceScale; }

    /// The current hand scene (null without a hand).
    const HandScene* handScene() const { return m_hand.get(); }

signals:
    /// A waypoint is being dragged; dp relative to the start, m, in H.
    void waypointDragging(int index, dexplan::Vec3 dp);
    /// A waypoint was dropped at dp (emitted from the event loop, after the drag).
    void waypointMoved(int index, dexplan::Vec3 dp);
    /// The force arrow was dropped: the new total external force at the CM, N, in H.
    void forceMoved(dexplan::Vec3 force);

private:
    struct DragContext {
        TaskScene* scene = nullptr;
        int index = -1;     // waypoint index, -1 for the force
        double scale = 1.0; // world units per dragger unit
        SoDragger* dragger = nullptr;
        Vec3 startPosition = Vec3::Zero(); // where the drag began, m
    };

    void rebuildObject();
    void rebuildPath();
    void rebuildForce();
    void rebuildRegion();
    void rebuildGrasp();
    void rebuildMarkers();
    void rebuildWorkspace();
    void applyVisibility();
    void updateForceScale(bool reset);
    SoSeparator* makeDragHandle(const Vec3& position, double radius, const QColor& colour, int index);
    Vec3 draggerPosition(const DragContext& context) const;
    static void dragStart(void* data, SoDragger* dragger);
    static void dragMotion(void* data, SoDragger* dragger);
    static void dragFinish(void* data, SoDragger* dragger);
    double markerRadius() const;

    SoSeparator* m_root = nullptr;
    SoSwitch* m_handSwitch = nullptr;
    SoSeparator* m_handLayer = nullptr;
    SoSeparator* m_objectLayer = nullptr;
    SoTransform* m_objectTransform = nullptr;
    SoSwitch* m_shellSwitch = nullptr;
    SoSwitch* m_ghostSwitch = nullptr;
    SoSeparator* m_ghostLayer = nullptr;
    SoSwitch* m_pathSwitch = nullptr;
    SoSeparator* m_pathLayer = nullptr;
    SoCoordinate3* m_pathCoordinates = nullptr;
    SoSwitch* m_forceSwitch = nullptr;
    SoSeparator* m_forceLayer = nullptr;
    SoSeparator* m_forceArrow = nullptr;
    SoSwitch* m_regionSwitch = nullptr;
    SoSeparator* m_regionLayer = nullptr;
    SoSeparator* m_graspLayer = nullptr;
    SoSwitch* m_conesSwitch = nullptr;
    SoSeparator* m_conesLayer = nullptr;
    SoSwitch* m_markersSwitch = nullptr;
    SoSeparator* m_markersLayer = nullptr;
    SoSwitch* m_workspaceSwitch = nullptr;
    SoSeparator* m_workspaceLayer = nullptr;

    std::shared_ptr<const HandModel> m_handModel;
    std::shared_ptr<const ObjectModel> m_object;
    std::unique_ptr<HandScene> m_hand; // refers to *m_handModel: declared after it
    HandSceneOptions m_handOptions;
    Task m_task;
    Pose m_X_HO = Pose::Identity();
    int m_selectedGrasp = -1;
    std::optional<CandidateResult> m_candidate;
    int m_candidateVia = 0;
    std::vector<int> m_markerPoses;
    std::vector<std::vector<Vec3>> m_workspace;
    SceneLayers m_layers;
    bool m_editable = true;
    bool m_objectPickable = true;
    double m_forceScale = 0.0;
    std::vector<std::unique_ptr<DragContext>> m_drags;
};

} // namespace dexplan::ui

Q_DECLARE_METATYPE(dexplan::Vec3)

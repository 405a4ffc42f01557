#pragma once

// The undo commands of task design: one class per kind of edit. Each keeps the value it replaces,
// so undo restores the task exactly (Task's operator== holds). Commands that a control emits in
// quick succession (a spin box, a drag) merge with the previous one of the same kind and target.

#include "core/model/task.h"
#include "widgets/editors/task_document.h"

#include <QUndoCommand>

#include <functional>
#include <string>
#include <vector>

namespace dexplan::ui {

/// Ids for QUndoCommand::id() (merging).
enum class CommandId {
    ViaPoints = 1, Load, Friction, PenaltyParameters, StartRegion,
    PlannerSettings, TaskInfo, GraspEnumeration,
};

namespace detail {
template <class T>
bool sameValue(const T& a, const T& b)
{
    return a == b;
}
inline bool sameValue(const Pose& a, const Pose& b)
{
    return a.matrix() == b.matrix();
}
inline bool sameValue(const Motion& a, const Motion& b)
{
    return a.dp == b.dp && a.dR == b.dR;
}
} // namespace detail

/// Shared machinery: replaces one field (reached through an accessor) with a new value.
template <class T>
class TaskFieldCommand : public QUndoCommand {
public:
    using Field = std::function<T&(Task&)>;

    TaskFieldCommand(TaskDocument* document, TaskParts parts, Field field, T value, const QString& text,
                     int mergeId = -1, int mergeKey = 0)
        : QUndoCommand(text), m_document(document), m_parts(parts), m_field(std::move(field)),
          m_after(std::move(value)), m_mergeId(mergeId), m_mergeKey(mergeKey)
    {
        Task copy = document->task();
        m_before = m_field(copy);
    }

    void redo() override { apply(m_after); }
    void undo() override { apply(m_before); }
    int id() const override { return m_mergeId; }

    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* same = dynamic_cast<const TaskFieldCommand<T>*>(other);
        if (!same || same->m_mergeId != m_mergeId || same->m_mergeKey != m_mergeKey || m_mergeId < 0)
            return false;
        m_after = same->m_after;
        setObsolete(detail::sameValue(m_after, m_before));
        return true;
    }

    const T& before() const { return m_before; }
    const T& after() const { return m_after; }

private:
    void apply(const T& value)
    {
        m_document->modify(m_parts, [&](Task& task) { m_field(task) = value; });
    }

    TaskDocument* m_document;
    TaskParts m_parts;
    Field m_field;
    T m_before{};
    T m_after;
    int m_mergeId;
    int m_mergeKey;
};

/// Inserts a waypoint at index (0 … count).
class AddWaypointCommand : public QUndoCommand {
public:
    AddWaypointCommand(TaskDocument* document, int index, const Motion& waypoint);
    void redo() override;
    void undo() override;

private:
    TaskDocument* m_document;
    int m_index;
    Motion m_waypoint;
};

/// Removes the waypoint at index.
class RemoveWaypointCommand : public QUndoCommand {
public:
    RemoveWaypointCommand(TaskDocument* document, int index);
    void redo() override;
    void undo() override;

private:
    TaskDocument* m_document;
    int m_index;
    Motion m_waypoint;
};

/// Moves or turns one waypoint (Δp in H, ΔR about the object's axes).
class SetWaypointCommand : public TaskFieldCommand<Motion> {
public:
    SetWaypointCommand(TaskDocument* document, int index, const Motion& waypoint);
};

/// The number of via points n_t (>= 2).
class SetViaPointsCommand : public TaskFieldCommand<int> {
public:
    SetViaPointsCommand(TaskDocument* document, int viaPoints);
};

/// The external load at the CM: force (N), torque (N·m) in H, and whether the weight is added.
struct Load {
    Vec3 force = Vec3::Zero();
    Vec3 torque = Vec3::Zero();
    bool addWeight = false;
    bool operator==(const Load&) const = default;
};
Load loadOf(const Task& task);

class SetLoadCommand : public QUndoCommand {
public:
    SetLoadCommand(TaskDocument* document, const Load& load);
    void redo() override;
    void undo() override;
    int id() const override { return int(CommandId::Load); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const Load& load);
    TaskDocument* m_document;
    Load m_before, m_after;
};

/// The problem kind, 1, 2 or 3.
class SetProblemCommand : public TaskFieldCommand<int> {
public:
    SetProblemCommand(TaskDocument* document, int problem);
};

/// The used fingers, by name, in order.
class SetFingersCommand : public TaskFieldCommand<std::vector<std::string>> {
public:
    SetFingersCommand(TaskDocument* document, const std::vector<std::string>& fingers);
};

/// Friction: μ and the cone edge count s.
struct Friction {
    double mu = 0.5;
    int coneEdges = 8;
    bool operator==(const Friction&) const = default;
};
class SetFrictionCommand : public QUndoCommand {
public:
    SetFrictionCommand(TaskDocument* document, const Friction& friction);
    void redo() override;
    void undo() override;
    int id() const override { return int(CommandId::Friction); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const Friction& friction);
    TaskDocument* m_document;
    Friction m_before, m_after;
};

/// How contact forces are found.
class SetForceModelCommand : public TaskFieldCommand<ForceModel> {
public:
    SetForceModelCommand(TaskDocument* document, ForceModel model);
};

/// The penalty shape parameters λ_q and λ_a, and the optional torque scale ρ (m).
struct PenaltyParameters {
    double lambdaQ = 10.0, lambdaA = 10.0;
    std::optional<double> torqueScale;
    bool operator==(const PenaltyParameters&) const = default;
};
class SetPenaltyParametersCommand : public QUndoCommand {
public:
    SetPenaltyParametersCommand(TaskDocument* document, const PenaltyParameters& parameters);
    void redo() override;
    void undo() override;
    int id() const override { return int(CommandId::PenaltyParameters); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const PenaltyParameters& parameters);
    TaskDocument* m_document;
    PenaltyParameters m_before, m_after;
};

/// Planner settings: map resolution (m), top K, collision tolerance (m).
struct PlannerSettings {
    double mapResolution = 0.002;
    int topK = 20;
    double collisionTolerance = 1e-4;
    bool operator==(const PlannerSettings&) const = default;
};
class SetPlannerSettingsCommand : public QUndoCommand {
public:
    SetPlannerSettingsCommand(TaskDocument* document, const PlannerSettings& settings);
    void redo() override;
    void undo() override;
    int id() const override { return int(CommandId::PlannerSettings); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const PlannerSettings& settings);
    TaskDocument* m_document;
    PlannerSettings m_before, m_after;
};

/// The start region of Problems 2 and 3 (box, steps, orientation ranges).
class SetStartRegionCommand : public TaskFieldCommand<StartRegion> {
public:
    SetStartRegionCommand(TaskDocument* document, const StartRegion& region);
};

/// Adds a given start pose (Problem 1) at the end.
class AddStartPoseCommand : public QUndoCommand {
public:
    AddStartPoseCommand(TaskDocument* document, const Pose& pose);
    void redo() override;
    void undo() override;

private:
    TaskDocument* m_document;
    Pose m_pose;
};

/// Removes a given start pose.
class RemoveStartPoseCommand : public QUndoCommand {
public:
    RemoveStartPoseCommand(TaskDocument* document, int index);
    void redo() override;
    void undo() override;

private:
    TaskDocument* m_document;
    int m_index;
    Pose m_pose;
};

/// Changes a given start pose (X_HO).
class SetStartPoseCommand : public TaskFieldCommand<Pose> {
public:
    SetStartPoseCommand(TaskDocument* document, int index, const Pose& pose);
};

/// Adds a candidate grasp at the end.
class AddGraspCommand : public QUndoCommand {
public:
    AddGraspCommand(TaskDocument* document, const CandidateGrasp& grasp);
    void redo() override;
    void undo() override;

private:
    TaskDocument* m_document;
    CandidateGrasp m_grasp;
};

/// Removes a candidate grasp.
class RemoveGraspCommand : public QUndoCommand {
public:
    RemoveGraspCommand(TaskDocument* document, int index);
    void redo() override;
    void undo() override;

private:
    TaskDocument* m_document;
    int m_index;
    CandidateGrasp m_grasp;
};

/// Replaces a whole candidate grasp (its name or contacts).
class SetGraspCommand : public TaskFieldCommand<CandidateGrasp> {
public:
    SetGraspCommand(TaskDocument* document, int index, const CandidateGrasp& grasp);
};

/// The grasp of `finger` in a candidate grasp is set to `contact` (added if the finger had none).
CandidateGrasp withContact(const CandidateGrasp& grasp, const CandidateContact& contact);

/// Enumerating grasps from the point shell, and its stride.
struct GraspEnumeration {
    bool enumerate = false;
    int stride = 1;
    bool operator==(const GraspEnumeration&) const = default;
};
class SetGraspEnumerationCommand : public QUndoCommand {
public:
    SetGraspEnumerationCommand(TaskDocument* document, const GraspEnumeration& enumeration);
    void redo() override;
    void undo() override;
    int id() const override { return int(CommandId::GraspEnumeration); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const GraspEnumeration& enumeration);
    TaskDocument* m_document;
    GraspEnumeration m_before, m_after;
};

/// The task's name and description.
struct TaskInfo {
    std::string name, description;
    bool operator==(const TaskInfo&) const = default;
};
class SetTaskInfoCommand : public QUndoCommand {
public:
    SetTaskInfoCommand(TaskDocument* document, const TaskInfo& info);
    void redo() override;
    void undo() override;
    int id() const override { return int(CommandId::TaskInfo); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const TaskInfo& info);
    TaskDocument* m_document;
    TaskInfo m_before, m_after;
};

/// The object (kind, mesh, sizes, mass, shell spacing): reloads the object.
class SetObjectCommand : public TaskFieldCommand<ObjectSpec> {
public:
    SetObjectCommand(TaskDocument* document, const ObjectSpec& object);
};

/// The hand: a profile file and the used fingers (which depend on the hand); reloads the hand.
struct HandChoice {
    std::filesystem::path profile;
    std::vector<std::string> fingers;
    bool planar = false;
    bool operator==(const HandChoice&) const = default;
};
/// A hand choice for a profile: loads it to learn its fingers, keeps the wanted fingers it has
/// (else takes its first two fingers in the plane, three in space) and its planarity.
Expected<HandChoice> handChoiceFor(const std::filesystem::path& profile, const std::vector<std::string>& wanted);

class SetHandCommand : public QUndoCommand {
public:
    SetHandCommand(TaskDocument* document, const HandChoice& hand);
    void redo() override;
    void undo() override;

private:
    void apply(const HandChoice& hand);
    TaskDocument* m_document;
    HandChoice m_before, m_after;
};

} // namespace dexplan::ui

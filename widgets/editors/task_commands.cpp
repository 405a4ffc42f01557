#include "widgets/editors/task_commands.h"

#include "core/model/hand_model.h"

#include <QCoreApplication>

#include <algorithm>

namespace dexplan::ui {
namespace {

// The translation context of the commands' texts (shown in the Edit menu and the history).
class TaskCommands {
    Q_DECLARE_TR_FUNCTIONS(dexplan::ui::TaskCommands)
};

// The index-th element of a vector field, for TaskFieldCommand accessors.
template <class T>
std::function<T&(Task&)> element(std::vector<T> Task::*member, int index)
{
    return [member, index](Task& task) -> T& { return (task.*member).at(std::size_t(index)); };
}

} // namespace

// --- waypoints ---------------------------------------------------------------------------------

AddWaypointCommand::AddWaypointCommand(TaskDocument* document, int index, const Motion& waypoint)
    : QUndoCommand(TaskCommands::tr("Add waypoint")), m_document(document), m_index(index), m_waypoint(waypoint)
{
}

void AddWaypointCommand::redo()
{
    m_document->modify(TaskPart::Motion, [this](Task& task) {
        const auto at = std::clamp(m_index, 0, int(task.waypoints.size()));
        task.waypoints.insert(task.waypoints.begin() + at, m_waypoint);
    });
}

void AddWaypointCommand::undo()
{
    m_document->modify(TaskPart::Motion, [this](Task& task) {
        const auto at = std::clamp(m_index, 0, int(task.waypoints.size()) - 1);
        task.waypoints.erase(task.waypoints.begin() + at);
    });
}

RemoveWaypointCommand::RemoveWaypointCommand(TaskDocument* document, int index)
    : QUndoCommand(TaskCommands::tr("Delete waypoint")), m_document(document), m_index(index),
      m_waypoint(document->task().waypoints.at(std::size_t(index)))
{
}

void RemoveWaypointCommand::redo()
{
    m_document->modify(TaskPart::Motion, [this](Task& task) { task.waypoints.erase(task.waypoints.begin() + m_index); });
}

void RemoveWaypointCommand::undo()
{
    m_document->modify(TaskPart::Motion,
                       [this](Task& task) { task.waypoints.insert(task.waypoints.begin() + m_index, m_waypoint); });
}

SetWaypointCommand::SetWaypointCommand(TaskDocument* document, int index, const Motion& waypoint)
    : TaskFieldCommand<Motion>(document, TaskPart::Motion, element(&Task::waypoints, index), waypoint,
                               TaskCommands::tr("Move waypoint"))
{
}

SetViaPointsCommand::SetViaPointsCommand(TaskDocument* document, int viaPoints)
    : TaskFieldCommand<int>(document, TaskPart::Motion, [](Task& t) -> int& { return t.viaPoints; },
                            std::max(2, viaPoints), TaskCommands::tr("Change via points"), int(CommandId::ViaPoints))
{
}

// --- load --------------------------------------------------------------------------------------

Load loadOf(const Task& task)
{
    return {task.forceExt, task.torqueExt, task.addWeight};
}

SetLoadCommand::SetLoadCommand(TaskDocument* document, const Load& load)
    : QUndoCommand(TaskCommands::tr("Change external load")), m_document(document), m_before(loadOf(document->task())), m_after(load)
{
}

void SetLoadCommand::redo()
{
    apply(m_after);
}

void SetLoadCommand::undo()
{
    apply(m_before);
}

bool SetLoadCommand::mergeWith(const QUndoCommand* other)
{
    const auto* same = dynamic_cast<const SetLoadCommand*>(other);
    if (!same)
        return false;
    m_after = same->m_after;
    setObsolete(m_after == m_before);
    return true;
}

void SetLoadCommand::apply(const Load& load)
{
    m_document->modify(TaskPart::Load, [&](Task& task) {
        task.forceExt = load.force;
        task.torqueExt = load.torque;
        task.addWeight = load.addWeight;
    });
}

// --- problem and parameters --------------------------------------------------------------------

SetProblemCommand::SetProblemCommand(TaskDocument* document, int problem)
    : TaskFieldCommand<int>(document, TaskPart::Problem, [](Task& t) -> int& { return t.problem; },
                            std::clamp(problem, 1, 3), TaskCommands::tr("Change problem"))
{
}

SetFingersCommand::SetFingersCommand(TaskDocument* document, const std::vector<std::string>& fingers)
    : TaskFieldCommand<std::vector<std::string>>(
          document, TaskPart::Fingers, [](Task& t) -> std::vector<std::string>& { return t.fingers; }, fingers,
          TaskCommands::tr("Change used fingers"))
{
}

SetFrictionCommand::SetFrictionCommand(TaskDocument* document, const Friction& friction)
    : QUndoCommand(TaskCommands::tr("Change friction")), m_document(document),
      m_before{document->task().mu, document->task().coneEdges}, m_after(friction)
{
}

void SetFrictionCommand::redo()
{
    apply(m_after);
}

void SetFrictionCommand::undo()
{
    apply(m_before);
}

bool SetFrictionCommand::mergeWith(const QUndoCommand* other)
{
    const auto* same = dynamic_cast<const SetFrictionCommand*>(other);
    if (!same)
        return false;
    m_after = same->m_after;
    setObsolete(m_after == m_before);
    return true;
}

void SetFrictionCommand::apply(const Friction& friction)
{
    m_document->modify(TaskPart::Parameters, [&](Task& task) {
        task.mu = friction.mu;
        task.coneEdges = friction.coneEdges;
    });
}

SetForceModelCommand::SetForceModelCommand(TaskDocument* document, ForceModel model)
    : TaskFieldCommand<ForceModel>(document, TaskPart::Parameters,
                                   [](Task& t) -> ForceModel& { return t.forceModel; }, model,
                                   TaskCommands::tr("Change force model"))
{
}

SetPenaltyParametersCommand::SetPenaltyParametersCommand(TaskDocument* document, const PenaltyParameters& parameters)
    : QUndoCommand(TaskCommands::tr("Change penalty parameters")), m_document(document),
      m_before{document->task().lambdaQ, document->task().lambdaA, document->task().torqueScale}, m_after(parameters)
{
}

void SetPenaltyParametersCommand::redo()
{
    apply(m_after);
}

void SetPenaltyParametersCommand::undo()
{
    apply(m_before);
}

bool SetPenaltyParametersCommand::mergeWith(const QUndoCommand* other)
{
    const auto* same = dynamic_cast<const SetPenaltyParametersCommand*>(other);
    if (!same)
        return false;
    m_after = same->m_after;
    setObsolete(m_after == m_before);
    return true;
}

void SetPenaltyParametersCommand::apply(const PenaltyParameters& parameters)
{
    m_document->modify(TaskPart::Parameters, [&](Task& task) {
        task.lambdaQ = parameters.lambdaQ;
        task.lambdaA = parameters.lambdaA;
        task.torqueScale = parameters.torqueScale;
    });
}

SetPlannerSettingsCommand::SetPlannerSettingsCommand(TaskDocument* document, const PlannerSettings& settings)
    : QUndoCommand(TaskCommands::tr("Change planner settings")), m_document(document),
      m_before{document->task().mapResolution, document->task().topK, document->task().collisionTolerance},
      m_after(settings)
{
}

void SetPlannerSettingsCommand::redo()
{
    apply(m_after);
}

void SetPlannerSettingsCommand::undo()
{
    apply(m_before);
}

bool SetPlannerSettingsCommand::mergeWith(const QUndoCommand* other)
{
    const auto* same = dynamic_cast<const SetPlannerSettingsCommand*>(other);
    if (!same)
        return false;
    m_after = same->m_after;
    setObsolete(m_after == m_before);
    return true;
}

void SetPlannerSettingsCommand::apply(const PlannerSettings& settings)
{
    m_document->modify(TaskPart::Parameters, [&](Task& task) {
        task.mapResolution = settings.mapResolution;
        task.topK = settings.topK;
        task.collisionTolerance = settings.collisionTolerance;
    });
}

// --- start poses -------------------------------------------------------------------------------

SetStartRegionCommand::SetStartRegionCommand(TaskDocument* document, const StartRegion& region)
    : TaskFieldCommand<StartRegion>(document, TaskPart::Region, [](Task& t) -> StartRegion& { return t.region; },
                                    region, TaskCommands::tr("Change start region"), int(CommandId::StartRegion))
{
}

AddStartPoseCommand::AddStartPoseCommand(TaskDocument* document, const Pose& pose)
    : QUndoCommand(TaskCommands::tr("Add start pose")), m_document(document), m_pose(pose)
{
}

void AddStartPoseCommand::redo()
{
    m_document->modify(TaskPart::StartPoses, [this](Task& task) { task.startPoses.push_back(m_pose); });
}

void AddStartPoseCommand::undo()
{
    m_document->modify(TaskPart::StartPoses, [](Task& task) { task.startPoses.pop_back(); });
}

RemoveStartPoseCommand::RemoveStartPoseCommand(TaskDocument* document, int index)
    : QUndoCommand(TaskCommands::tr("Delete start pose")), m_document(document), m_index(index),
      m_pose(document->task().startPoses.at(std::size_t(index)))
{
}

void RemoveStartPoseCommand::redo()
{
    m_document->modify(TaskPart::StartPoses,
                       [this](Task& task) { task.startPoses.erase(task.startPoses.begin() + m_index); });
}

void RemoveStartPoseCommand::undo()
{
    m_document->modify(TaskPart::StartPoses,
                       [this](Task& task) { task.startPoses.insert(task.startPoses.begin() + m_index, m_pose); });
}

SetStartPoseCommand::SetStartPoseCommand(TaskDocument* document, int index, const Pose& pose)
    : TaskFieldCommand<Pose>(document, TaskPart::StartPoses, element(&Task::startPoses, index), pose,
                             TaskCommands::tr("Change start pose"))
{
}

// --- grasps ------------------------------------------------------------------------------------

AddGraspCommand::AddGraspCommand(TaskDocument* document, const CandidateGrasp& grasp)
    : QUndoCommand(TaskCommands::tr("Add grasp")), m_document(document), m_grasp(grasp)
{
}

void AddGraspCommand::redo()
{
    m_document->modify(TaskPart::Grasps, [this](Task& task) { task.grasps.push_back(m_grasp); });
}

void AddGraspCommand::undo()
{
    m_document->modify(TaskPart::Grasps, [](Task& task) { task.grasps.pop_back(); });
}

RemoveGraspCommand::RemoveGraspCommand(TaskDocument* document, int index)
    : QUndoCommand(TaskCommands::tr("Delete grasp")), m_document(document), m_index(index),
      m_grasp(document->task().grasps.at(std::size_t(index)))
{
}

void RemoveGraspCommand::redo()
{
    m_document->modify(TaskPart::Grasps, [this](Task& task) { task.grasps.erase(task.grasps.begin() + m_index); });
}

void RemoveGraspCommand::undo()
{
    m_document->modify(TaskPart::Grasps,
                       [this](Task& task) { task.grasps.insert(task.grasps.begin() + m_index, m_grasp); });
}

SetGraspCommand::SetGraspCommand(TaskDocument* document, int index, const CandidateGrasp& grasp)
    : TaskFieldCommand<CandidateGrasp>(document, TaskPart::Grasps, element(&Task::grasps, index), grasp,
                                       TaskCommands::tr("Change grasp"))
{
}

CandidateGrasp withContact(const CandidateGrasp& grasp, const CandidateContact& contact)
{
    CandidateGrasp result = grasp;
    auto it = std::find_if(result.contacts.begin(), result.contacts.end(),
                           [&](const CandidateContact& c) { return c.finger == contact.finger; });
    if (it != result.contacts.end())
        *it = contact;
    else
        result.contacts.push_back(contact);
    return result;
}

SetGraspEnumerationCommand::SetGraspEnumerationCommand(TaskDocument* document, const GraspEnumeration& enumeration)
    : QUndoCommand(TaskCommands::tr("Change grasp enumeration")), m_document(document),
      m_before{document->task().enumerateGrasps, document->task().graspStride}, m_after(enumeration)
{
}

void SetGraspEnumerationCommand::redo()
{
    apply(m_after);
}

void SetGraspEnumerationCommand::undo()
{
    apply(m_before);
}

bool SetGraspEnumerationCommand::mergeWith(const QUndoCommand* other)
{
    const auto* same = dynamic_cast<const SetGraspEnumerationCommand*>(other);
    if (!same)
        return false;
    m_after = same->m_after;
    setObsolete(m_after == m_before);
    return true;
}

void SetGraspEnumerationCommand::apply(const GraspEnumeration& enumeration)
{
    m_document->modify(TaskPart::Grasps, [&](Task& task) {
        task.enumerateGrasps = enumeration.enumerate;
        task.graspStride = enumeration.stride;
    });
}

// --- task, object, hand ------------------------------------------------------------------------

SetTaskInfoCommand::SetTaskInfoCommand(TaskDocument* document, const TaskInfo& info)
    : QUndoCommand(TaskCommands::tr("Rename task")), m_document(document),
      m_before{document->task().name, document->task().description}, m_after(info)
{
}

void SetTaskInfoCommand::redo()
{
    apply(m_after);
}

void SetTaskInfoCommand::undo()
{
    apply(m_before);
}

bool SetTaskInfoCommand::mergeWith(const QUndoCommand* other)
{
    const auto* same = dynamic_cast<const SetTaskInfoCommand*>(other);
    if (!same)
        return false;
    m_after = same->m_after;
    setObsolete(m_after == m_before);
    return true;
}

void SetTaskInfoCommand::apply(const TaskInfo& info)
{
    m_document->modify(TaskPart::Info, [&](Task& task) {
        task.name = info.name;
        task.description = info.description;
    });
}

SetObjectCommand::SetObjectCommand(TaskDocument* document, const ObjectSpec& object)
    : TaskFieldCommand<ObjectSpec>(document, TaskPart::Object, [](Task& t) -> ObjectSpec& { return t.object; },
                                   object, TaskCommands::tr("Change object"))
{
}

Expected<HandChoice> handChoiceFor(const std::filesystem::path& profile, const std::vector<std::string>& wanted)
{
    auto hand = HandModel::load(profile);
    if (!hand)
        return std::unexpected(hand.error());
    HandChoice choice{profile, {}, hand->planar()};
    for (const std::string& name : wanted)
        if (hand->fingerIndex(name) >= 0)
            choice.fingers.push_back(name);
    if (choice.fingers.empty()) {
        const std::size_t count = std::min<std::size_t>(hand->fingers().size(), hand->planar() ? 2 : 3);
        for (std::size_t f = 0; f < count; ++f)
            choice.fingers.push_back(hand->fingers()[f].name);
    }
    return choice;
}

SetHandCommand::SetHandCommand(TaskDocument* document, const HandChoice& hand)
    : QUndoCommand(TaskCommands::tr("Change hand")), m_document(document),
      m_before{document->task().handProfile, document->task().fingers, document->task().declaredPlanar}, m_after(hand)
{
}

void SetHandCommand::redo()
{
    apply(m_after);
}

void SetHandCommand::undo()
{
    apply(m_before);
}

void SetHandCommand::apply(const HandChoice& hand)
{
    m_document->modify(TaskPart::Hand | TaskPart::Fingers, [&](Task& task) {
        task.handProfile = hand.profile;
        task.fingers = hand.fingers;
        task.declaredPlanar = hand.planar;
    });
}

} // namespace dexplan::ui

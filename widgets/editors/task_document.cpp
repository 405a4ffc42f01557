#include "widgets/editors/task_document.h"

#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"

#include <QCoreApplication>

#include <algorithm>

namespace dexplan::ui {
namespace {

QString errorText(const Error& error)
{
    return QString::fromStdString(error.toString());
}

} // namespace

TaskDocument::TaskDocument(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<dexplan::ui::TaskParts>();
}

TaskDocument::~TaskDocument() = default;

Task TaskDocument::defaultTask()
{
    Task task;
    task.name = "untitled";
    task.object.kind = ObjectKind::Box;
    task.object.size = Vec3(0.05, 0.05, 0.05);
    task.object.mass = 0.1;
    task.addWeight = true;
    task.viaPoints = 10;
    return task;
}

void TaskDocument::reset(const Task& task, const std::filesystem::path& file)
{
    m_undo.clear();
    m_task = task;
    m_file = file;
    reloadModels(TaskPart::All);
    m_undo.setClean();
    emit documentReset();
    emit changed(TaskPart::All);
    emit filePathChanged();
}

Expected<void> TaskDocument::open(const std::filesystem::path& file)
{
    auto task = readTask(file);
    if (!task)
        return std::unexpected(task.error());
    reset(*task, file);
    return {};
}

Expected<void> TaskDocument::save(const std::filesystem::path& file)
{
    if (auto written = writeTask(m_task, file); !written)
        return written;
    const bool renamed = file != m_file;
    m_file = file;
    m_undo.setClean();
    if (renamed)
        emit filePathChanged();
    return {};
}

void TaskDocument::modify(TaskParts parts, const std::function<void(Task&)>& edit)
{
    edit(m_task);
    reloadModels(parts);
    emit changed(parts);
}

void TaskDocument::reloadModels(TaskParts parts)
{
    bool reloaded = false;
    if (parts & TaskPart::Hand) {
        m_hand.reset();
        m_handError.clear();
        if (m_task.handProfile.empty()) {
            m_handError = tr("No hand profile is set.");
        } else {
            HandLoadOptions options;
            options.packagePaths = m_task.packagePaths;
            auto hand = HandModel::load(m_task.handProfile, options);
            if (hand)
                m_hand = std::make_shared<const HandModel>(std::move(*hand));
            else
                m_handError = errorText(hand.error());
        }
        reloaded = true;
    }
    if (parts & TaskPart::Object) {
        m_object.reset();
        m_objectError.clear();
        auto object = ObjectModel::create(m_task.object);
        if (object)
            m_object = std::make_shared<const ObjectModel>(std::move(*object));
        else
            m_objectError = errorText(object.error());
        reloaded = true;
    }
    if (reloaded) {
        QStringList errors;
        if (!m_handError.isEmpty())
            errors << m_handError;
        if (!m_objectError.isEmpty())
            errors << m_objectError;
        m_modelErrors = errors.join(QLatin1Char('\n'));
        emit modelsChanged();
    }
}

std::vector<int> TaskDocument::usedFingerIndices() const
{
    std::vector<int> indices;
    if (!m_hand)
        return indices;
    for (const std::string& name : m_task.fingers)
        if (const int f = m_hand->fingerIndex(name); f >= 0)
            indices.push_back(f);
    return indices;
}

Pose TaskDocument::designPose() const
{
    if (m_task.problem == 1 && !m_task.startPoses.empty())
        return m_task.startPoses.front();
    if (m_task.problem != 1 && !m_task.region.automatic) {
        Pose X = Pose::Identity();
        X.translation() = (m_task.region.min + m_task.region.max) / 2;
        X.linear() = rotationFromRpy(m_task.region.orientation);
        return X;
    }
    Pose X = Pose::Identity();
    if (m_hand && !m_hand->fingers().empty()) {
        // Between the fingertips at the middle of their joint ranges.
        Vec3 sum = Vec3::Zero();
        std::vector<int> fingers = usedFingerIndices();
        if (fingers.empty())
            for (int f = 0; f < int(m_hand->fingers().size()); ++f)
                fingers.push_back(f);
        for (const int f : fingers) {
            const Finger& finger = m_hand->fingers()[std::size_t(f)];
            sum += fingertipCenter(finger, finger.middle());
        }
        X.translation() = sum / double(fingers.size());
    }
    return X;
}

} // namespace dexplan::ui

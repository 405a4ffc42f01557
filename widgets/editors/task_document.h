#pragma once

#include "core/common/error.h"
#include "core/model/task.h"

#include <QFlags>
#include <QObject>
#include <QString>
#include <QUndoStack>

#include <filesystem>
#include <functional>
#include <memory>

namespace dexplan {
class HandModel;
class ObjectModel;
}

namespace dexplan::ui {

/// The parts of a task an edit touches, so views refresh only what changed.
enum class TaskPart : unsigned {
    Info = 1 << 0,        ///< name, description
    Hand = 1 << 1,        ///< hand profile and package paths (reloads the hand)
    Fingers = 1 << 2,     ///< the used fingers
    Object = 1 << 3,      ///< the object spec (reloads the object)
    Motion = 1 << 4,      ///< waypoints and via point count
    Load = 1 << 5,        ///< external force and torque, weight
    Parameters = 1 << 6,  ///< μ, cone edges, λ's, force model, torque scale, map resolution, top K, tolerance
    Problem = 1 << 7,     ///< the problem kind
    StartPoses = 1 << 8,  ///< Problem 1's given start poses
    Region = 1 << 9,      ///< the start region of Problems 2 and 3
    Grasps = 1 << 10,     ///< given grasps, enumeration
    All = (1 << 11) - 1,
};
Q_DECLARE_FLAGS(TaskParts, TaskPart)
Q_DECLARE_OPERATORS_FOR_FLAGS(TaskParts)

/// The task being edited: the Task, its file, its undo stack, and the hand and object it loads.
/// Every change goes through modify(), normally from an undo command.
class TaskDocument : public QObject {
    Q_OBJECT
public:
    explicit TaskDocument(QObject* parent = nullptr);
    ~TaskDocument() override;

    const Task& task() const { return m_task; }

    /// The file the task was read from or last saved to; empty for a new task.
    const std::filesystem::path& filePath() const { return m_file; }

    /// True if there are changes since the last open or save.
    bool isModified() const { return !m_undo.isClean(); }

    QUndoStack* undoStack() { return &m_undo; }

    /// Replaces the task (a new or opened one): clears the undo history and reloads the models.
    void reset(const Task& task, const std::filesystem::path& file = {});

    /// Reads a task file and makes it the document (reset()).
    Expected<void> open(const std::filesystem::path& file);

    /// Writes the task atomically; on success the document is clean and takes the file's name.
    Expected<void> save(const std::filesystem::path& file);

    /// Changes the task: applies edit, reloads the hand or object if those parts changed, and
    /// emits changed(parts). For undo commands.
    void modify(TaskParts parts, const std::function<void(Task&)>& edit);

    /// The loaded hand and object (null if they failed to load; see modelErrors()).
    const HandModel* hand() const { return m_hand.get(); }
    const ObjectModel* object() const { return m_object.get(); }
    std::shared_ptr<const HandModel> sharedHand() const { return m_hand; }
    std::shared_ptr<const ObjectModel> sharedObject() const { return m_object; }

    /// Why the hand or object could not be loaded (empty if both loaded).
    const QString& modelErrors() const { return m_modelErrors; }

    /// Indices into hand()->fingers() of the task's used fingers that the hand has.
    std::vector<int> usedFingerIndices() const;

    /// The object pose the design is shown at: the first given start pose (Problem 1), the
    /// centre of the start region at its base orientation (Problems 2, 3), else in front of the
    /// fingertips.
    Pose designPose() const;

    /// A new task for a hand and object: two used fingers, no motion, weight as the load.
    static Task defaultTask();

signals:
    /// The task changed in these parts (after models are reloaded).
    void changed(dexplan::ui::TaskParts parts);
    /// The hand or object was reloaded (or failed to load).
    void modelsChanged();
    /// The document was replaced by reset() or open().
    void documentReset();
    /// The file path changed (save as).
    void filePathChanged();

private:
    void reloadModels(TaskParts parts);

    Task m_task;
    std::filesystem::path m_file;
    QUndoStack m_undo;
    std::shared_ptr<const HandModel> m_hand;
    std::shared_ptr<const ObjectModel> m_object;
    QString m_handError, m_objectError, m_modelErrors;
};

} // namespace dexplan::ui

Q_DECLARE_METATYPE(dexplan::ui::TaskParts)

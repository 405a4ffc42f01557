#pragma once

#include "core/planning/plan_result.h"
#include "core/planning/planner.h"

#include <QElapsedTimer>
#include <QFuture>
#include <QFutureWatcher>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <QTimer>

#include <memory>

namespace dexplan {
struct Task;
}

namespace dexplan::ui {

/// Runs prepareMaps then plan for one task on a worker thread, off the GUI thread. Signals are
/// emitted in the job's (GUI) thread: progress at most ~20 times a second, then exactly one of
/// finished, failed or cancelled. cancel() stops the run within a fraction of a second; the
/// destructor cancels a running job and waits for it, so closing a window during a run is safe.
class PlanningJob : public QObject {
    Q_OBJECT
public:
    explicit PlanningJob(QObject* parent = nullptr);
    ~PlanningJob() override;

    /// Options for the next runs; an empty cacheDir means defaultCacheDir().
    void setOptions(const PlanOptions& options);
    const PlanOptions& options() const { return m_options; }

    /// The map cache folder: QStandardPaths::CacheLocation + "/maps".
    static QString defaultCacheDir();

    /// Loads the task (hand, object) on the worker, then plans. file is the task's file, which
    /// errors name (empty for a task never saved). False if a run is in progress.
    bool start(const Task& task, const std::filesystem::path& file = {});
    /// Plans an already loaded task. False if a run is in progress or loaded is null.
    bool start(std::shared_ptr<const LoadedTask> loaded);

    /// Asks the running job to stop; it then emits cancelled with what it has. Safe to call any time.
    void cancel();

    /// True from start() until the final signal has been emitted.
    bool isRunning() const { return m_running; }

    /// Seconds since the current (or last) run started.
    double elapsedSeconds() const;

    /// The loaded task (hand, object) of the last run that got that far, or nullptr; set before
    /// finished or cancelled is emitted, so that their receivers can draw the result.
    const std::shared_ptr<const LoadedTask>& loadedTask() const { return m_loaded; }

    /// Readable, translated name of a core progress stage ("planning" → "Planning").
    static QString stageText(const QString& stage);

signals:
    /// Where the run is: stage name (translated), fraction in [0, 1] of that stage, and the
    /// estimated seconds left in it (-1 while unknown).
    void progress(const QString& stage, double fraction, double secondsLeft);
    /// The run ended normally.
    void finished(std::shared_ptr<const dexplan::PlanResult> result);
    /// The run could not start or failed: a readable message naming file, place and problem.
    void failed(const QString& message);
    /// The run was cancelled: what it had so far, marked partial (never null).
    void cancelled(std::shared_ptr<const dexplan::PlanResult> partial);

public:
    /// What the worker hands back (internal).
    struct Outcome {
        enum class Kind { Finished, Failed, Cancelled } kind = Kind::Failed;
        std::shared_ptr<const PlanResult> result;
        std::shared_ptr<const LoadedTask> loaded;
        std::string error;
        bool internal = false;         ///< error is an exception's what(), not a core Error
    };
    struct ProgressState;

private:
    bool launch(std::shared_ptr<const LoadedTask> loaded, std::shared_ptr<const Task> task,
                const std::filesystem::path& file);
    void onWorkerFinished();
    void flushProgress();

    PlanOptions m_options;
    StopCondition m_stop;
    bool m_running = false;
    QElapsedTimer m_elapsed;
    std::shared_ptr<ProgressState> m_progressState;
    std::shared_ptr<const LoadedTask> m_loaded;
    QTimer m_progressTimer;
    QThreadPool m_pool;
    QFuture<Outcome> m_future;
    QFutureWatcher<Outcome> m_watcher;
};

} // namespace dexplan::ui

Q_DECLARE_METATYPE(std::shared_ptr<const dexplan::PlanResult>)

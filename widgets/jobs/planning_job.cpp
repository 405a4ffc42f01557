#include "widgets/jobs/planning_job.h"

#include "core/model/task.h"

#include <QDir>
#include <QStandardPaths>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>

namespace dexplan::ui {

namespace {

constexpr int kProgressIntervalMs = 50; // ~20 Hz

} // namespace

/// The latest progress, written by worker threads and read by the GUI thread's timer.
struct PlanningJob::ProgressState {
    using Clock = std::chrono::steady_clock;
    std::mutex mutex;
    std::string stage;
    double fraction = 0.0;
    double secondsLeft = -1.0;
    Clock::time_point stageStart = Clock::now();
    bool fresh = false;

    void report(const std::string& newStage, double newFraction)
    {
        const auto now = Clock::now();
        const std::lock_guard lock(mutex);
        if (newStage != stage) {
            stage = newStage;
            stageStart = now;
        }
        fraction = std::clamp(newFraction, 0.0, 1.0);
        const double elapsed = std::chrono::duration<double>(now - stageStart).count();
        // Too early to tell: the first moments of a stage say little about its rate.
        secondsLeft = (fraction > 0.01 && elapsed > 0.3) ? elapsed * (1.0 - fraction) / fraction : -1.0;
        if (fraction >= 1.0)
            secondsLeft = 0.0;
        fresh = true;
    }
};

PlanningJob::PlanningJob(QObject* parent)
    : QObject(parent)
{
    m_pool.setMaxThreadCount(1);
    m_progressTimer.setInterval(kProgressIntervalMs);
    connect(&m_progressTimer, &QTimer::timeout, this, &PlanningJob::flushProgress);
    connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, &PlanningJob::onWorkerFinished);
}

PlanningJob::~PlanningJob()
{
    m_watcher.disconnect(this);
    if (m_running) {
        m_stop.cancel();
        m_future.waitForFinished();
    }
    m_pool.waitForDone();
}

void PlanningJob::setOptions(const PlanOptions& options)
{
    m_options = options;
}

QString PlanningJob::defaultCacheDir()
{
    return QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + QStringLiteral("/maps");
}

bool PlanningJob::start(const Task& task, const std::filesystem::path& file)
{
    if (m_running)
        return false;
    return launch(nullptr, std::make_shared<const Task>(task), file);
}

bool PlanningJob::start(std::shared_ptr<const LoadedTask> loaded)
{
    if (m_running || !loaded || !loaded->task)
        return false;
    return launch(std::move(loaded), nullptr, {});
}

void PlanningJob::cancel()
{
    if (m_running)
        m_stop.cancel();
}

double PlanningJob::elapsedSeconds() const
{
    return m_elapsed.isValid() ? double(m_elapsed.elapsed()) / 1000.0 : 0.0;
}

QString PlanningJob::stageText(const QString& stage)
{
    if (stage == QLatin1String("loading"))
        return tr("Loading the hand and the object");
    if (stage == QLatin1String("maps"))
        return tr("Building the workspace maps");
    if (stage == QLatin1String("planning"))
        return tr("Planning");
    if (stage == QLatin1String("planning (reference)"))
        return tr("Planning (reference evaluator)");
    if (stage.isEmpty())
        return {};
    return stage.at(0).toUpper() + stage.mid(1);
}

bool PlanningJob::launch(std::shared_ptr<const LoadedTask> loaded, std::shared_ptr<const Task> task,
                         const std::filesystem::path& file)
{
    m_stop = StopCondition();
    m_progressState = std::make_shared<ProgressState>();
    PlanOptions options = m_options;
    if (options.cacheDir.empty()) {
        const QString dir = defaultCacheDir();
        if (!dir.isEmpty() && QDir().mkpath(dir))
            options.cacheDir = std::filesystem::path(dir.toStdString());
    }

    // Everything the worker touches is captured by value: the job may be gone before it returns
    // only through the destructor, which waits for it.
    const StopCondition stop = m_stop;
    const std::shared_ptr<ProgressState> state = m_progressState;
    auto work = [loaded, task, file, options, stop, state]() -> Outcome {
        Outcome out;
        const ProgressSink sink = [state](const Progress& p) { state->report(p.stage, p.fraction); };
        auto stoppedResult = [](int problem) {
            auto partial = std::make_shared<PlanResult>();
            partial->problem = problem;
            partial->partial = true;
            return partial;
        };
        try {
            std::shared_ptr<const LoadedTask> input = loaded;
            if (!input) {
                state->report("loading", 0.0);
                auto result = loadTask(*task, file);
                if (!result) {
                    out.kind = Outcome::Kind::Failed;
                    out.error = result.error().toString();
                    return out;
                }
                input = std::make_shared<const LoadedTask>(std::move(*result));
                state->report("loading", 1.0);
            }
            out.loaded = input;
            const int problem = input->task->problem;
            if (stop.stopRequested()) {
                out.kind = Outcome::Kind::Cancelled;
                out.result = stoppedResult(problem);
                return out;
            }
            // A search too large is refused before its maps are built.
            if (auto fits = checkSearchFits(*input, options); !fits) {
                out.kind = Outcome::Kind::Failed;
                out.error = fits.error().toString();
                return out;
            }
            std::vector<std::string> warnings;
            auto maps = prepareMaps(*input, options, stop, sink, &warnings);
            if (stop.stopRequested()) {
                out.kind = Outcome::Kind::Cancelled;
                out.result = stoppedResult(problem);
                return out;
            }
            if (!maps) {
                out.kind = Outcome::Kind::Failed;
                out.error = maps.error().toString();
                return out;
            }
            auto planned = plan(*input, **maps, options, stop, sink);
            if (!planned) {
                if (stop.stopRequested()) {
                    out.kind = Outcome::Kind::Cancelled;
                    out.result = stoppedResult(problem);
                } else {
                    out.kind = Outcome::Kind::Failed;
                    out.error = planned.error().toString();
                }
                return out;
            }
            auto result = std::make_shared<PlanResult>(std::move(*planned));
            result->warnings.insert(result->warnings.begin(), warnings.begin(), warnings.end());
            if (stop.cancelled()) {
                result->partial = true;
                out.kind = Outcome::Kind::Cancelled;
            } else {
                out.kind = Outcome::Kind::Finished;
            }
            out.result = std::move(result);
        } catch (const std::exception& e) {
            out.kind = Outcome::Kind::Failed;
            out.internal = true;
            out.error = e.what();
        }
        return out;
    };

    m_running = true;
    m_elapsed.start();
    m_future = QtConcurrent::run(&m_pool, std::move(work));
    m_watcher.setFuture(m_future);
    m_progressTimer.start();
    return true;
}

void PlanningJob::flushProgress()
{
    if (!m_progressState)
        return;
    QString stage;
    double fraction = 0.0, secondsLeft = -1.0;
    {
        const std::lock_guard lock(m_progressState->mutex);
        if (!m_progressState->fresh)
            return;
        m_progressState->fresh = false;
        stage = QString::fromStdString(m_progressState->stage);
        fraction = m_progressState->fraction;
        secondsLeft = m_progressState->secondsLeft;
    }
    emit progress(stageText(stage), fraction, secondsLeft);
}

void PlanningJob::onWorkerFinished()
{
    m_progressTimer.stop();
    flushProgress();
    Outcome out = m_future.result();
    m_future = {};
    m_running = false;
    m_loaded = std::move(out.loaded);
    switch (out.kind) {
    case Outcome::Kind::Finished:
        emit finished(std::move(out.result));
        break;
    case Outcome::Kind::Cancelled:
        emit cancelled(std::move(out.result));
        break;
    case Outcome::Kind::Failed:
        if (out.internal)
            emit failed(tr("Internal error: %1").arg(QString::fromStdString(out.error)));
        else
            emit failed(QString::fromStdString(out.error));
        break;
    }
}

} // namespace dexplan::ui

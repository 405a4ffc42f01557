#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>

namespace dexplan {

/// A cheap, thread-safe stop request for long work: cancelled from any thread, or past a deadline.
/// Copies share the same flag, so the GUI can keep one and hand a copy to the worker.
class StopCondition {
public:
    using Clock = std::chrono::steady_clock;

    StopCondition();

    /// Requests a stop; safe from any thread.
    void cancel() const;

    /// Stops automatically once this much time has passed from now.
    void setTimeout(std::chrono::milliseconds timeout);

    /// True once cancelled or past the deadline.
    bool stopRequested() const;

    /// True if stopped by cancel() (as opposed to the deadline).
    bool cancelled() const;

private:
    std::shared_ptr<std::atomic<bool>> m_flag;
    Clock::time_point m_deadline = Clock::time_point::max();
};

/// Where long work is, for progress displays. fraction is in [0, 1] within the stage.
struct Progress {
    std::string stage;
    double fraction = 0.0;
    long long done = 0;
    long long total = 0;
};

/// Receives progress; called from worker threads, at most every few milliseconds. May be empty.
using ProgressSink = std::function<void(const Progress&)>;

} // namespace dexplan

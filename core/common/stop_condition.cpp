#include "core/common/stop_condition.h"

namespace dexplan {

StopCondition::StopCondition()
    : m_flag(std::make_shared<std::atomic<bool>>(false))
{
}

void StopCondition::cancel() const
{
    m_flag->store(true, std::memory_order_relaxed);
}

void StopCondition::setTimeout(std::chrono::milliseconds timeout)
{
    m_deadline = Clock::now() + timeout;
}

bool StopCondition::stopRequested() const
{
    if (m_flag->load(std::memory_order_relaxed))
        return true;
    return m_deadline != Clock::time_point::max() && Clock::now() >= m_deadline;
}

bool StopCondition::cancelled() const
{
    return m_flag->load(std::memory_order_relaxed);
}

} // namespace dexplan

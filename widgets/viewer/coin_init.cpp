#include "widgets/viewer/coin_init.h"

#include <Inventor/SoDB.h>
#include <Inventor/SoInteraction.h>
#include <Inventor/SbTime.h>
#include <Inventor/sensors/SoSensorManager.h>

#include <QCoreApplication>
#include <QObject>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace dexplan::ui {
namespace {

// Runs Coin's timer and delay queues from Qt timers, as a Coin GUI binding would; without it
// draggers, animations and redraw-on-change never fire.
class SensorDriver : public QObject {
public:
    explicit SensorDriver(QObject* parent) : QObject(parent)
    {
        m_timerQueue.setSingleShot(true);
        m_delayQueue.setSingleShot(true);
        connect(&m_timerQueue, &QTimer::timeout, this, [this] {
            SoDB::getSensorManager()->processTimerQueue();
            schedule();
        });
        connect(&m_delayQueue, &QTimer::timeout, this, [this] {
            SoDB::getSensorManager()->processDelayQueue(TRUE);
            schedule();
        });
        SoDB::getSensorManager()->setChangedCallback(&SensorDriver::changed, this);
        schedule();
    }

    ~SensorDriver() override { SoDB::getSensorManager()->setChangedCallback(nullptr, nullptr); }

    SensorDriver(const SensorDriver&) = delete;
    SensorDriver& operator=(const SensorDriver&) = delete;

private:
    static void changed(void* self) { static_cast<SensorDriver*>(self)->schedule(); }

    void schedule()
    {
        SoSensorManager* manager = SoDB::getSensorManager();
        SbTime due;
        if (manager->isTimerSensorPending(due)) {
            const double ms = (due - SbTime::getTimeOfDay()).getValue() * 1000.0;
            m_timerQueue.start(std::max(0, int(std::lround(ms))));
        } else {
            m_timerQueue.stop();
        }
        if (manager->isDelaySensorPending()) {
            if (!m_delayQueue.isActive())
                m_delayQueue.start(0);
        } else {
            m_delayQueue.stop();
        }
    }

    QTimer m_timerQueue;
    QTimer m_delayQueue;
};

} // namespace

void ensureCoin()
{
    static bool initialised = false;
    static bool driven = false;
    if (!initialised) {
        SoDB::init();
        SoInteraction::init();
        initialised = true;
    }
    if (!driven && QCoreApplication::instance()) {
        new SensorDriver(QCoreApplication::instance());
        driven = true;
    }
}

} // namespace dexplan::ui

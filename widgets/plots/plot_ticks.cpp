#include "widgets/plots/plot_ticks.h"

#include <QLocale>

#include <algorithm>
#include <cmath>

namespace dexplan::ui {

std::vector<double> niceTicks(double lo, double hi, int count)
{
    std::vector<double> ticks;
    if (!std::isfinite(lo) || !std::isfinite(hi))
        return ticks;
    if (hi < lo)
        std::swap(lo, hi);
    const double span = hi - lo;
    if (span <= 0.0) {
        ticks.push_back(lo);
        return ticks;
    }
    const double rough = span / std::max(1, count);
    const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        step = m * magnitude;
        if (step >= rough)
            break;
    }
    const double first = std::ceil(lo / step - 1e-9) * step;
    for (double t = first; t <= hi + step * 1e-9; t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    return ticks;
}

QString tickLabel(double value, double step)
{
    // The fewest decimals that write the step exactly (0.25 needs two, 0.2 one).
    int decimals = 0;
    if (step > 0.0 && std::isfinite(step)) {
        while (decimals < 8) {
            const double scaled = step * std::pow(10.0, decimals);
            if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled))
                break;
            ++decimals;
        }
    }
    return QLocale().toString(value, 'f', decimals);
}

} // namespace dexplan::ui

#pragma once

#include <QString>

#include <vector>

namespace dexplan::ui {

/// Round tick values covering [lo, hi] (about `count` of them, steps of 1, 2 or 5 × 10^k).
std::vector<double> niceTicks(double lo, double hi, int count = 5);

/// A tick label with as many decimals as the tick step needs, in the current locale.
QString tickLabel(double value, double step);

} // namespace dexplan::ui

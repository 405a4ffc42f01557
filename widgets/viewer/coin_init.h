#pragma once

namespace dexplan::ui {

/// Initialises Coin (SoDB, draggers) once and drives its sensor queue from the Qt event loop.
/// Safe to call repeatedly; needs a QCoreApplication for the sensor queue to run.
void ensureCoin();

} // namespace dexplan::ui

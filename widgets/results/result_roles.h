#pragma once

#include <Qt>

namespace dexplan::ui {

/// Item data roles the result models provide beside the display text.
enum ResultRole {
    SortRole = Qt::UserRole + 1, ///< the raw number behind a cell (SI units; +inf for "none"), used for sorting
    PoseIndexRole,               ///< index into PlanResult::poses of the row
    CandidateIndexRole,          ///< index into PlanResult::candidates of the row
    ViaIndexRole,                ///< via point index of the row
};

} // namespace dexplan::ui

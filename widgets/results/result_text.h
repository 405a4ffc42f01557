#pragma once

#include "core/planning/plan_result.h"

#include <QCoreApplication>
#include <QString>

namespace dexplan::ui {

/// Readable, translated names of the planner's enums and quantities, shared by the result views.
class ResultText {
    Q_DECLARE_TR_FUNCTIONS(dexplan::ui::ResultText)
public:
    /// Why a candidate was rejected, as a short phrase ("palm collision"); empty for a valid one.
    static QString rejection(Rejection r);

    /// The Fig. 5 set a start pose reached ("X_final: a valid grasp exists").
    static QString poseSet(PoseSet s);

    /// Short symbol of a pose set ("X", "X_reach", "X_feas", "X_final").
    static QString poseSetSymbol(PoseSet s);

    /// Name of one of the four penalty parts (0: joint limits, 1: normal, 2: quality, 3: torques).
    static QString penaltyPart(int part);

    /// A length in metres for a table cell.
    static QString metres(double v);

    /// An angle given in rad, shown in degrees.
    static QString degreesFromRad(double rad);

    /// A penalty value; "—" for infinity (no valid grasp).
    static QString penalty(double p);
};

} // namespace dexplan::ui

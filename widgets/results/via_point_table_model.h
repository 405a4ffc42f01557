#pragma once

#include "core/planning/plan_result.h"

#include <QAbstractTableModel>

#include <memory>
#include <vector>

namespace dexplan {
class HandModel;
}

namespace dexplan::ui {

/// Table of the via points of one candidate: the object pose, P_t and its four parts, and per
/// used finger its joint angles (deg), contact force (N), joint torques (N·m) and the largest
/// torque ratio |τ_j| / τ_max,j (shown once the torque limits are known).
class ViaPointTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    /// Fixed columns; then kFingerColumns per used finger, from FirstFingerColumn on.
    enum Column { Via, X, Y, Z, Roll, Pitch, Yaw, Total, PartQ, PartA, PartFc, PartTau, FirstFingerColumn };
    /// Per finger: joint angles, force, torques, largest torque ratio.
    enum FingerColumn { FingerQ, FingerForce, FingerTorque, FingerRatio };
    static constexpr int kFingerColumns = 4;

    explicit ViaPointTableModel(QObject* parent = nullptr);

    /// Shows a result; the candidate is reset to none.
    void setResult(std::shared_ptr<const PlanResult> result);
    /// Shows the via points of one candidate (index into PlanResult::candidates), -1 for none.
    void setCandidate(int candidate);
    int candidate() const { return m_candidate; }
    /// Torque limits τ_max (N·m) per used finger (in PlanResult::fingers order), per actuated DOF.
    void setTorqueLimits(std::vector<std::vector<double>> limits);
    /// The torque limits of a hand's used fingers (indices into hand.fingers()), for setTorqueLimits.
    static std::vector<std::vector<double>> torqueLimitsOf(const HandModel& hand, const std::vector<int>& fingers);

    /// The column of one finger's quantity.
    static int fingerColumn(int finger, FingerColumn kind) { return int(FirstFingerColumn) + finger * kFingerColumns + int(kind); }
    /// The finger a column belongs to (-1 for the fixed columns) and which of its columns it is.
    static int fingerOfColumn(int column);
    static int fingerColumnKind(int column);
    /// True for the columns that mean nothing in a planar result (z, roll, pitch).
    static bool isSpatialOnly(int column);

    /// Largest |τ_j| / τ_max,j of finger f at via point v, or -1 if the limits are unknown.
    double torqueRatio(int via, int finger) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    const CandidateResult* current() const;
    int fingerCount() const;

    std::shared_ptr<const PlanResult> m_result;
    int m_candidate = -1;
    std::vector<std::vector<double>> m_torqueLimits;
};

} // namespace dexplan::ui

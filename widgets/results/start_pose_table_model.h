#pragma once

#include "core/planning/plan_result.h"

#include <QAbstractTableModel>

#include <memory>

namespace dexplan::ui {

/// Table of a result's sampled start poses: position (m) and rpy (deg) in H, the set reached,
/// the best P and the best grasp, or why no grasp is valid. One row per PlanResult::poses entry,
/// in the result's order.
class StartPoseTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Index, X, Y, Z, Roll, Pitch, Yaw, Set, BestPenalty, BestGrasp, ValidGrasps, Reason, ColumnCount };

    explicit StartPoseTableModel(QObject* parent = nullptr);

    /// Shows a result (or nothing for nullptr); resets the model.
    void setResult(std::shared_ptr<const PlanResult> result);
    /// The shown result, or nullptr.
    const std::shared_ptr<const PlanResult>& result() const { return m_result; }

    /// True for the columns that mean nothing in a planar result (z, roll, pitch).
    static bool isSpatialOnly(int column);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::shared_ptr<const PlanResult> m_result;
};

} // namespace dexplan::ui

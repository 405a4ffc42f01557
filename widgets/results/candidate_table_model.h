#pragma once

#include "core/planning/plan_result.h"

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>

#include <memory>

namespace dexplan::ui {

/// Table of a result's ranked (start pose, grasp) candidates: P and its four weighted parts,
/// the grasp quality Q_g, and for a rejected candidate the first reason and the via point.
class CandidateTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        Rank, StartPose, Grasp, Valid, Penalty, PartQ, PartA, PartFc, PartTau, Quality,
        Reason, RejectedAtVia, Detail, ColumnCount
    };

    explicit CandidateTableModel(QObject* parent = nullptr);

    /// Shows a result (or nothing for nullptr); resets the model.
    void setResult(std::shared_ptr<const PlanResult> result);
    /// The shown result, or nullptr.
    const std::shared_ptr<const PlanResult>& result() const { return m_result; }
    /// The candidate of a row, or nullptr.
    const CandidateResult* candidate(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::shared_ptr<const PlanResult> m_result;
};

/// Sorts a CandidateTableModel by the numbers behind its cells and filters it:
/// valid candidates only or all, and optionally one start pose.
class CandidateFilterModel : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit CandidateFilterModel(QObject* parent = nullptr);

    /// Shows only valid candidates when true.
    void setValidOnly(bool validOnly);
    bool validOnly() const { return m_validOnly; }

    /// Shows only the candidates of one start pose (index into PlanResult::poses), -1 for all.
    void setStartPose(int pose);
    int startPose() const { return m_startPose; }

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    bool m_validOnly = false;
    int m_startPose = -1;
};

} // namespace dexplan::ui

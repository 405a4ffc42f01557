#pragma once

#include "core/planning/plan_result.h"

#include <QSize>
#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QTabWidget;
class QTableView;

namespace dexplan::ui {

class CandidateFilterModel;
class CandidateTableModel;
class HeatMapWidget;
class PenaltyChartWidget;
class StartPoseTableModel;
class ViaPointTableModel;

/// Everything about one plan result: a summary line, tabs with the start poses, the candidates,
/// the via points of the selected candidate, the heat map and the penalty chart, and exports.
/// Selecting a row (or a heat map cell, or a bar) emits the matching selection signal; the
/// select… slots do the same from outside.
class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    enum class Tab { StartPoses, Candidates, ViaPoints, HeatMap, Chart };

    explicit ResultsPanel(QWidget* parent = nullptr);
    ~ResultsPanel() override;

    /// Shows a result, or nothing for nullptr; clears the selection.
    void setResult(std::shared_ptr<const PlanResult> result);
    const std::shared_ptr<const PlanResult>& result() const { return m_result; }

    /// Torque limits τ_max (N·m) per used finger and actuated DOF, for the via points' torque ratios
    /// (ViaPointTableModel::torqueLimitsOf gives them from a hand).
    void setTorqueLimits(std::vector<std::vector<double>> limits);

    /// The summary line shown above the tabs.
    QString summaryText() const;

    /// The selection: a start pose and a candidate (indices into the result), -1 for none.
    int selectedStartPose() const { return m_selectedPose; }
    int selectedCandidate() const { return m_selectedCandidate; }

    /// Brings a tab to the front.
    void showTab(Tab tab);
    Tab currentTab() const;

    /// Exports without dialogs: an empty string on success, else a readable message.
    QString exportResultJson(const QString& path) const;
    QString exportStartPosesCsv(const QString& path) const;
    QString exportHeatMapPng(const QString& path, const QSize& size = QSize(1200, 900)) const;
    QString exportChartPng(const QString& path, const QSize& size = QSize(1200, 800)) const;

    /// The parts, for docking and tests.
    StartPoseTableModel* startPoseModel() const { return m_poseModel; }
    CandidateTableModel* candidateModel() const { return m_candidateModel; }
    CandidateFilterModel* candidateFilter() const { return m_candidateFilter; }
    ViaPointTableModel* viaPointModel() const { return m_viaModel; }
    QTableView* startPoseView() const { return m_poseView; }
    QTableView* candidateView() const { return m_candidateView; }
    QTableView* viaPointView() const { return m_viaView; }
    HeatMapWidget* heatMap() const { return m_heatMap; }
    PenaltyChartWidget* chart() const { return m_chart; }

public slots:
    /// Selects a start pose (index into PlanResult::poses) and its best candidate.
    void selectStartPose(int pose);
    /// Selects a candidate (index into PlanResult::candidates) and shows its via points.
    void selectCandidate(int candidate);
    /// Selects a via point of the selected candidate.
    void selectViaPoint(int via);
    /// Shows only valid candidates, or all.
    void setValidCandidatesOnly(bool validOnly);

signals:
    void startPoseSelected(int pose);
    void candidateSelected(int candidate);
    void viaPointSelected(int candidate, int via);

private:
    void applyStartPose(int pose);
    void applyCandidate(int candidate);
    void updateSummary();
    void updateViaHeading();
    void updateColumns();
    void chooseAndExport(int what);

    std::shared_ptr<const PlanResult> m_result;
    int m_selectedPose = -1;
    int m_selectedCandidate = -1;
    QString m_lastFolder;

    StartPoseTableModel* m_poseModel = nullptr;
    QSortFilterProxyModel* m_poseSort = nullptr;
    CandidateTableModel* m_candidateModel = nullptr;
    CandidateFilterModel* m_candidateFilter = nullptr;
    ViaPointTableModel* m_viaModel = nullptr;

    QLabel* m_summary = nullptr;
    QTabWidget* m_tabs = nullptr;
    QTableView* m_poseView = nullptr;
    QTableView* m_candidateView = nullptr;
    QTableView* m_viaView = nullptr;
    QComboBox* m_candidateFilterBox = nullptr;
    QCheckBox* m_onlySelectedPose = nullptr;
    QLabel* m_viaHeading = nullptr;
    HeatMapWidget* m_heatMap = nullptr;
    PenaltyChartWidget* m_chart = nullptr;
    QPushButton* m_saveJson = nullptr;
    QPushButton* m_saveCsv = nullptr;
    QPushButton* m_saveHeatMap = nullptr;
    QPushButton* m_saveChart = nullptr;
};

} // namespace dexplan::ui

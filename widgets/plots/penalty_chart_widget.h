#pragma once

#include "core/planning/plan_result.h"

#include <QColor>
#include <QImage>
#include <QStringList>
#include <QWidget>

#include <array>
#include <memory>
#include <vector>

class QChart;
class QChartView;
class QComboBox;
class QLabel;
class QSpinBox;

namespace dexplan::ui {

/// Stacked bars of the four weighted penalty parts (the paper's Fig. 8 colours: red w_q·P_q,
/// orange w_fc·P_fc, yellow w_τ·P_τ, and blue w_a·P_a): either one bar per valid candidate
/// (the best N, in rank order) or one bar per via point of one candidate.
class PenaltyChartWidget : public QWidget {
    Q_OBJECT
public:
    enum class Mode { Candidates, ViaPoints };
    /// The parts in stacking order, bottom first.
    enum Part { PartQ, PartFc, PartTau, PartA, kPartCount };

    explicit PenaltyChartWidget(QWidget* parent = nullptr);
    ~PenaltyChartWidget() override;

    /// Shows a result (or nothing for nullptr), in candidate mode.
    void setResult(std::shared_ptr<const PlanResult> result);
    const std::shared_ptr<const PlanResult>& result() const { return m_result; }

    /// One bar per valid candidate, the best topN of them.
    void showCandidates(int topN);
    /// One bar per via point of a candidate (index into PlanResult::candidates).
    void showViaPoints(int candidate);

    Mode mode() const { return m_mode; }
    int topN() const { return m_topN; }
    /// The candidate shown per via point (ViaPoints mode), or -1.
    int candidate() const { return m_candidate; }

    /// The bars shown: their labels, and the value of one part of one bar.
    int categoryCount() const { return int(m_labels.size()); }
    const QStringList& categories() const { return m_labels; }
    double value(Part part, int category) const;
    /// The candidate (index into PlanResult::candidates) of a bar in Candidates mode, else -1.
    int candidateOfCategory(int category) const;

    /// Colour of a part.
    static QColor partColor(Part part);
    /// Legend text of a part ("w_q·P_q") and its longer description.
    static QString partName(Part part);
    static QString partDescription(Part part);

    /// The current chart drawn into an image of the given size, for export.
    QImage renderToImage(const QSize& size) const;

signals:
    /// A bar was clicked in Candidates mode.
    void candidateClicked(int candidate);
    /// A bar was clicked in ViaPoints mode.
    void viaPointClicked(int candidate, int via);

private:
    void rebuildData();
    QChart* buildChart() const;
    void refreshChart();
    void updateControls();

    std::shared_ptr<const PlanResult> m_result;
    Mode m_mode = Mode::Candidates;
    int m_topN = 20;
    int m_candidate = -1;
    QStringList m_labels;
    std::array<std::vector<double>, kPartCount> m_values;
    std::vector<int> m_categoryCandidates;
    QString m_title;

    QComboBox* m_modeBox = nullptr;
    QSpinBox* m_topNBox = nullptr;
    QLabel* m_topNLabel = nullptr;
    QChartView* m_view = nullptr;
};

} // namespace dexplan::ui

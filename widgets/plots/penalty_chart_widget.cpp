#include "widgets/plots/penalty_chart_widget.h"

#include "widgets/results/result_text.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QSpinBox>
#include <QStackedBarSeries>
#include <QToolTip>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

namespace dexplan::ui {

namespace {

double partOf(const PenaltyParts& parts, PenaltyChartWidget::Part part)
{
    switch (part) {
    case PenaltyChartWidget::PartQ: return parts.q;
    case PenaltyChartWidget::PartFc: return parts.fc;
    case PenaltyChartWidget::PartTau: return parts.tau;
    case PenaltyChartWidget::PartA: return parts.a;
    default: return 0.0;
    }
}

} // namespace

PenaltyChartWidget::PenaltyChartWidget(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* controls = new QHBoxLayout;
    m_modeBox = new QComboBox(this);
    m_modeBox->addItem(tr("Best valid candidates"));
    m_modeBox->addItem(tr("Via points of the selected candidate"));
    m_topNLabel = new QLabel(tr("Show:"), this);
    m_topNBox = new QSpinBox(this);
    m_topNBox->setRange(1, 500);
    m_topNBox->setValue(m_topN);
    m_topNBox->setToolTip(tr("How many of the best valid candidates to show"));
    controls->addWidget(m_modeBox);
    controls->addWidget(m_topNLabel);
    controls->addWidget(m_topNBox);
    controls->addStretch(1);
    layout->addLayout(controls);
    m_view = new QChartView(this);
    m_view->setRenderHint(QPainter::Antialiasing);
    m_view->setMinimumSize(300, 220);
    layout->addWidget(m_view, 1);

    connect(m_modeBox, &QComboBox::activated, this, [this](int index) {
        if (index == 0)
            showCandidates(m_topNBox->value());
        else
            showViaPoints(m_candidate);
    });
    connect(m_topNBox, &QSpinBox::valueChanged, this, [this](int n) {
        if (m_mode == Mode::Candidates)
            showCandidates(n);
    });
    refreshChart();
}

PenaltyChartWidget::~PenaltyChartWidget() = default;

void PenaltyChartWidget::setResult(std::shared_ptr<const PlanResult> result)
{
    m_result = std::move(result);
    m_candidate = -1;
    m_mode = Mode::Candidates;
    rebuildData();
    refreshChart();
}

void PenaltyChartWidget::showCandidates(int topN)
{
    m_mode = Mode::Candidates;
    m_topN = std::max(1, topN);
    rebuildData();
    refreshChart();
}

void PenaltyChartWidget::showViaPoints(int candidate)
{
    m_mode = Mode::ViaPoints;
    m_candidate = candidate;
    rebuildData();
    refreshChart();
}

double PenaltyChartWidget::value(Part part, int category) const
{
    if (part < 0 || part >= kPartCount || category < 0 || category >= categoryCount())
        return 0.0;
    return m_values[std::size_t(part)][std::size_t(category)];
}

int PenaltyChartWidget::candidateOfCategory(int category) const
{
    if (m_mode != Mode::Candidates || category < 0 || category >= int(m_categoryCandidates.size()))
        return -1;
    return m_categoryCandidates[std::size_t(category)];
}

QColor PenaltyChartWidget::partColor(Part part)
{
    switch (part) {
    case PartQ: return QColor(214, 39, 40);   // red
    case PartFc: return QColor(255, 127, 14); // orange
    case PartTau: return QColor(242, 200, 15); // yellow
    case PartA: return QColor(31, 119, 180);  // blue
    default: return QColor(Qt::gray);
    }
}

QString PenaltyChartWidget::partName(Part part)
{
    switch (part) {
    case PartQ: return tr("w_q·P_q");
    case PartA: return tr("w_a·P_a");
    case PartFc: return tr("w_fc·P_fc");
    case PartTau: return tr("w_τ·P_τ");
    default: return {};
    }
}

QString PenaltyChartWidget::partDescription(Part part)
{
    switch (part) {
    case PartQ: return ResultText::penaltyPart(0);
    case PartA: return ResultText::penaltyPart(1);
    case PartFc: return ResultText::penaltyPart(2);
    case PartTau: return ResultText::penaltyPart(3);
    default: return {};
    }
}

void PenaltyChartWidget::rebuildData()
{
    m_labels.clear();
    m_categoryCandidates.clear();
    for (auto& v : m_values)
        v.clear();
    m_title.clear();
    if (!m_result) {
        m_title = tr("No result");
        return;
    }
    auto add = [this](const QString& label, const PenaltyParts& parts) {
        m_labels << label;
        for (int p = 0; p < kPartCount; ++p)
            m_values[std::size_t(p)].push_back(partOf(parts, Part(p)));
    };
    const auto& candidates = m_result->candidates;
    if (m_mode == Mode::Candidates) {
        std::vector<int> valid;
        for (int i = 0; i < int(candidates.size()); ++i) {
            if (candidates[std::size_t(i)].valid())
                valid.push_back(i);
        }
        std::stable_sort(valid.begin(), valid.end(), [&](int a, int b) {
            return candidates[std::size_t(a)].penalty() < candidates[std::size_t(b)].penalty();
        });
        if (int(valid.size()) > m_topN)
            valid.resize(std::size_t(m_topN));
        // Names repeat over start poses in Problems 2 and 3: add the pose there.
        const bool withPose = m_result->problem != 1;
        for (int i : valid) {
            const CandidateResult& c = candidates[std::size_t(i)];
            QString label = QString::fromStdString(c.name);
            if (withPose)
                label = tr("%1 @ #%2").arg(label).arg(c.startPose);
            add(label, c.parts);
            m_categoryCandidates.push_back(i);
        }
        m_title = valid.empty() ? tr("No valid candidate")
                                : tr("Penalty parts of the best valid candidates (%1 shown)").arg(valid.size());
        return;
    }
    if (m_candidate < 0 || m_candidate >= int(candidates.size())) {
        m_title = tr("Select a candidate to see its via points");
        return;
    }
    const CandidateResult& c = candidates[std::size_t(m_candidate)];
    for (int v = 0; v < int(c.via.size()); ++v)
        add(QString::number(v), c.via[std::size_t(v)].parts);
    if (c.via.empty())
        m_title = tr("Candidate %1 has no via point details").arg(QString::fromStdString(c.name));
    else
        m_title = tr("Penalty parts per via point of %1 (P = %2)")
                      .arg(QString::fromStdString(c.name), ResultText::penalty(c.valid() ? c.penalty() : std::numeric_limits<double>::infinity()));
}

QChart* PenaltyChartWidget::buildChart() const
{
    auto* chart = new QChart;
    chart->setTitle(m_title);
    chart->setAnimationOptions(QChart::NoAnimation);
    auto* series = new QStackedBarSeries;
    for (int p = 0; p < kPartCount; ++p) {
        auto* set = new QBarSet(partName(Part(p)));
        set->setColor(partColor(Part(p)));
        set->setBorderColor(partColor(Part(p)).darker(130));
        for (double v : m_values[std::size_t(p)])
            set->append(v);
        series->append(set);
    }
    series->setBarWidth(0.7);
    chart->addSeries(series);
    auto* axisX = new QBarCategoryAxis;
    axisX->append(m_labels.isEmpty() ? QStringList{QString()} : m_labels);
    axisX->setTitleText(m_mode == Mode::Candidates ? tr("Candidate") : tr("Via point"));
    qsizetype longest = 0;
    for (const QString& label : m_labels)
        longest = std::max(longest, label.size());
    if (m_labels.size() > 12 || (m_labels.size() > 6 && longest > 6))
        axisX->setLabelsAngle(-90);
    else if (m_labels.size() > 4 && longest > 4)
        axisX->setLabelsAngle(-45);
    chart->addAxis(axisX, Qt::AlignBottom);
    series->attachAxis(axisX);
    auto* axisY = new QValueAxis;
    double top = 0.0;
    for (int c = 0; c < categoryCount(); ++c) {
        double sum = 0.0;
        for (int p = 0; p < kPartCount; ++p)
            sum += m_values[std::size_t(p)][std::size_t(c)];
        top = std::max(top, sum);
    }
    axisY->setRange(0.0, top > 0.0 ? top * 1.05 : 1.0);
    axisY->applyNiceNumbers();
    axisY->setTitleText(m_mode == Mode::Candidates ? tr("P") : tr("P_t"));
    chart->addAxis(axisY, Qt::AlignLeft);
    series->attachAxis(axisY);
    chart->legend()->setAlignment(Qt::AlignBottom);
    return chart;
}

void PenaltyChartWidget::refreshChart()
{
    QChart* chart = buildChart();
    QChart* old = m_view->chart();
    m_view->setChart(chart);
    delete old;
    // Clicking and hovering a bar.
    const auto series = chart->series();
    if (!series.isEmpty()) {
        auto* bars = static_cast<QStackedBarSeries*>(series.front());
        connect(bars, &QStackedBarSeries::clicked, this, [this](int index, QBarSet*) {
            if (m_mode == Mode::Candidates) {
                const int c = candidateOfCategory(index);
                if (c >= 0)
                    emit candidateClicked(c);
            } else if (index >= 0 && index < categoryCount()) {
                emit viaPointClicked(m_candidate, index);
            }
        });
        connect(bars, &QStackedBarSeries::hovered, this, [this](bool on, int index, QBarSet* set) {
            if (!on || !set || index < 0 || index >= categoryCount()) {
                QToolTip::hideText();
                return;
            }
            double total = 0.0;
            for (int p = 0; p < kPartCount; ++p)
                total += value(Part(p), index);
            const int part = int(m_view->chart()->series().isEmpty()
                                     ? -1
                                     : static_cast<QStackedBarSeries*>(m_view->chart()->series().front())->barSets().indexOf(set));
            QToolTip::showText(QCursor::pos(), tr("%1\n%2 = %3\ntotal %4")
                                                   .arg(m_labels[index], partDescription(Part(part)),
                                                        ResultText::penalty(set->at(index)), ResultText::penalty(total)),
                               m_view);
        });
    }
    updateControls();
}

void PenaltyChartWidget::updateControls()
{
    m_modeBox->setCurrentIndex(m_mode == Mode::Candidates ? 0 : 1);
    m_topNBox->setVisible(m_mode == Mode::Candidates);
    m_topNLabel->setVisible(m_mode == Mode::Candidates);
    if (m_topNBox->value() != m_topN) {
        const QSignalBlocker block(m_topNBox);
        m_topNBox->setValue(m_topN);
    }
}

QImage PenaltyChartWidget::renderToImage(const QSize& size) const
{
    QChartView view;
    view.setRenderHint(QPainter::Antialiasing);
    view.setChart(buildChart());
    view.resize(size);
    return view.grab().toImage().convertToFormat(QImage::Format_ARGB32_Premultiplied);
}

} // namespace dexplan::ui

#include "widgets/results/results_panel.h"

#include "core/planning/result_io.h"
#include "widgets/plots/heat_map_widget.h"
#include "widgets/plots/penalty_chart_widget.h"
#include "widgets/results/candidate_table_model.h"
#include "widgets/results/result_roles.h"
#include "widgets/results/result_text.h"
#include "widgets/results/start_pose_table_model.h"
#include "widgets/results/via_point_table_model.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSortFilterProxyModel>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace dexplan::ui {

namespace {

enum Export { ExportJson, ExportCsv, ExportHeatMap, ExportChart };

QTableView* makeTable(QWidget* parent)
{
    auto* view = new QTableView(parent);
    view->setSelectionBehavior(QAbstractItemView::SelectRows);
    view->setSelectionMode(QAbstractItemView::SingleSelection);
    view->setAlternatingRowColors(true);
    view->setSortingEnabled(true);
    view->verticalHeader()->setVisible(false);
    view->verticalHeader()->setDefaultSectionSize(view->fontMetrics().height() + 6);
    view->horizontalHeader()->setStretchLastSection(true);
    view->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    view->setWordWrap(false);
    return view;
}

QString writeText(const QString& path, const std::string& text)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return ResultsPanel::tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
    const QByteArray bytes = QByteArray::fromStdString(text);
    if (file.write(bytes) != bytes.size() || !file.commit())
        return ResultsPanel::tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
    return {};
}

QString writeImage(const QString& path, const QImage& image)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return ResultsPanel::tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
    if (!image.save(&file, "PNG") || !file.commit())
        return ResultsPanel::tr("Cannot write the image %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
    return {};
}

} // namespace

ResultsPanel::ResultsPanel(QWidget* parent)
    : QWidget(parent)
    , m_lastFolder(QDir::homePath())
{
    m_poseModel = new StartPoseTableModel(this);
    m_poseSort = new QSortFilterProxyModel(this);
    m_poseSort->setSourceModel(m_poseModel);
    m_poseSort->setSortRole(SortRole);
    m_candidateModel = new CandidateTableModel(this);
    m_candidateFilter = new CandidateFilterModel(this);
    m_candidateFilter->setSourceModel(m_candidateModel);
    m_viaModel = new ViaPointTableModel(this);

    auto* layout = new QVBoxLayout(this);
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_summary);

    m_tabs = new QTabWidget(this);
    layout->addWidget(m_tabs, 1);

    // Start poses.
    m_poseView = makeTable(m_tabs);
    m_poseView->setModel(m_poseSort);
    m_poseView->sortByColumn(StartPoseTableModel::Index, Qt::AscendingOrder);
    m_tabs->addTab(m_poseView, tr("Start poses"));

    // Candidates, with their filter.
    auto* candidatePage = new QWidget(m_tabs);
    auto* candidateLayout = new QVBoxLayout(candidatePage);
    candidateLayout->setContentsMargins(0, 0, 0, 0);
    auto* filterRow = new QHBoxLayout;
    filterRow->setContentsMargins(4, 4, 4, 0);
    filterRow->addWidget(new QLabel(tr("Show:"), candidatePage));
    m_candidateFilterBox = new QComboBox(candidatePage);
    m_candidateFilterBox->addItem(tr("All candidates"));
    m_candidateFilterBox->addItem(tr("Valid candidates only"));
    filterRow->addWidget(m_candidateFilterBox);
    m_onlySelectedPose = new QCheckBox(tr("Only the selected start pose"), candidatePage);
    filterRow->addWidget(m_onlySelectedPose);
    filterRow->addStretch(1);
    candidateLayout->addLayout(filterRow);
    m_candidateView = makeTable(candidatePage);
    m_candidateView->setModel(m_candidateFilter);
    m_candidateView->sortByColumn(CandidateTableModel::Rank, Qt::AscendingOrder);
    candidateLayout->addWidget(m_candidateView, 1);
    m_tabs->addTab(candidatePage, tr("Candidates"));

    // Via points of the selected candidate.
    auto* viaPage = new QWidget(m_tabs);
    auto* viaLayout = new QVBoxLayout(viaPage);
    viaLayout->setContentsMargins(0, 0, 0, 0);
    m_viaHeading = new QLabel(viaPage);
    m_viaHeading->setContentsMargins(4, 4, 4, 4);
    viaLayout->addWidget(m_viaHeading);
    m_viaView = makeTable(viaPage);
    m_viaView->setModel(m_viaModel);
    m_viaView->setSortingEnabled(false);
    m_viaView->horizontalHeader()->setStretchLastSection(false);
    viaLayout->addWidget(m_viaView, 1);
    m_tabs->addTab(viaPage, tr("Via points"));

    m_heatMap = new HeatMapWidget(m_tabs);
    m_tabs->addTab(m_heatMap, tr("Heat map"));
    m_chart = new PenaltyChartWidget(m_tabs);
    m_tabs->addTab(m_chart, tr("Penalty chart"));

    // Exports.
    auto* exportRow = new QHBoxLayout;
    m_saveJson = new QPushButton(tr("Save result…"), this);
    m_saveJson->setToolTip(tr("Save the whole result as a JSON result file"));
    m_saveCsv = new QPushButton(tr("Export start poses…"), this);
    m_saveCsv->setToolTip(tr("Export the start pose table as CSV"));
    m_saveHeatMap = new QPushButton(tr("Export heat map…"), this);
    m_saveHeatMap->setToolTip(tr("Export the heat map as it is shown, as a PNG image"));
    m_saveChart = new QPushButton(tr("Export chart…"), this);
    m_saveChart->setToolTip(tr("Export the penalty chart as it is shown, as a PNG image"));
    for (QPushButton* b : {m_saveJson, m_saveCsv, m_saveHeatMap, m_saveChart})
        exportRow->addWidget(b);
    exportRow->addStretch(1);
    layout->addLayout(exportRow);

    connect(m_saveJson, &QPushButton::clicked, this, [this] { chooseAndExport(ExportJson); });
    connect(m_saveCsv, &QPushButton::clicked, this, [this] { chooseAndExport(ExportCsv); });
    connect(m_saveHeatMap, &QPushButton::clicked, this, [this] { chooseAndExport(ExportHeatMap); });
    connect(m_saveChart, &QPushButton::clicked, this, [this] { chooseAndExport(ExportChart); });

    // Selection, from the views to the panel's signals.
    connect(m_poseView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (current.isValid())
                    applyStartPose(current.data(PoseIndexRole).toInt());
            });
    connect(m_candidateView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (current.isValid())
                    applyCandidate(current.data(CandidateIndexRole).toInt());
            });
    connect(m_viaView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (current.isValid())
                    emit viaPointSelected(m_selectedCandidate, current.row());
            });
    connect(m_heatMap, &HeatMapWidget::poseClicked, this, &ResultsPanel::selectStartPose);
    connect(m_chart, &PenaltyChartWidget::candidateClicked, this, &ResultsPanel::selectCandidate);
    connect(m_chart, &PenaltyChartWidget::viaPointClicked, this, [this](int candidate, int via) {
        if (candidate != m_selectedCandidate)
            selectCandidate(candidate);
        selectViaPoint(via);
    });
    connect(m_candidateFilterBox, &QComboBox::activated, this,
            [this](int index) { setValidCandidatesOnly(index == 1); });
    connect(m_onlySelectedPose, &QCheckBox::toggled, this,
            [this](bool on) { m_candidateFilter->setStartPose(on ? m_selectedPose : -1); });

    setResult(nullptr);
}

ResultsPanel::~ResultsPanel() = default;

void ResultsPanel::setResult(std::shared_ptr<const PlanResult> result)
{
    m_result = std::move(result);
    m_selectedPose = -1;
    m_selectedCandidate = -1;
    m_poseModel->setResult(m_result);
    m_candidateModel->setResult(m_result);
    m_viaModel->setResult(m_result);
    m_candidateFilter->setStartPose(-1);
    m_heatMap->setResult(m_result);
    m_chart->setResult(m_result);
    m_poseView->sortByColumn(StartPoseTableModel::Index, Qt::AscendingOrder);
    m_candidateView->sortByColumn(CandidateTableModel::Rank, Qt::AscendingOrder);
    updateColumns();
    updateSummary();
    updateViaHeading();
    const bool has = m_result != nullptr;
    for (QPushButton* b : {m_saveJson, m_saveCsv, m_saveHeatMap, m_saveChart})
        b->setEnabled(has);
    m_saveCsv->setEnabled(has && !m_result->poses.empty());
    m_saveHeatMap->setEnabled(has && !m_result->poses.empty());
    // Problem 1 has few start poses and many grasps: the candidates say most.
    if (has && m_result->problem == 1)
        m_tabs->setCurrentIndex(int(Tab::Candidates));
    else if (has)
        m_tabs->setCurrentIndex(int(Tab::HeatMap));
}

void ResultsPanel::setTorqueLimits(std::vector<std::vector<double>> limits)
{
    m_viaModel->setTorqueLimits(std::move(limits));
}

void ResultsPanel::showTab(Tab tab)
{
    m_tabs->setCurrentIndex(int(tab));
}

ResultsPanel::Tab ResultsPanel::currentTab() const
{
    return Tab(std::clamp(m_tabs->currentIndex(), 0, int(Tab::Chart)));
}

void ResultsPanel::updateColumns()
{
    const bool planar = m_result && m_result->planar;
    for (int c = 0; c < m_poseModel->columnCount(); ++c)
        m_poseView->setColumnHidden(c, planar && StartPoseTableModel::isSpatialOnly(c));
    for (int c = 0; c < m_viaModel->columnCount(); ++c)
        m_viaView->setColumnHidden(c, planar && ViaPointTableModel::isSpatialOnly(c));
    m_poseView->resizeColumnsToContents();
    m_candidateView->resizeColumnsToContents();
    m_viaView->resizeColumnsToContents();
}

void ResultsPanel::updateSummary()
{
    m_summary->setText(summaryText());
    QString tip;
    if (m_result && !m_result->warnings.empty()) {
        QStringList lines;
        for (const std::string& w : m_result->warnings)
            lines << QString::fromStdString(w);
        tip = tr("Warnings:") + QLatin1Char('\n') + lines.join(QLatin1Char('\n'));
    }
    m_summary->setToolTip(tip);
}

QString ResultsPanel::summaryText() const
{
    if (!m_result)
        return tr("No result yet: plan a task, or open a result file.");
    const PlanResult& r = *m_result;
    const QLocale locale;
    QStringList parts;
    parts << tr("Problem %1").arg(r.problem);
    const auto validPoses = std::count_if(r.poses.begin(), r.poses.end(),
                                          [](const StartPoseResult& p) { return p.set == PoseSet::XFinal; });
    const auto validCandidates = std::count_if(r.candidates.begin(), r.candidates.end(),
                                               [](const CandidateResult& c) { return c.valid(); });
    parts << tr("%1 of %2 start poses valid").arg(validPoses).arg(r.poses.size());
    parts << tr("%1 of %2 reported candidates valid").arg(validCandidates).arg(r.candidates.size());
    parts << tr("max Q = %1").arg(locale.toString(r.maxQuality, 'g', 4));
    if (r.bestPose >= 0 && r.bestPose < int(r.poses.size()))
        parts << tr("best P = %1 at start pose #%2").arg(ResultText::penalty(r.poses[std::size_t(r.bestPose)].bestPenalty)).arg(r.bestPose);
    parts << tr("%1 s").arg(locale.toString(r.elapsedSeconds, 'f', 1));
    if (r.partial) {
        const auto evaluated = std::count_if(r.poses.begin(), r.poses.end(),
                                             [](const StartPoseResult& p) { return p.evaluated; });
        parts << tr("partial: the run was stopped after %1 of %2 start poses").arg(evaluated).arg(r.poses.size());
    }
    QString text = parts.join(QStringLiteral(" · "));

    QStringList reasons;
    for (int k = 0; k < kRejectionCount; ++k) {
        const long long n = r.rejections[std::size_t(k)];
        if (n > 0 && Rejection(k) != Rejection::None)
            reasons << tr("%1: %2").arg(ResultText::rejection(Rejection(k))).arg(n);
    }
    if (!reasons.isEmpty())
        text += QLatin1Char('\n') + tr("Rejections (of %1 evaluated): %2").arg(r.evaluations).arg(reasons.join(QStringLiteral(", ")));
    if (!r.warnings.empty())
        text += QLatin1Char('\n') + tr("%n warning(s), see the tooltip", nullptr, int(r.warnings.size()));
    return text;
}

void ResultsPanel::updateViaHeading()
{
    if (!m_result || m_selectedCandidate < 0 || m_selectedCandidate >= int(m_result->candidates.size())) {
        m_viaHeading->setText(tr("Select a candidate to see its via points."));
        return;
    }
    const CandidateResult& c = m_result->candidates[std::size_t(m_selectedCandidate)];
    QString text = tr("Grasp %1 from start pose #%2").arg(QString::fromStdString(c.name)).arg(c.startPose);
    if (c.valid())
        text += tr(": valid, P = %1").arg(ResultText::penalty(c.penalty()));
    else
        text += tr(": rejected (%1)").arg(ResultText::rejection(c.rejection));
    if (c.via.empty())
        text += QStringLiteral(" — ") + tr("no via point details were kept for this candidate");
    m_viaHeading->setText(text);
}

void ResultsPanel::selectStartPose(int pose)
{
    if (!m_result || pose < 0 || pose >= int(m_result->poses.size()))
        return;
    const QModelIndex source = m_poseModel->index(pose, 0);
    const QModelIndex row = m_poseSort->mapFromSource(source);
    if (row.isValid() && m_poseView->currentIndex().row() != row.row()) {
        m_poseView->setCurrentIndex(row); // the view's signal applies it
        m_poseView->scrollTo(row);
    }
    applyStartPose(pose);
}

void ResultsPanel::applyStartPose(int pose)
{
    if (pose == m_selectedPose)
        return;
    m_selectedPose = pose;
    m_heatMap->setSelectedPose(pose);
    if (m_onlySelectedPose->isChecked())
        m_candidateFilter->setStartPose(pose);
    emit startPoseSelected(pose);
    // A start pose comes with its best grasp.
    const int best = m_result->poses[std::size_t(pose)].bestCandidate;
    if (best >= 0)
        selectCandidate(best);
}

void ResultsPanel::selectCandidate(int candidate)
{
    if (!m_result || candidate < 0 || candidate >= int(m_result->candidates.size()))
        return;
    const QModelIndex row = m_candidateFilter->mapFromSource(m_candidateModel->index(candidate, 0));
    if (row.isValid() && m_candidateView->currentIndex().row() != row.row()) {
        m_candidateView->setCurrentIndex(row);
        m_candidateView->scrollTo(row);
    }
    applyCandidate(candidate);
}

void ResultsPanel::applyCandidate(int candidate)
{
    if (candidate == m_selectedCandidate)
        return;
    m_selectedCandidate = candidate;
    m_viaModel->setCandidate(candidate);
    updateColumns();
    updateViaHeading();
    if (m_chart->mode() == PenaltyChartWidget::Mode::ViaPoints)
        m_chart->showViaPoints(candidate);
    emit candidateSelected(candidate);
    // The candidate's start pose follows, without choosing another candidate.
    const int pose = m_result->candidates[std::size_t(candidate)].startPose;
    if (pose >= 0 && pose != m_selectedPose && pose < int(m_result->poses.size())) {
        m_selectedPose = pose;
        m_heatMap->setSelectedPose(pose);
        const QModelIndex row = m_poseSort->mapFromSource(m_poseModel->index(pose, 0));
        if (row.isValid()) {
            const QSignalBlocker block(m_poseView->selectionModel());
            m_poseView->setCurrentIndex(row);
            m_poseView->selectRow(row.row());
        }
        if (m_onlySelectedPose->isChecked())
            m_candidateFilter->setStartPose(pose);
        emit startPoseSelected(pose);
    }
}

void ResultsPanel::selectViaPoint(int via)
{
    if (via < 0 || via >= m_viaModel->rowCount())
        return;
    const QModelIndex row = m_viaModel->index(via, 0);
    if (m_viaView->currentIndex().row() != via)
        m_viaView->setCurrentIndex(row); // the view's signal emits viaPointSelected
    else
        emit viaPointSelected(m_selectedCandidate, via);
}

void ResultsPanel::setValidCandidatesOnly(bool validOnly)
{
    m_candidateFilter->setValidOnly(validOnly);
    m_candidateFilterBox->setCurrentIndex(validOnly ? 1 : 0);
}

QString ResultsPanel::exportResultJson(const QString& path) const
{
    if (!m_result)
        return tr("There is no result to save.");
    return writeText(path, resultToJson(*m_result));
}

QString ResultsPanel::exportStartPosesCsv(const QString& path) const
{
    if (!m_result)
        return tr("There is no result to export.");
    return writeText(path, startPosesToCsv(*m_result));
}

QString ResultsPanel::exportHeatMapPng(const QString& path, const QSize& size) const
{
    if (!m_result)
        return tr("There is no result to export.");
    return writeImage(path, m_heatMap->renderToImage(size));
}

QString ResultsPanel::exportChartPng(const QString& path, const QSize& size) const
{
    if (!m_result)
        return tr("There is no result to export.");
    return writeImage(path, m_chart->renderToImage(size));
}

void ResultsPanel::chooseAndExport(int what)
{
    QString title, name, filter;
    switch (what) {
    case ExportJson:
        title = tr("Save result");
        name = QStringLiteral("result.json");
        filter = tr("Result files (*.json)");
        break;
    case ExportCsv:
        title = tr("Export start poses");
        name = QStringLiteral("start_poses.csv");
        filter = tr("CSV files (*.csv)");
        break;
    case ExportHeatMap:
        title = tr("Export heat map");
        name = QStringLiteral("heat_map.png");
        filter = tr("PNG images (*.png)");
        break;
    default:
        title = tr("Export chart");
        name = QStringLiteral("penalty_chart.png");
        filter = tr("PNG images (*.png)");
        break;
    }
    const QString path = QFileDialog::getSaveFileName(this, title, QDir(m_lastFolder).filePath(name), filter);
    if (path.isEmpty())
        return;
    m_lastFolder = QFileInfo(path).absolutePath();
    QString error;
    switch (what) {
    case ExportJson: error = exportResultJson(path); break;
    case ExportCsv: error = exportStartPosesCsv(path); break;
    case ExportHeatMap: error = exportHeatMapPng(path); break;
    default: error = exportChartPng(path); break;
    }
    if (!error.isEmpty())
        QMessageBox::warning(this, title, error);
}

} // namespace dexplan::ui

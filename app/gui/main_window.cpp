#include "app/gui/main_window.h"

#include "app/gui/preferences_dialog.h"
#include "app/gui/settings.h"
#include "core/kinematics/finger_kinematics.h"
#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "widgets/editors/load_editor.h"
#include "widgets/editors/motion_editor.h"
#include "widgets/editors/task_commands.h"
#include "widgets/editors/task_document.h"
#include "widgets/editors/task_panel.h"
#include "widgets/jobs/planning_job.h"
#include "widgets/results/results_panel.h"
#include "widgets/results/via_point_table_model.h"
#include "widgets/scene/task_scene.h"
#include "widgets/viewer/viewport.h"

#include <Inventor/nodes/SoSeparator.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cstdio>

namespace dexplan::app {
namespace {

constexpr int kMaxRecentFiles = 8;

QString shortPath(const QString& file)
{
    return QDir::toNativeSeparators(file);
}

// The "format" field of a JSON file, read cheaply (first few kilobytes) to tell tasks from profiles.
QString jsonFormat(const QString& file)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QByteArray head = f.read(4096);
    if (head.contains("dexplan-task"))
        return QStringLiteral("task");
    if (head.contains("dexplan-hand-profile"))
        return QStringLiteral("profile");
    return {};
}

bool isMeshFile(const QString& file)
{
    const QString suffix = QFileInfo(file).suffix().toLower();
    return suffix == QLatin1String("stl") || suffix == QLatin1String("obj") || suffix == QLatin1String("ply")
        || suffix == QLatin1String("dae") || suffix == QLatin1String("off");
}

// A profile beside a URDF that names it.
QString profileForUrdf(const QString& urdf)
{
    const QFileInfo info(urdf);
    const QDir dir = info.dir();
    for (const QFileInfo& candidate : dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files)) {
        QFile f(candidate.absoluteFilePath());
        if (!f.open(QIODevice::ReadOnly))
            continue;
        const QByteArray text = f.read(65536);
        if (text.contains("dexplan-hand-profile") && text.contains(info.fileName().toUtf8()))
            return candidate.absoluteFilePath();
    }
    return {};
}

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("MainWindow"));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);

    m_document = new ui::TaskDocument(this);
    m_job = new ui::PlanningJob(this);
    m_viewport = new ui::Viewport;
    m_viewport->setStatusTip(tr("Left drag: orbit; middle or Shift+left drag: pan; wheel: zoom; Ctrl+click: add a waypoint"));
    m_scene = new ui::TaskScene(this);
    m_viewport->setSceneGraph(m_scene->root());
    setCentralWidget(m_viewport);

    // Connected before the docks are made, so the scene has the new models before any panel
    // reacts to them.
    connect(m_document, &ui::TaskDocument::documentReset, this, &MainWindow::onDocumentReset);
    connect(m_document, &ui::TaskDocument::modelsChanged, this, &MainWindow::onModelsChanged);
    connect(m_document, &ui::TaskDocument::changed, this,
            [this](ui::TaskParts parts) { onTaskChanged(unsigned(parts.toInt())); });

    createActions();
    createDocks();
    createMenus();

    m_statusCoordinates = new QLabel;
    m_statusCoordinates->setMinimumWidth(260);
    statusBar()->addPermanentWidget(m_statusCoordinates);
    m_progress = new QProgressBar;
    m_progress->setMaximumWidth(220);
    m_progress->setRange(0, 1000);
    m_progress->setVisible(false);
    statusBar()->addPermanentWidget(m_progress);

    connect(m_document, &ui::TaskDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);

    connect(m_viewport, &ui::Viewport::picked, this, &MainWindow::onPicked);
    connect(m_viewport, &ui::Viewport::pickedNothing, this, &MainWindow::onPickedNothing);
    connect(m_viewport, &ui::Viewport::hovered, this, &MainWindow::onHovered);

    connect(m_scene, &ui::TaskScene::waypointMoved, this, [this](int index, const Vec3& dp) {
        const auto& waypoints = m_document->task().waypoints;
        if (index < 0 || index >= int(waypoints.size()))
            return;
        Motion w = waypoints[std::size_t(index)];
        w.dp = dp;
        if (m_document->task().planar())
            w.dp.z() = 0.0;
        if (w.dp == waypoints[std::size_t(index)].dp)
            return;
        m_document->undoStack()->push(new ui::SetWaypointCommand(m_document, index, w));
        m_motionEditor->setCurrentWaypoint(index);
    });
    connect(m_scene, &ui::TaskScene::waypointDragging, this, [this](int index, const Vec3& dp) {
        statusBar()->showMessage(tr("Waypoint %1: Δ = (%2, %3, %4) mm")
                                     .arg(index + 1)
                                     .arg(dp.x() * 1000.0, 0, 'f', 1)
                                     .arg(dp.y() * 1000.0, 0, 'f', 1)
                                     .arg(dp.z() * 1000.0, 0, 'f', 1), 2000);
    });
    connect(m_scene, &ui::TaskScene::forceMoved, this, [this](const Vec3& total) {
        const Task& task = m_document->task();
        ui::Load load = ui::loadOf(task);
        const double mass = m_document->object() ? m_document->object()->mass() : 0.0;
        load.force = total - (task.externalForce(mass) - task.forceExt);
        if (task.planar())
            load.force.z() = task.forceExt.z();
        if (load == ui::loadOf(task))
            return;
        m_document->undoStack()->push(new ui::SetLoadCommand(m_document, load));
    });

    connect(m_job, &ui::PlanningJob::progress, this, [this](const QString& stage, double fraction, double secondsLeft) {
        m_progress->setValue(int(fraction * 1000.0));
        m_progress->setFormat(stage + QStringLiteral(" %p%"));
        QString text = stage;
        if (secondsLeft >= 0)
            text += tr(", about %1 s left").arg(int(secondsLeft + 0.5));
        statusBar()->showMessage(text);
    });
    connect(m_job, &ui::PlanningJob::finished, this,
            [this](std::shared_ptr<const PlanResult> result) { onPlanFinished(std::move(result), false); });
    connect(m_job, &ui::PlanningJob::cancelled, this,
            [this](std::shared_ptr<const PlanResult> result) { onPlanFinished(std::move(result), true); });
    connect(m_job, &ui::PlanningJob::failed, this, [this](const QString& message) {
        m_progress->setVisible(false);
        updateActions();
        m_discardRunningResult = false;
        statusBar()->showMessage(tr("Planning failed"), 5000);
        if (m_quiet)
            std::fprintf(stderr, "dexplan: %s\n", qPrintable(message));
        else
            QMessageBox::warning(this, tr("Planning failed"), message);
        emit planningEnded();
    });

    connect(m_taskPanel, &ui::TaskPanel::pickContactRequested, this, &MainWindow::beginContactPick);
    connect(m_taskPanel, &ui::TaskPanel::currentGraspChanged, this, [this](int grasp) {
        m_scene->setSelectedGrasp(grasp);
        updateDesignView();
    });
    connect(m_taskPanel, &ui::TaskPanel::currentStartPoseChanged, this, [this] { updateDesignView(); });

    connect(m_results, &ui::ResultsPanel::candidateSelected, this, [this](int candidate) { showCandidate(candidate, 0); });
    connect(m_results, &ui::ResultsPanel::viaPointSelected, this,
            [this](int candidate, int via) { showCandidate(candidate, via); });
    connect(m_results, &ui::ResultsPanel::startPoseSelected, this, [this](int pose) {
        if (!m_result || pose < 0 || pose >= int(m_result->poses.size()))
            return;
        const int best = m_result->poses[std::size_t(pose)].bestCandidate;
        if (best >= 0) {
            showCandidate(best, 0);
        } else {
            showCandidate(-1, 0);
            m_scene->setObjectPose(m_result->poses[std::size_t(pose)].X_HO);
        }
    });

    m_playTimer = new QTimer(this);
    m_playTimer->setInterval(250);
    connect(m_playTimer, &QTimer::timeout, this, [this] {
        if (m_viaSlider->value() >= m_viaSlider->maximum())
            m_viaSlider->setValue(0);
        else
            m_viaSlider->setValue(m_viaSlider->value() + 1);
    });

    readSettings();
    m_document->reset(ui::TaskDocument::defaultTask());
    updateActions();
    updateTitle();
}

MainWindow::~MainWindow()
{
    m_job->cancel();
}

// --- actions and menus -------------------------------------------------------------------------

void MainWindow::createActions()
{
    auto make = [this](const QString& text, const QKeySequence& key, const QString& tip) {
        auto* action = new QAction(text, this);
        if (!key.isEmpty())
            action->setShortcut(key);
        action->setStatusTip(tip);
        action->setToolTip(key.isEmpty() ? text : QStringLiteral("%1 (%2)").arg(QString(text).remove(QLatin1Char('&')),
                                                                                 key.toString(QKeySequence::NativeText)));
        return action;
    };
    m_newAction = make(tr("&New"), QKeySequence::New, tr("Start a new task"));
    m_openAction = make(tr("&Open…"), QKeySequence::Open, tr("Open a task file"));
    m_saveAction = make(tr("&Save"), QKeySequence::Save, tr("Save the task"));
    m_saveAsAction = make(tr("Save &As…"), QKeySequence::SaveAs, tr("Save the task under a new name"));
    m_exportAction = make(tr("&Export View Image…"), QKeySequence(tr("Ctrl+E")), tr("Save the 3-D view as an image"));
    m_quitAction = make(tr("&Quit"), QKeySequence::Quit, tr("Quit Dexplan"));
    m_quitAction->setMenuRole(QAction::QuitRole);

    m_undoAction = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_undoAction->setStatusTip(tr("Undo the last edit"));
    m_redoAction = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    m_redoAction->setShortcut(QKeySequence::Redo);
    m_redoAction->setStatusTip(tr("Redo the edit undone last"));
    m_deleteWaypointAction = make(tr("&Delete Waypoint"), QKeySequence::Delete, tr("Delete the selected waypoint"));
    m_deleteWaypointAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);

    m_fitAction = make(tr("&Fit All"), QKeySequence(tr("F")), tr("Show the whole scene"));
    m_frontAction = make(tr("F&ront"), QKeySequence(tr("1")), tr("Look along +y"));
    m_sideAction = make(tr("&Side"), QKeySequence(tr("2")), tr("Look along −x"));
    m_topAction = make(tr("&Top"), QKeySequence(tr("3")), tr("Look down −z"));
    m_isoAction = make(tr("&Isometric"), QKeySequence(tr("4")), tr("Look from an oblique corner"));
    m_planarAction = make(tr("&2-D Mode"), QKeySequence(tr("5")), tr("Orthographic view of the x–y plane, rotation locked"));
    m_planarAction->setCheckable(true);
    m_shellAction = make(tr("Point &Shell"), QKeySequence(tr("S")), tr("Show the object's point shell with its inward normals"));
    m_workspaceAction = make(tr("&Workspace"), QKeySequence(tr("W")), tr("Show where each used fingertip can reach"));
    m_conesAction = make(tr("Friction &Cones"), QKeySequence(tr("C")), tr("Show the friction cones at the contacts"));
    m_ghostsAction = make(tr("&Waypoint Ghosts"), QKeySequence(tr("G")), tr("Show the object at each waypoint"));
    m_markersAction = make(tr("Result &Markers"), QKeySequence(tr("M")), tr("Show the planned start poses coloured by penalty"));
    m_seeThroughAction = make(tr("See-&Through Object"), QKeySequence(tr("X")),
                              tr("Draw the object translucent; clicks reach waypoints and arrows inside it"));
    for (QAction* a : {m_shellAction, m_workspaceAction, m_conesAction, m_ghostsAction, m_markersAction, m_seeThroughAction})
        a->setCheckable(true);
    m_conesAction->setChecked(true);
    m_ghostsAction->setChecked(true);
    m_markersAction->setChecked(true);

    m_planAction = make(tr("&Plan"), QKeySequence(tr("Ctrl+R")), tr("Plan the task: search start poses and grasps"));
    m_cancelAction = make(tr("&Cancel"), QKeySequence(tr("Esc")), tr("Stop planning and keep what was found"));
    m_preferencesAction = make(tr("&Preferences…"), QKeySequence::Preferences, tr("Language and planner settings"));
    m_preferencesAction->setMenuRole(QAction::PreferencesRole);
    m_aboutAction = make(tr("&About Dexplan"), {}, tr("About this program"));
    m_aboutAction->setMenuRole(QAction::AboutRole);

    connect(m_newAction, &QAction::triggered, this, &MainWindow::newTask);
    connect(m_openAction, &QAction::triggered, this, &MainWindow::open);
    connect(m_saveAction, &QAction::triggered, this, &MainWindow::save);
    connect(m_saveAsAction, &QAction::triggered, this, &MainWindow::saveAs);
    connect(m_exportAction, &QAction::triggered, this, &MainWindow::exportViewImage);
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);
    connect(m_fitAction, &QAction::triggered, m_viewport, &ui::Viewport::fitAll);
    connect(m_frontAction, &QAction::triggered, this, [this] { m_viewport->setStandardView(ui::Viewport::StandardView::Front); });
    connect(m_sideAction, &QAction::triggered, this, [this] { m_viewport->setStandardView(ui::Viewport::StandardView::Right); });
    connect(m_topAction, &QAction::triggered, this, [this] { m_viewport->setStandardView(ui::Viewport::StandardView::Top); });
    connect(m_isoAction, &QAction::triggered, this, [this] { m_viewport->setStandardView(ui::Viewport::StandardView::Iso); });
    connect(m_planarAction, &QAction::toggled, this, [this](bool on) {
        m_viewport->setPlanarMode(on);
        if (!on)
            m_viewport->setStandardView(ui::Viewport::StandardView::Iso);
    });
    connect(m_viewport, &ui::Viewport::cameraChanged, this, [this] {
        const QSignalBlocker block(m_planarAction);
        m_planarAction->setChecked(m_viewport->planarMode());
    });
    for (QAction* a : {m_shellAction, m_conesAction, m_ghostsAction, m_markersAction, m_seeThroughAction})
        connect(a, &QAction::toggled, this, &MainWindow::applyLayers);
    connect(m_workspaceAction, &QAction::toggled, this, [this](bool on) {
        applyLayers();
        if (on)
            requestWorkspace();
    });
    connect(m_planAction, &QAction::triggered, this, &MainWindow::startPlanning);
    connect(m_cancelAction, &QAction::triggered, this, &MainWindow::cancelPlanning);
    // Esc also ends placing a contact; an action of the view's own so it works while not planning.
    m_cancelPickAction = new QAction(tr("Cancel Contact Placement"), this);
    m_cancelPickAction->setShortcut(QKeySequence(Qt::Key_Escape));
    m_cancelPickAction->setShortcutContext(Qt::WidgetShortcut);
    m_cancelPickAction->setEnabled(false);
    connect(m_cancelPickAction, &QAction::triggered, this, &MainWindow::cancelPlanning);
    connect(m_preferencesAction, &QAction::triggered, this, &MainWindow::showPreferences);
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::showAbout);
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_newAction);
    file->addAction(m_openAction);
    m_sampleMenu = file->addMenu(tr("Open &Sample"));
    m_recentMenu = file->addMenu(tr("Recent &Files"));
    file->addSeparator();
    file->addAction(m_saveAction);
    file->addAction(m_saveAsAction);
    file->addSeparator();
    file->addAction(m_exportAction);
    file->addSeparator();
    file->addAction(m_preferencesAction);
    file->addSeparator();
    file->addAction(m_quitAction);
    updateSampleMenu();
    updateRecentMenu();

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    QAction* addWaypoint = edit->addAction(tr("&Add Waypoint"));
    addWaypoint->setStatusTip(tr("Append a waypoint continuing the path"));
    connect(addWaypoint, &QAction::triggered, m_motionEditor, &ui::MotionEditor::addWaypoint);
    edit->addAction(m_deleteWaypointAction);
    QAction* addGrasp = edit->addAction(tr("Add &Grasp"));
    addGrasp->setStatusTip(tr("Add a candidate grasp and pick its contacts on the object"));
    connect(addGrasp, &QAction::triggered, m_taskPanel, &ui::TaskPanel::addGrasp);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(m_fitAction);
    view->addSeparator();
    view->addAction(m_frontAction);
    view->addAction(m_sideAction);
    view->addAction(m_topAction);
    view->addAction(m_isoAction);
    view->addAction(m_planarAction);
    view->addSeparator();
    view->addAction(m_shellAction);
    view->addAction(m_workspaceAction);
    view->addAction(m_conesAction);
    view->addAction(m_ghostsAction);
    view->addAction(m_markersAction);
    view->addAction(m_seeThroughAction);
    view->addSeparator();
    QMenu* panels = view->addMenu(tr("&Panels"));
    for (QDockWidget* dock : {m_taskDock, m_motionDock, m_resultsDock, m_historyDock})
        panels->addAction(dock->toggleViewAction());

    QMenu* plan = menuBar()->addMenu(tr("&Plan"));
    plan->addAction(m_planAction);
    plan->addAction(m_cancelAction);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_aboutAction);

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("MainToolBar"));
    tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
    tools->addAction(m_openAction);
    tools->addAction(m_saveAction);
    tools->addSeparator();
    tools->addAction(m_undoAction);
    tools->addAction(m_redoAction);
    tools->addSeparator();
    tools->addAction(m_planAction);
    tools->addAction(m_cancelAction);
    if (auto* button = qobject_cast<QToolButton*>(tools->widgetForAction(m_planAction))) {
        QFont bold = button->font();
        bold.setBold(true);
        button->setFont(bold);
    }
    tools->addSeparator();
    tools->addAction(m_fitAction);
    tools->addAction(m_planarAction);
    tools->addAction(m_isoAction);
    tools->addSeparator();
    tools->addAction(m_shellAction);
    tools->addAction(m_workspaceAction);
    tools->addAction(m_conesAction);
    tools->addSeparator();
    tools->addWidget(new QLabel(tr("Via point ")));
    m_viaSlider = new QSlider(Qt::Horizontal);
    m_viaSlider->setMaximumWidth(160);
    m_viaSlider->setEnabled(false);
    m_viaSlider->setToolTip(tr("Via point of the candidate shown"));
    m_viaSlider->setStatusTip(tr("Step the shown candidate along its motion"));
    tools->addWidget(m_viaSlider);
    m_playButton = new QToolButton;
    m_playButton->setText(tr("Play"));
    m_playButton->setCheckable(true);
    m_playButton->setEnabled(false);
    m_playButton->setStatusTip(tr("Animate the shown candidate along its motion"));
    tools->addWidget(m_playButton);
    connect(m_viaSlider, &QSlider::valueChanged, this, [this](int via) {
        if (m_shownCandidate >= 0)
            showCandidate(m_shownCandidate, via);
    });
    connect(m_playButton, &QToolButton::toggled, this, [this](bool on) {
        if (on)
            m_playTimer->start();
        else
            m_playTimer->stop();
    });
}

void MainWindow::createDocks()
{
    auto makeDock = [this](const QString& title, const QString& name, QWidget* widget, Qt::DockWidgetArea area) {
        auto* dock = new QDockWidget(title, this);
        dock->setObjectName(name);
        dock->setWidget(widget);
        addDockWidget(area, dock);
        return dock;
    };
    m_taskPanel = new ui::TaskPanel(m_document);
    auto* taskScroll = new QScrollArea;
    taskScroll->setWidget(m_taskPanel);
    taskScroll->setWidgetResizable(true);
    taskScroll->setFrameShape(QFrame::NoFrame);
    taskScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // As wide as the panel needs, so that nothing is cut off (see eventFilter); it scrolls vertically only.
    m_taskPanel->installEventFilter(this);
    m_taskDock = makeDock(tr("Task"), QStringLiteral("TaskDock"), taskScroll, Qt::LeftDockWidgetArea);

    auto* motion = new QWidget;
    auto* motionLayout = new QVBoxLayout(motion);
    motionLayout->setContentsMargins(0, 0, 0, 0);
    m_motionEditor = new ui::MotionEditor(m_document);
    m_loadEditor = new ui::LoadEditor(m_document);
    motionLayout->addWidget(m_motionEditor, 1);
    motionLayout->addWidget(m_loadEditor);
    m_motionDock = makeDock(tr("Motion and Load"), QStringLiteral("MotionDock"), motion, Qt::LeftDockWidgetArea);
    m_motionEditor->addAction(m_deleteWaypointAction);
    connect(m_deleteWaypointAction, &QAction::triggered, m_motionEditor, &ui::MotionEditor::removeWaypoint);
    m_viewport->addAction(m_deleteWaypointAction);
    m_viewport->addAction(m_cancelPickAction);

    auto* history = new QUndoView(m_document->undoStack());
    history->setEmptyLabel(tr("<opened>"));
    m_historyDock = makeDock(tr("History"), QStringLiteral("HistoryDock"), history, Qt::LeftDockWidgetArea);
    tabifyDockWidget(m_taskDock, m_motionDock);
    tabifyDockWidget(m_motionDock, m_historyDock);
    m_taskDock->raise();

    m_results = new ui::ResultsPanel;
    // In a scroll area so that the dock can be made low; the panel keeps its full layout inside.
    auto* resultsScroll = new QScrollArea;
    resultsScroll->setWidget(m_results);
    resultsScroll->setWidgetResizable(true);
    resultsScroll->setFrameShape(QFrame::NoFrame);
    m_resultsDock = makeDock(tr("Results"), QStringLiteral("ResultsDock"), resultsScroll, Qt::BottomDockWidgetArea);
    // The task column runs the full height; results sit under the view.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_taskPanel && event->type() == QEvent::LayoutRequest) {
        // The panel's needs change with the task (hand, problem): keep its dock wide enough.
        auto* scroll = static_cast<QScrollArea*>(m_taskDock->widget());
        const int needed = m_taskPanel->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width() + 6;
        if (scroll->minimumWidth() < needed)
            scroll->setMinimumWidth(needed);
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::showEvent(QShowEvent* event)
{
    QMainWindow::showEvent(event);
    if (m_layoutPending) {
        // First show without a saved layout: a large view, the results low.
        m_layoutPending = false;
        QTimer::singleShot(0, this, [this] {
            resizeDocks({m_resultsDock}, {std::max(200, height() * 3 / 10)}, Qt::Vertical);
            resizeDocks({m_taskDock}, {m_taskDock->widget()->minimumWidth()}, Qt::Horizontal);
        });
    }
}

void MainWindow::applyLayers()
{
    ui::SceneLayers layers = m_scene->layers();
    layers.pointShell = m_shellAction->isChecked();
    layers.workspace = m_workspaceAction->isChecked();
    layers.frictionCones = m_conesAction->isChecked();
    layers.ghosts = m_ghostsAction->isChecked();
    layers.markers = m_markersAction->isChecked();
    layers.seeThrough = m_seeThroughAction->isChecked();
    m_scene->setLayers(layers);
    // A see-through object lets clicks through, except while a contact is being placed on it.
    m_scene->setObjectPickable(!layers.seeThrough || !m_pickFinger.isEmpty());
}

void MainWindow::updateActions()
{
    const bool running = m_job->isRunning();
    const bool ready = m_document->hand() && m_document->object();
    m_planAction->setEnabled(!running && ready);
    m_cancelAction->setEnabled(running);
    m_newAction->setEnabled(!running);
    m_openAction->setEnabled(!running);
    m_sampleMenu->setEnabled(!running);
    m_recentMenu->setEnabled(!running);
}

void MainWindow::updateTitle()
{
    const auto& file = m_document->filePath();
    const QString name = file.empty() ? tr("Untitled") : QString::fromStdString(file.filename().string());
    setWindowTitle(tr("%1[*] — Dexplan").arg(name));
    setWindowModified(m_document->isModified());
}

// --- settings ----------------------------------------------------------------------------------

void MainWindow::readSettings()
{
    QSettings settings;
    if (!restoreGeometry(settings.value(settings::kGeometry).toByteArray()))
        resize(1280, 800);
    m_layoutPending = !restoreState(settings.value(settings::kWindowState).toByteArray());
    m_shellAction->setChecked(settings.value(settings::kShowShell, false).toBool());
    m_conesAction->setChecked(settings.value(settings::kShowCones, true).toBool());
    m_ghostsAction->setChecked(settings.value(settings::kShowGhosts, true).toBool());
    m_markersAction->setChecked(settings.value(settings::kShowMarkers, true).toBool());
    applyLayers();
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue(settings::kGeometry, saveGeometry());
    settings.setValue(settings::kWindowState, saveState());
    settings.setValue(settings::kShowShell, m_shellAction->isChecked());
    settings.setValue(settings::kShowCones, m_conesAction->isChecked());
    settings.setValue(settings::kShowGhosts, m_ghostsAction->isChecked());
    settings.setValue(settings::kShowMarkers, m_markersAction->isChecked());
}

void MainWindow::addRecentFile(const QString& file)
{
    QSettings settings;
    QStringList files = settings.value(settings::kRecentFiles).toStringList();
    const QString absolute = QFileInfo(file).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    settings.setValue(settings::kRecentFiles, files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = QSettings().value(settings::kRecentFiles).toStringList();
    int n = 0;
    for (const QString& file : files) {
        if (!QFileInfo::exists(file))
            continue;
        ++n;
        QAction* action = m_recentMenu->addAction(QStringLiteral("&%1 %2").arg(n).arg(QFileInfo(file).fileName()));
        action->setStatusTip(shortPath(file));
        connect(action, &QAction::triggered, this, [this, file] {
            if (maybeSave())
                openFile(file);
        });
    }
    if (n == 0) {
        QAction* none = m_recentMenu->addAction(tr("(none)"));
        none->setEnabled(false);
    } else {
        m_recentMenu->addSeparator();
        QAction* clear = m_recentMenu->addAction(tr("&Clear List"));
        connect(clear, &QAction::triggered, this, [this] {
            QSettings().remove(settings::kRecentFiles);
            updateRecentMenu();
        });
    }
}

QStringList MainWindow::sampleFolders()
{
    QStringList candidates;
    const QString exe = QCoreApplication::applicationDirPath();
    // The source tree's samples (a build folder runs from build/<preset>/app), then an install.
    candidates << QDir(exe).absoluteFilePath(QStringLiteral("../../../samples"))
               << QDir(exe).absoluteFilePath(QStringLiteral("../share/dexplan/samples"))
               << QStringLiteral(DEXPLAN_SAMPLES_DIR);
    QStringList folders;
    for (const QString& c : candidates) {
        const QString clean = QDir::cleanPath(c);
        if (QFileInfo(clean + QStringLiteral("/tasks")).isDir() && !folders.contains(clean))
            folders << clean;
    }
    return folders;
}

void MainWindow::updateSampleMenu()
{
    m_sampleMenu->clear();
    const QStringList folders = sampleFolders();
    if (!folders.isEmpty()) {
        const QDir tasks(folders.front() + QStringLiteral("/tasks"));
        for (const QFileInfo& info : tasks.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
            QAction* action = m_sampleMenu->addAction(info.completeBaseName());
            action->setStatusTip(shortPath(info.absoluteFilePath()));
            const QString file = info.absoluteFilePath();
            connect(action, &QAction::triggered, this, [this, file] {
                if (maybeSave())
                    openFile(file);
            });
        }
    }
    if (m_sampleMenu->isEmpty()) {
        QAction* none = m_sampleMenu->addAction(tr("(no samples found)"));
        none->setEnabled(false);
    }
}

// --- files -------------------------------------------------------------------------------------

bool MainWindow::maybeSave()
{
    if (!m_document->isModified())
        return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
                                             tr("The task has unsaved changes. Save them first?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                             QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newTask()
{
    if (!maybeSave())
        return;
    Task task = ui::TaskDocument::defaultTask();
    const QStringList folders = sampleFolders();
    if (!folders.isEmpty()) {
        const QString profile = folders.front() + QStringLiteral("/hands/planar2d/planar2d.profile.json");
        if (QFileInfo::exists(profile)) {
            task.handProfile = profile.toStdString();
            task.fingers = {"left", "right"};
            task.declaredPlanar = true;
            task.object.kind = ObjectKind::Rectangle;
            task.object.size = Vec3(0.5, 1.0, 0.05);
            task.object.mass = 0.05;
            task.coneEdges = 2;
            task.startPoses = {makePose(Vec3(0, 1, 0))};
        }
    }
    if (m_job->isRunning()) {
        m_discardRunningResult = true;
        m_job->cancel();
    }
    setResult(nullptr);
    m_fitPending = true;
    m_document->reset(task);
    statusBar()->showMessage(tr("New task: choose the hand and the object in the Task panel, or drop files on the window"), 8000);
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    QString start = QFileInfo(QString::fromStdString(m_document->filePath().string())).absolutePath();
    if (m_document->filePath().empty() && !sampleFolders().isEmpty())
        start = sampleFolders().front() + QStringLiteral("/tasks");
    const QString file = QFileDialog::getOpenFileName(this, tr("Open task"), start, tr("Task files (*.json);;All files (*)"));
    if (!file.isEmpty())
        openFile(file);
}

bool MainWindow::openFile(const QString& file, bool quiet)
{
    if (m_job->isRunning()) {
        // What the stopped run hands back belongs to the task being closed.
        m_discardRunningResult = true;
        m_job->cancel();
    }
    auto task = readTask(file.toStdString());
    if (!task) {
        if (!quiet)
            QMessageBox::warning(this, tr("Cannot open task"),
                                 tr("Cannot open %1:\n%2").arg(shortPath(file), QString::fromStdString(task.error().toString())));
        return false;
    }
    setResult(nullptr);
    m_fitPending = true;
    m_document->reset(*task, file.toStdString());
    addRecentFile(file);
    if (!m_document->modelErrors().isEmpty()) {
        if (!quiet)
            QMessageBox::warning(this, tr("Task opened with problems"), m_document->modelErrors());
    } else {
        statusBar()->showMessage(tr("Opened %1 — press Plan (Ctrl+R) to plan it").arg(QFileInfo(file).fileName()), 8000);
    }
    return true;
}

bool MainWindow::save()
{
    if (m_document->filePath().empty())
        return saveAs();
    return saveTo(QString::fromStdString(m_document->filePath().string()));
}

bool MainWindow::saveAs()
{
    QString start = QString::fromStdString(m_document->filePath().string());
    if (start.isEmpty())
        start = QDir::home().filePath(QString::fromStdString(m_document->task().name) + QStringLiteral(".json"));
    QString file = QFileDialog::getSaveFileName(this, tr("Save task"), start, tr("Task files (*.json)"));
    if (file.isEmpty())
        return false;
    if (QFileInfo(file).suffix().isEmpty())
        file += QStringLiteral(".json");
    return saveTo(file);
}

bool MainWindow::saveTo(const QString& file, bool quiet)
{
    if (auto saved = m_document->save(file.toStdString()); !saved) {
        if (!quiet)
            QMessageBox::warning(this, tr("Cannot save task"),
                                 tr("Cannot save %1:\n%2").arg(shortPath(file), QString::fromStdString(saved.error().toString())));
        return false;
    }
    addRecentFile(file);
    statusBar()->showMessage(tr("Saved %1").arg(shortPath(file)), 4000);
    return true;
}

void MainWindow::exportViewImage()
{
    const QString start = QDir::home().filePath(QString::fromStdString(m_document->task().name) + QStringLiteral(".png"));
    const QString file = QFileDialog::getSaveFileName(this, tr("Export view image"), start, tr("Images (*.png *.jpg)"));
    if (file.isEmpty())
        return;
    const QImage image = m_viewport->grabImage();
    if (image.isNull() || !image.save(file)) {
        QMessageBox::warning(this, tr("Cannot export the view"), tr("Cannot write %1.").arg(shortPath(file)));
        return;
    }
    statusBar()->showMessage(tr("Saved the view to %1").arg(shortPath(file)), 4000);
}

void MainWindow::setResultsHeight(int pixels)
{
    m_resultsDock->show();
    resizeDocks({m_resultsDock}, {pixels}, Qt::Vertical);
}

QImage MainWindow::grabWindow()
{
    return grab().toImage();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    m_job->cancel();
    writeSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (!event->mimeData()->hasUrls())
        return;
    for (const QUrl& url : event->mimeData()->urls()) {
        const QString file = url.toLocalFile();
        const QString suffix = QFileInfo(file).suffix().toLower();
        if (suffix == QLatin1String("json") || suffix == QLatin1String("urdf") || isMeshFile(file)) {
            event->acceptProposedAction();
            return;
        }
    }
}

void MainWindow::dropEvent(QDropEvent* event)
{
    QStringList files;
    for (const QUrl& url : event->mimeData()->urls())
        files << url.toLocalFile();
    event->acceptProposedAction();
    openDroppedFiles(files);
}

void MainWindow::openDroppedFiles(const QStringList& files)
{
    for (const QString& file : files)
        openDropped(file);
}

void MainWindow::openDropped(const QString& file)
{
    const QString suffix = QFileInfo(file).suffix().toLower();
    QString profile;
    if (suffix == QLatin1String("json")) {
        const QString format = jsonFormat(file);
        if (format == QLatin1String("task")) {
            if (maybeSave())
                openFile(file);
            return;
        }
        if (format == QLatin1String("profile"))
            profile = file;
    } else if (suffix == QLatin1String("urdf")) {
        profile = profileForUrdf(file);
        if (profile.isEmpty()) {
            QMessageBox::information(this, tr("Hand profile needed"),
                                     tr("%1 is a URDF without a hand profile beside it. A hand profile names the "
                                        "fingers, their tip links and fingertip spheres; write one next to the URDF "
                                        "(see docs/hand-profile.md) and drop that instead.")
                                         .arg(QFileInfo(file).fileName()));
            return;
        }
    } else if (isMeshFile(file)) {
        ObjectSpec spec = m_document->task().object;
        spec.kind = ObjectKind::Mesh;
        spec.mesh = file.toStdString();
        m_document->undoStack()->push(new ui::SetObjectCommand(m_document, spec));
        if (!m_document->object())
            QMessageBox::warning(this, tr("Cannot use the mesh"), m_document->modelErrors());
        else
            statusBar()->showMessage(tr("Object: %1").arg(QFileInfo(file).fileName()), 4000);
        m_fitPending = true;
        return;
    }
    if (profile.isEmpty()) {
        QMessageBox::information(this, tr("Unknown file"), tr("%1 is neither a task, a hand profile, a URDF nor a mesh.")
                                                               .arg(QFileInfo(file).fileName()));
        return;
    }
    auto choice = ui::handChoiceFor(profile.toStdString(), m_document->task().fingers);
    if (!choice) {
        QMessageBox::warning(this, tr("Cannot use the hand"), QString::fromStdString(choice.error().toString()));
        return;
    }
    m_document->undoStack()->push(new ui::SetHandCommand(m_document, *choice));
    m_fitPending = true;
    statusBar()->showMessage(tr("Hand: %1").arg(QFileInfo(profile).fileName()), 4000);
}

// --- the scene ---------------------------------------------------------------------------------

void MainWindow::onDocumentReset()
{
    m_taskPanel->setCurrentGrasp(m_document->task().grasps.empty() ? -1 : 0);
}

void MainWindow::onModelsChanged()
{
    ui::HandSceneOptions options;
    options.skeleton = m_document->hand() && m_document->hand()->planar();
    options.usedFingers = m_document->usedFingerIndices();
    m_scene->setModels(m_document->sharedHand(), m_document->sharedObject(), options);
    m_scene->setWorkspace({});
    ++m_workspaceGeneration;
    if (m_workspaceAction->isChecked())
        requestWorkspace();
    updateActions();
}

void MainWindow::onTaskChanged(unsigned parts)
{
    if (parts & unsigned(ui::TaskPart::Fingers) && !(parts & unsigned(ui::TaskPart::Hand))) {
        // Dim the fingers not used any more.
        ui::HandSceneOptions options;
        options.skeleton = m_document->hand() && m_document->hand()->planar();
        options.usedFingers = m_document->usedFingerIndices();
        m_scene->setModels(m_document->sharedHand(), m_document->sharedObject(), options);
        ++m_workspaceGeneration;
        if (m_workspaceAction->isChecked())
            requestWorkspace();
    }
    if (m_shownCandidate >= 0 && !(parts == unsigned(ui::TaskPart::Info)))
        showCandidate(-1, 0);
    m_scene->setTask(m_document->task());
    updateDesignView();
    if (m_fitPending) {
        m_fitPending = false;
        const bool planar = m_document->task().planar();
        {
            const QSignalBlocker block(m_planarAction);
            m_planarAction->setChecked(planar);
        }
        if (planar)
            m_viewport->setPlanarMode(true);
        else
            m_viewport->setStandardView(ui::Viewport::StandardView::Iso);
        m_viewport->fitAll();
    }
    updateActions();
}

void MainWindow::updateDesignView()
{
    if (m_shownCandidate >= 0)
        return;
    const Task& task = m_document->task();
    Pose X = m_document->designPose();
    const int pose = m_taskPanel->currentStartPose();
    if (task.problem == 1 && pose >= 0 && pose < int(task.startPoses.size()))
        X = task.startPoses[std::size_t(pose)];
    m_scene->setObjectPose(X);

    // The hand reaching for the selected grasp where it can (IK from the joint-range middle).
    const HandModel* hand = m_document->hand();
    if (!hand)
        return;
    std::vector<Eigen::VectorXd> q(hand->fingers().size());
    const int g = m_taskPanel->currentGrasp();
    const ObjectModel* object = m_document->object();
    if (object && g >= 0 && g < int(task.grasps.size())) {
        for (const CandidateContact& contact : task.grasps[std::size_t(g)].contacts) {
            const int f = hand->fingerIndex(contact.finger);
            if (f < 0)
                continue;
            const Finger& finger = hand->fingers()[std::size_t(f)];
            Vec3 n_O = contact.normal.value_or(Vec3::Zero());
            if (!contact.normal && !object->shell().empty()) {
                std::size_t best = 0;
                for (std::size_t i = 1; i < object->shell().size(); ++i)
                    if ((object->shell().points[i] - contact.point).squaredNorm()
                        < (object->shell().points[best] - contact.point).squaredNorm())
                        best = i;
                n_O = object->shell().normals[best];
            }
            const Vec3 target = X * contact.point - finger.tipRadius * (X.linear() * n_O);
            const IkResult ik = solveFingertipIk(finger, target, finger.middle());
            if (ik.converged)
                q[std::size_t(f)] = ik.q;
        }
    }
    m_scene->setHandConfiguration(q);
}

void MainWindow::showCandidate(int candidate, int via)
{
    const bool valid = m_result && candidate >= 0 && candidate < int(m_result->candidates.size());
    if (!valid) {
        m_shownCandidate = -1;
        m_scene->showCandidate(nullptr, 0);
        m_scene->setEditable(true);
        m_viaSlider->setEnabled(false);
        m_playButton->setEnabled(false);
        m_playButton->setChecked(false);
        updateDesignView();
        return;
    }
    const CandidateResult& c = m_result->candidates[std::size_t(candidate)];
    const bool changed = candidate != m_shownCandidate;
    m_shownCandidate = candidate;
    m_scene->setEditable(false);
    if (c.startPose >= 0 && c.startPose < int(m_result->poses.size()))
        m_scene->setObjectPose(m_result->poses[std::size_t(c.startPose)].X_HO);
    m_scene->showCandidate(&c, via);
    const int count = int(c.via.size());
    m_viaSlider->setEnabled(count > 1);
    m_playButton->setEnabled(count > 1);
    if (changed || m_viaSlider->maximum() != std::max(0, count - 1)) {
        const QSignalBlocker block(m_viaSlider);
        m_viaSlider->setRange(0, std::max(0, count - 1));
    }
    {
        const QSignalBlocker block(m_viaSlider);
        m_viaSlider->setValue(via);
    }
    QString text = tr("Candidate %1 (grasp %2) at via point %3 of %4")
                       .arg(candidate + 1)
                       .arg(QString::fromStdString(c.name))
                       .arg(via + 1)
                       .arg(count);
    if (!c.valid())
        text += tr(": rejected (%1)").arg(QString::fromLatin1(rejectionId(c.rejection)));
    statusBar()->showMessage(text, 6000);
}

void MainWindow::onPicked(const ui::PickHit& hit, Qt::KeyboardModifiers modifiers)
{
    const Vec3 p(hit.point.x(), hit.point.y(), hit.point.z());
    const Vec3 n(hit.normal.x(), hit.normal.y(), hit.normal.z());
    if (!m_pickFinger.isEmpty()) {
        if (hit.tag == QLatin1String("object"))
            placeContact(p, n);
        else
            statusBar()->showMessage(tr("Click on the object to place the contact, or press Esc"), 4000);
        return;
    }
    if (modifiers & Qt::ControlModifier) {
        addWaypointAt(p);
        return;
    }
    if (hit.tag.startsWith(QLatin1String("waypoint_"))) {
        m_motionDock->raise();
        m_motionEditor->setCurrentWaypoint(hit.tag.mid(9).toInt());
    } else if (hit.tag == QLatin1String("marker") && m_result) {
        const int pose = m_scene->markerPose(hit.index);
        if (pose >= 0)
            m_results->selectStartPose(pose);
    } else if (hit.tag.startsWith(QLatin1String("start_"))) {
        m_taskDock->raise();
    }
}

void MainWindow::onPickedNothing(const QVector3D& point, Qt::KeyboardModifiers modifiers)
{
    if (!m_pickFinger.isEmpty()) {
        statusBar()->showMessage(tr("Click on the object to place the contact, or press Esc"), 4000);
        return;
    }
    if (modifiers & Qt::ControlModifier)
        addWaypointAt(Vec3(point.x(), point.y(), point.z()));
}

void MainWindow::onHovered(const QVector3D& point, const QString& tag)
{
    QString where = m_document->task().planar()
        ? tr("x %1, y %2 mm").arg(point.x() * 1000.0, 0, 'f', 1).arg(point.y() * 1000.0, 0, 'f', 1)
        : tr("x %1, y %2, z %3 mm").arg(point.x() * 1000.0, 0, 'f', 1).arg(point.y() * 1000.0, 0, 'f', 1).arg(point.z() * 1000.0, 0, 'f', 1);
    if (!tag.isEmpty())
        where += QStringLiteral("  [%1]").arg(tag);
    m_statusCoordinates->setText(where);
}

void MainWindow::addWaypointAt(const Vec3& point_H)
{
    if (m_shownCandidate >= 0)
        return;
    Motion w;
    w.dp = point_H - m_scene->objectPose().translation();
    if (m_document->task().planar())
        w.dp.z() = 0.0;
    if (!m_document->task().waypoints.empty())
        w.dR = m_document->task().waypoints.back().dR;
    const int index = int(m_document->task().waypoints.size());
    m_document->undoStack()->push(new ui::AddWaypointCommand(m_document, index, w));
    m_motionEditor->setCurrentWaypoint(index);
    statusBar()->showMessage(tr("Added waypoint %1").arg(index + 1), 3000);
}

void MainWindow::beginContactPick(int grasp, const QString& finger)
{
    m_pickGrasp = grasp;
    m_pickFinger = finger;
    m_viewport->setCursor(Qt::CrossCursor);
    m_cancelPickAction->setEnabled(true);
    applyLayers();
    statusBar()->showMessage(tr("Click on the object to place the contact of %1 (Esc cancels)").arg(finger));
    m_viewport->setFocus();
}

void MainWindow::endContactPick()
{
    m_pickGrasp = -1;
    m_pickFinger.clear();
    m_viewport->unsetCursor();
    m_cancelPickAction->setEnabled(false);
    applyLayers();
}

void MainWindow::placeContact(const Vec3& point_H, const Vec3& outwardNormal_H)
{
    const Task& task = m_document->task();
    const ObjectModel* object = m_document->object();
    if (!object || m_pickGrasp < 0 || m_pickGrasp >= int(task.grasps.size())) {
        endContactPick();
        return;
    }
    const Pose X = m_scene->objectPose();
    const Vec3 p_O = X.inverse() * point_H;
    CandidateContact contact;
    contact.finger = m_pickFinger.toStdString();
    const PointShell& shell = object->shell();
    if (task.planar() && !shell.empty()) {
        // In the plane the contact lies on the rectangle's sides: the nearest shell point in x–y.
        std::size_t best = 0;
        auto distance = [&](std::size_t i) { return (shell.points[i] - p_O).head<2>().squaredNorm(); };
        for (std::size_t i = 1; i < shell.size(); ++i)
            if (distance(i) < distance(best))
                best = i;
        contact.point = shell.points[best];
        contact.normal = shell.normals[best];
    } else {
        contact.point = p_O;
        contact.normal = -(X.linear().transpose() * outwardNormal_H).normalized();
    }
    const int grasp = m_pickGrasp;
    m_document->undoStack()->push(
        new ui::SetGraspCommand(m_document, grasp, ui::withContact(task.grasps[std::size_t(grasp)], contact)));
    statusBar()->showMessage(tr("Placed the contact of %1 at (%2, %3, %4) mm")
                                 .arg(m_pickFinger)
                                 .arg(contact.point.x() * 1000.0, 0, 'f', 1)
                                 .arg(contact.point.y() * 1000.0, 0, 'f', 1)
                                 .arg(contact.point.z() * 1000.0, 0, 'f', 1), 5000);
    endContactPick();
}

void MainWindow::requestWorkspace()
{
    const HandModel* hand = m_document->hand();
    if (!hand || m_workspaceLoading)
        return;
    std::vector<int> fingers = m_document->usedFingerIndices();
    if (fingers.empty())
        return;
    m_workspaceLoading = true;
    statusBar()->showMessage(tr("Building the workspace maps…"));
    auto shared = m_document->sharedHand();
    MapSettings settings;
    settings.voxelSize = m_document->task().mapResolution;
    const std::filesystem::path cache = ui::PlanningJob::defaultCacheDir().toStdString();
    const unsigned generation = m_workspaceGeneration;
    auto* watcher = new QFutureWatcher<std::vector<std::vector<Vec3>>>(this);
    connect(watcher, &QFutureWatcher<std::vector<std::vector<Vec3>>>::finished, this, [this, watcher, generation, shared] {
        watcher->deleteLater();
        m_workspaceLoading = false;
        if (generation != m_workspaceGeneration) {
            if (m_workspaceAction->isChecked())
                requestWorkspace();
            return;
        }
        m_scene->setWorkspace(watcher->result());
        statusBar()->showMessage(tr("Workspace shown"), 3000);
        emit workspaceShown();
    });
    watcher->setFuture(QtConcurrent::run([shared, fingers, settings, cache] {
        std::vector<std::vector<Vec3>> points(shared->fingers().size());
        if (!cache.empty())
            std::filesystem::create_directories(cache);
        auto maps = loadOrBuildHandMaps(*shared, fingers, settings, cache, 0, StopCondition(), {});
        if (maps)
            for (std::size_t k = 0; k < fingers.size() && k < maps->fingers().size(); ++k)
                points[std::size_t(fingers[k])] = maps->fingers()[k].voxelCenters();
        return points;
    }));
}

// --- planning ----------------------------------------------------------------------------------

bool MainWindow::startPlanning()
{
    if (m_job->isRunning())
        return false;
    if (!m_document->hand() || !m_document->object()) {
        if (!m_quiet)
            QMessageBox::warning(this, tr("Cannot plan"), m_document->modelErrors());
        return false;
    }
    PlanOptions options;
    options.threads = QSettings().value(settings::kThreads, 0).toInt();
    m_job->setOptions(options);
    if (!m_job->start(m_document->task(), m_document->filePath()))
        return false;
    m_discardRunningResult = false;
    m_progress->setValue(0);
    m_progress->setVisible(true);
    updateActions();
    statusBar()->showMessage(tr("Planning…"));
    return true;
}

void MainWindow::cancelPlanning()
{
    if (!m_pickFinger.isEmpty()) {
        endContactPick();
        statusBar()->showMessage(tr("Contact placement cancelled"), 3000);
        return;
    }
    if (m_job->isRunning())
        m_job->cancel();
}

void MainWindow::onPlanFinished(std::shared_ptr<const PlanResult> result, bool partial)
{
    m_progress->setVisible(false);
    updateActions();
    if (m_discardRunningResult) {
        m_discardRunningResult = false;
        statusBar()->showMessage(tr("Planning stopped"), 3000);
        emit planningEnded();
        return;
    }
    setResult(result);
    if (result) {
        int valid = 0;
        for (const StartPoseResult& pose : result->poses)
            valid += pose.set == PoseSet::XFinal ? 1 : 0;
        statusBar()->showMessage((partial ? tr("Planning stopped: partial result, ") : tr("Planned: "))
                                     + tr("%1 of %2 start poses have a valid grasp (%3 s)")
                                           .arg(valid)
                                           .arg(result->poses.size())
                                           .arg(result->elapsedSeconds, 0, 'f', 1), 10000);
        if (result->bestPose >= 0)
            m_results->selectStartPose(result->bestPose);
    }
    m_resultsDock->show();
    m_resultsDock->raise();
    emit planningEnded();
}

void MainWindow::setResult(std::shared_ptr<const PlanResult> result)
{
    m_result = std::move(result);
    showCandidate(-1, 0);
    if (m_result && m_document->hand())
        m_results->setTorqueLimits(ui::ViaPointTableModel::torqueLimitsOf(*m_document->hand(), m_document->usedFingerIndices()));
    m_results->setResult(m_result);
    m_scene->setResultMarkers(m_result.get());
}

// --- dialogs -----------------------------------------------------------------------------------

void MainWindow::showPreferences()
{
    PreferencesDialog dialog(this);
    dialog.exec();
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About Dexplan"),
                       tr("<h3>Dexplan %1</h3>"
                          "<p>Plans in-hand manipulation for multi-fingered robot hands: which start pose and "
                          "which grasp let the hand move an object along a desired motion against a load, "
                          "ranked by joint limits, contact normals, grasp quality and joint torques.</p>"
                          "<p>After Hertkorn, Roa and Borst, <i>Planning In-hand Object Manipulation with "
                          "Multifingered Hands Considering Task Constraints</i>, ICRA 2013.</p>")
                           .arg(QStringLiteral(DEXPLAN_VERSION)));
}

} // namespace dexplan::app

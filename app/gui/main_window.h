#pragma once

#include "core/geometry/pose.h"
#include "core/planning/plan_result.h"
#include "widgets/scene/task_scene.h"

#include <QMainWindow>
#include <QString>
#include <QStringList>

#include <filesystem>
#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QSlider;
class QTimer;
class QToolButton;

namespace dexplan::ui {
class LoadEditor;
class MotionEditor;
class PlanningJob;
class ResultsPanel;
class TaskDocument;
class TaskPanel;
class TaskScene;
class Viewport;
struct PickHit;
}

namespace dexplan::app {

/// The desktop application's window: the 3-D view in the centre; docks for the task, the motion
/// and load, and the results; menus, tool bar and status bar.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a task file (no unsaved-changes prompt); false and a message box on failure unless quiet.
    bool openFile(const QString& file, bool quiet = false);

    /// Saves to a file; false and a message box on failure unless quiet.
    bool saveTo(const QString& file, bool quiet = false);

    /// Does what dropping files on the window does: opens a task, or makes a hand profile (or the
    /// profile beside a URDF) the hand, or a mesh the object.
    void openDroppedFiles(const QStringList& files);

    /// Starts planning the current task; false if it cannot start.
    bool startPlanning();

    /// The folders searched for bundled samples, existing ones first.
    static QStringList sampleFolders();

    /// Without message boxes (for unattended runs): problems go to the status bar and stderr.
    void setQuiet(bool quiet) { m_quiet = quiet; }

    /// Gives the results dock this height (pixels), the view the rest.
    void setResultsHeight(int pixels);

    /// Renders the window into an image (the 3-D view included).
    QImage grabWindow();

    ui::TaskDocument* document() const { return m_document; }
    ui::Viewport* viewport() const { return m_viewport; }
    ui::TaskScene* scene() const { return m_scene; }
    ui::TaskPanel* taskPanel() const { return m_taskPanel; }
    ui::MotionEditor* motionEditor() const { return m_motionEditor; }
    ui::ResultsPanel* resultsPanel() const { return m_results; }
    ui::PlanningJob* job() const { return m_job; }

    /// The shown plan result, or null.
    const std::shared_ptr<const PlanResult>& result() const { return m_result; }

    /// Shows a candidate of the result at one via point in the view (-1: back to the design).
    void showCandidate(int candidate, int via);

public slots:
    void newTask();
    void open();
    bool save();
    bool saveAs();
    void exportViewImage();
    void cancelPlanning();
    void showPreferences();
    void showAbout();

signals:
    /// Planning ended (finished, failed or cancelled).
    void planningEnded();
    /// The workspace points were computed and are in the scene.
    void workspaceShown();

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void readSettings();
    void writeSettings();
    bool maybeSave();
    void addRecentFile(const QString& file);
    void updateRecentMenu();
    void updateSampleMenu();
    void updateTitle();
    void updateActions();
    void applyLayers();

    void onDocumentReset();
    void onModelsChanged();
    void onTaskChanged(unsigned parts);
    void updateDesignView();
    void onPicked(const ui::PickHit& hit, Qt::KeyboardModifiers modifiers);
    void onPickedNothing(const QVector3D& point, Qt::KeyboardModifiers modifiers);
    void onHovered(const QVector3D& point, const QString& tag);
    void addWaypointAt(const Vec3& point_H);
    void placeContact(const Vec3& point_H, const Vec3& outwardNormal_H);
    void beginContactPick(int grasp, const QString& finger);
    void endContactPick();
    void onPlanFinished(std::shared_ptr<const PlanResult> result, bool partial);
    void setResult(std::shared_ptr<const PlanResult> result);
    void requestWorkspace();
    void openDropped(const QString& file);

    ui::TaskDocument* m_document = nullptr;
    ui::Viewport* m_viewport = nullptr;
    ui::TaskScene* m_scene = nullptr;
    ui::TaskPanel* m_taskPanel = nullptr;
    ui::MotionEditor* m_motionEditor = nullptr;
    ui::LoadEditor* m_loadEditor = nullptr;
    ui::ResultsPanel* m_results = nullptr;
    ui::PlanningJob* m_job = nullptr;

    QDockWidget* m_taskDock = nullptr;
    QDockWidget* m_motionDock = nullptr;
    QDockWidget* m_resultsDock = nullptr;
    QDockWidget* m_historyDock = nullptr;

    QMenu* m_recentMenu = nullptr;
    QMenu* m_sampleMenu = nullptr;
    QAction* m_newAction = nullptr;
    QAction* m_openAction = nullptr;
    QAction* m_saveAction = nullptr;
    QAction* m_saveAsAction = nullptr;
    QAction* m_exportAction = nullptr;
    QAction* m_quitAction = nullptr;
    QAction* m_undoAction = nullptr;
    QAction* m_redoAction = nullptr;
    QAction* m_deleteWaypointAction = nullptr;
    QAction* m_fitAction = nullptr;
    QAction* m_frontAction = nullptr;
    QAction* m_topAction = nullptr;
    QAction* m_sideAction = nullptr;
    QAction* m_isoAction = nullptr;
    QAction* m_planarAction = nullptr;
    QAction* m_shellAction = nullptr;
    QAction* m_workspaceAction = nullptr;
    QAction* m_conesAction = nullptr;
    QAction* m_ghostsAction = nullptr;
    QAction* m_markersAction = nullptr;
    QAction* m_seeThroughAction = nullptr;
    QAction* m_planAction = nullptr;
    QAction* m_cancelAction = nullptr;
    QAction* m_cancelPickAction = nullptr;
    QAction* m_preferencesAction = nullptr;
    QAction* m_aboutAction = nullptr;

    QLabel* m_statusCoordinates = nullptr;
    QProgressBar* m_progress = nullptr;
    QSlider* m_viaSlider = nullptr;
    QToolButton* m_playButton = nullptr;
    QTimer* m_playTimer = nullptr;

    std::shared_ptr<const PlanResult> m_result;
    int m_shownCandidate = -1;
    bool m_fitPending = true;
    bool m_layoutPending = false;
    bool m_discardRunningResult = false;
    bool m_quiet = false;
    int m_pickGrasp = -1;
    QString m_pickFinger;
    bool m_workspaceLoading = false;
    unsigned m_workspaceGeneration = 0;
};

} // namespace dexplan::app

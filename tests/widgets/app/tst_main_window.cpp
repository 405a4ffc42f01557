#include "app/gui/main_window.h"
#include "core/model/object_model.h"
#include "core/model/task.h"
#include "widgets/editors/load_editor.h"
#include "widgets/editors/motion_editor.h"
#include "widgets/editors/task_document.h"
#include "widgets/editors/task_panel.h"
#include "widgets/jobs/planning_job.h"
#include "widgets/results/results_panel.h"
#include "widgets/scene/task_scene.h"
#include "widgets/viewer/viewport.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include <fstream>
#include <set>

using namespace dexplan;
using dexplan::app::MainWindow;

namespace {

const QString kSample = QStringLiteral(DEXPLAN_SAMPLES_DIR "/tasks/paper_problem1_2d.json");

QAction* actionNamed(QWidget* window, const QString& text)
{
    for (QAction* a : window->findChildren<QAction*>())
        if (QString(a->text()).remove(QLatin1Char('&')) == text)
            return a;
    return nullptr;
}

int distinctColours(const QImage& image, const QRect& area)
{
    std::set<QRgb> colours;
    for (int y = area.top(); y <= area.bottom(); y += 3)
        for (int x = area.left(); x <= area.right(); x += 3)
            colours.insert(image.pixel(x, y));
    return int(colours.size());
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void opensASampleTaskReadyToPlan();
    void sampleMenuListsTheBundledTasks();
    void newTaskIsReadyToPlan();
    void recentFilesAndLayoutAreRemembered();
    void editSaveAndReadBackEqual();
    void undoAllRestoresTheOpenedTask();
    void droppingAMeshMakesItTheObject();
    void plansAndShowsTheBestCandidate();
    void windowGrabShowsTheScene();
    void draggingAWaypointMovesIt();
    void ctrlClickAddsAWaypoint();
    void clickAndDeleteRemovesAWaypoint();
    void clickingTheObjectPlacesAPickedContact();

private:
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestMainWindow::initTestCase()
{
    // The test neither reads nor writes the user's settings.
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
}

void TestMainWindow::init()
{
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("the main window holds a QOpenGLWidget, which crashes on the offscreen platform; runs under Xvfb");
    m_window = new MainWindow;
    m_window->resize(1280, 800);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
}

void TestMainWindow::cleanup()
{
    if (m_window) {
        m_window->document()->undoStack()->setClean(); // no unsaved-changes prompt
        m_window->close();
        delete m_window;
        m_window = nullptr;
    }
}

void TestMainWindow::opensASampleTaskReadyToPlan()
{
    QVERIFY(m_window->openFile(kSample, true));
    const Task& task = m_window->document()->task();
    QCOMPARE(task.name, std::string("paper_problem1_2d"));
    QVERIFY(m_window->document()->hand());
    QVERIFY(m_window->document()->object());
    QVERIFY(m_window->windowTitle().contains(QStringLiteral("paper_problem1_2d.json")));
    QVERIFY(!m_window->isWindowModified());
    QAction* plan = actionNamed(m_window, QStringLiteral("Plan"));
    QVERIFY(plan);
    QVERIFY(plan->isEnabled());
    // A planar task opens in 2-D mode, the object at the first start pose.
    QVERIFY(m_window->viewport()->planarMode());
    QVERIFY((m_window->scene()->objectPose().translation() - Vec3(0, 0.5, 0)).norm() < 1e-12);
}

void TestMainWindow::sampleMenuListsTheBundledTasks()
{
    QVERIFY(!MainWindow::sampleFolders().isEmpty());
    QMenu* samples = nullptr;
    for (QMenu* menu : m_window->findChildren<QMenu*>())
        if (QString(menu->title()).remove(QLatin1Char('&')) == QStringLiteral("Open Sample"))
            samples = menu;
    QVERIFY(samples);
    QStringList names;
    for (QAction* a : samples->actions())
        names << a->text();
    QVERIFY2(names.contains(QStringLiteral("paper_problem1_2d")), qPrintable(names.join(QLatin1Char(','))));
    QVERIFY(names.contains(QStringLiteral("paper_problem3_2d")));
}

void TestMainWindow::newTaskIsReadyToPlan()
{
    QVERIFY(m_window->openFile(kSample, true));
    m_window->newTask();
    const Task& task = m_window->document()->task();
    QCOMPARE(task.name, std::string("untitled"));
    QVERIFY(m_window->document()->filePath().empty());
    QVERIFY2(m_window->document()->hand() && m_window->document()->object(),
             qPrintable(m_window->document()->modelErrors()));
    QVERIFY(actionNamed(m_window, QStringLiteral("Plan"))->isEnabled());
    QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("Untitled")));
}

void TestMainWindow::recentFilesAndLayoutAreRemembered()
{
    QVERIFY(m_window->openFile(kSample, true));
    auto* results = m_window->findChild<QDockWidget*>(QStringLiteral("ResultsDock"));
    QVERIFY(results && results->isVisible());
    results->hide();
    m_window->close(); // writes the settings
    delete m_window;
    m_window = new MainWindow;
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    results = m_window->findChild<QDockWidget*>(QStringLiteral("ResultsDock"));
    QVERIFY(!results->isVisible());
    results->show();
    QMenu* recent = nullptr;
    for (QMenu* menu : m_window->findChildren<QMenu*>())
        if (QString(menu->title()).remove(QLatin1Char('&')) == QStringLiteral("Recent Files"))
            recent = menu;
    QVERIFY(recent);
    QVERIFY(!recent->actions().isEmpty());
    QVERIFY(recent->actions().front()->text().endsWith(QStringLiteral("paper_problem1_2d.json")));
}

void TestMainWindow::editSaveAndReadBackEqual()
{
    QVERIFY(m_window->openFile(kSample, true));
    ui::TaskDocument* document = m_window->document();
    // Edits through the panels, as a user makes them.
    m_window->taskPanel()->muBox()->setValue(0.65);
    m_window->motionEditor()->addWaypoint();
    auto* editor = m_window->findChild<ui::LoadEditor*>();
    QVERIFY(editor);
    for (QDoubleSpinBox* spin : editor->findChildren<QDoubleSpinBox*>())
        if (spin->toolTip().startsWith(QStringLiteral("External force on the object along x")))
            spin->setValue(0.125);
    QVERIFY(m_window->isWindowModified());
    QCOMPARE(document->task().mu, 0.65);
    QCOMPARE(document->task().waypoints.size(), std::size_t(2));
    QCOMPARE(document->task().forceExt, Vec3(0.125, -0.5, 0));

    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("edited.json"));
    QVERIFY(m_window->saveTo(file, true));
    QVERIFY(!m_window->isWindowModified());
    QVERIFY(m_window->windowTitle().contains(QStringLiteral("edited.json")));
    auto back = readTask(file.toStdString());
    QVERIFY2(back.has_value(), back ? "" : back.error().toString().c_str());
    QVERIFY(*back == document->task());
    QCOMPARE(back->mu, 0.65);
    QCOMPARE(back->waypoints[1].dp, Vec3(0, -0.5, 0));
    // The hand profile path survives the move to another folder (written relative, read absolute).
    QCOMPARE(back->handProfile, document->task().handProfile);
}

void TestMainWindow::undoAllRestoresTheOpenedTask()
{
    QVERIFY(m_window->openFile(kSample, true));
    const Task original = m_window->document()->task();
    m_window->taskPanel()->muBox()->setValue(0.3);
    m_window->motionEditor()->addWaypoint();
    m_window->taskPanel()->addGrasp();
    QAction* undo = actionNamed(m_window, QStringLiteral("Undo Add grasp"));
    QVERIFY(undo);
    while (m_window->document()->undoStack()->canUndo())
        m_window->document()->undoStack()->undo();
    QVERIFY(m_window->document()->task() == original);
    QVERIFY(!m_window->isWindowModified());
}

void TestMainWindow::droppingAMeshMakesItTheObject()
{
    QVERIFY(m_window->openFile(kSample, true));
    QTemporaryDir dir;
    const QString mesh = dir.filePath(QStringLiteral("cube.obj"));
    {
        std::ofstream out(mesh.toStdString());
        out << "v -0.1 -0.1 -0.1\nv 0.1 -0.1 -0.1\nv 0.1 0.1 -0.1\nv -0.1 0.1 -0.1\n"
               "v -0.1 -0.1 0.1\nv 0.1 -0.1 0.1\nv 0.1 0.1 0.1\nv -0.1 0.1 0.1\n"
               "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
               "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
    }
    m_window->openDroppedFiles({mesh});
    const Task& task = m_window->document()->task();
    QCOMPARE(task.object.kind, ObjectKind::Mesh);
    QCOMPARE(QString::fromStdString(task.object.mesh.string()), mesh);
    QVERIFY2(m_window->document()->object(), qPrintable(m_window->document()->modelErrors()));
    QVERIFY2(std::abs(m_window->document()->object()->bounds().sizes().x() - 0.2) < 1e-6, // assimp reads floats
             qPrintable(QString::number(m_window->document()->object()->bounds().sizes().x(), 'g', 17)));
    m_window->document()->undoStack()->undo();
    QCOMPARE(m_window->document()->task().object.kind, ObjectKind::Rectangle);
}

void TestMainWindow::plansAndShowsTheBestCandidate()
{
    QVERIFY(m_window->openFile(kSample, true));
    QSignalSpy ended(m_window, &MainWindow::planningEnded);
    QVERIFY(m_window->startPlanning());
    QVERIFY(ended.wait(120000));
    QVERIFY(m_window->result());
    const PlanResult& result = *m_window->result();
    QCOMPARE(result.poses.size(), std::size_t(9));
    QVERIFY(result.bestPose >= 0);
    QCOMPARE(m_window->resultsPanel()->result().get(), m_window->result().get());
    // The best start pose's best candidate is shown: the object at its start pose, not editable.
    const int candidate = m_window->resultsPanel()->selectedCandidate();
    QVERIFY(candidate >= 0);
    const CandidateResult& c = result.candidates[std::size_t(candidate)];
    QVERIFY(c.valid());
    QVERIFY((m_window->scene()->objectPose().translation() - result.poses[std::size_t(c.startPose)].X_HO.translation()).norm() < 1e-12);
    // Stepping to the last via point moves the object down the motion (0.25 m).
    m_window->showCandidate(candidate, int(c.via.size()) - 1);
    QVERIFY(!c.via.empty());
    QVERIFY(std::abs((c.via.back().X_HO.translation() - c.via.front().X_HO.translation()).y() + 0.25) < 1e-9);
    // An edit leaves the result view for the design view again.
    m_window->taskPanel()->muBox()->setValue(0.55);
    QVERIFY((m_window->scene()->objectPose().translation() - Vec3(0, 0.5, 0)).norm() < 1e-12);
}

void TestMainWindow::windowGrabShowsTheScene()
{
    QVERIFY(m_window->openFile(kSample, true));
    QTest::qWait(200);
    const QImage image = m_window->grabWindow();
    QVERIFY(!image.isNull());
    const QRect view(m_window->viewport()->mapTo(m_window, QPoint(0, 0)) * image.devicePixelRatio(),
                     m_window->viewport()->size() * image.devicePixelRatio());
    // Rendered: hand, object and background give many colours, not a blank area.
    QVERIFY2(distinctColours(image, view) > 30, qPrintable(QString::number(distinctColours(image, view))));
    // The object (blue, see-through in the plane) is at the view's centre column somewhere.
    bool blue = false;
    for (int y = view.top(); y < view.bottom() && !blue; y += 2) {
        const QRgb c = image.pixel(view.center().x(), y);
        blue = qBlue(c) > qRed(c) + 40 && qBlue(c) > 150;
    }
    QVERIFY(blue);
}

namespace {

void sendMouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButton button, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
    QMouseEvent event(type, at, w->mapToGlobal(at), button, buttons, modifiers);
    QApplication::sendEvent(w, &event);
}

void click(QWidget* w, QPointF at, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
    sendMouse(w, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, modifiers);
    sendMouse(w, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, modifiers);
}

} // namespace

void TestMainWindow::draggingAWaypointMovesIt()
{
    QVERIFY(m_window->openFile(kSample, true));
    ui::Viewport* view = m_window->viewport();
    QTest::qWait(100);
    // The waypoint is 0.25 below the first start pose (0, 0.5).
    const QPointF from = view->screenPosition(QVector3D(0.0f, 0.25f, 0.03f));
    const QPointF to = from + QPointF(60, 0);
    const QVector3D expectedShift = view->worldAt(to.toPoint()) - view->worldAt(from.toPoint());
    QVERIFY(expectedShift.x() > 0.05f);
    sendMouse(view, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    for (int i = 1; i <= 12; ++i)
        sendMouse(view, QEvent::MouseMove, from + (to - from) * i / 12.0, Qt::NoButton, Qt::LeftButton);
    sendMouse(view, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
    // The drop reaches the document from the event loop, as one undoable command.
    QTRY_COMPARE(m_window->document()->undoStack()->count(), 1);
    const Vec3 dp = m_window->document()->task().waypoints[0].dp;
    QVERIFY2(std::abs(dp.x() - expectedShift.x()) < 0.1 * expectedShift.x(),
             qPrintable(QStringLiteral("moved %1, expected %2").arg(dp.x()).arg(expectedShift.x())));
    QVERIFY(std::abs(dp.y() + 0.25) < 0.02);
    QCOMPARE(dp.z(), 0.0);
    m_window->document()->undoStack()->undo();
    QCOMPARE(m_window->document()->task().waypoints[0].dp, Vec3(0, -0.25, 0));
}

void TestMainWindow::ctrlClickAddsAWaypoint()
{
    QVERIFY(m_window->openFile(kSample, true));
    ui::Viewport* view = m_window->viewport();
    QTest::qWait(100);
    // On empty background, away from the hand: (0.6, 0.9) in H.
    const QPointF at = view->screenPosition(QVector3D(0.6f, 0.9f, 0.0f));
    click(view, at, Qt::ControlModifier);
    const auto& waypoints = m_window->document()->task().waypoints;
    QCOMPARE(waypoints.size(), std::size_t(2));
    const Vec3 expected = Vec3(0.6, 0.9, 0.0) - Vec3(0, 0.5, 0);
    QVERIFY2((waypoints[1].dp - expected).norm() < 0.02,
             qPrintable(QStringLiteral("(%1, %2, %3)").arg(waypoints[1].dp.x()).arg(waypoints[1].dp.y()).arg(waypoints[1].dp.z())));
    QCOMPARE(waypoints[1].dp.z(), 0.0);
}

void TestMainWindow::clickAndDeleteRemovesAWaypoint()
{
    QVERIFY(m_window->openFile(kSample, true));
    ui::Viewport* view = m_window->viewport();
    QTest::qWait(100);
    view->setFocus();
    click(view, view->screenPosition(QVector3D(0.0f, 0.25f, 0.03f)));
    QCOMPARE(m_window->motionEditor()->currentWaypoint(), 0);
    // Shortcuts need the window active.
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    view->setFocus();
    QTest::keyClick(view, Qt::Key_Delete);
    QVERIFY(m_window->document()->task().waypoints.empty());
    m_window->document()->undoStack()->undo();
    QCOMPARE(m_window->document()->task().waypoints.size(), std::size_t(1));
}

void TestMainWindow::clickingTheObjectPlacesAPickedContact()
{
    QVERIFY(m_window->openFile(kSample, true));
    ui::Viewport* view = m_window->viewport();
    QTest::qWait(100);
    m_window->taskPanel()->addGrasp(); // grasp I, no contacts yet
    const int grasp = int(m_window->document()->task().grasps.size()) - 1;
    // "Pick" for the left finger, then a click on the object near its left side (O: (-0.2, 0.1)).
    QMetaObject::invokeMethod(m_window->taskPanel(), "pickContactRequested", Q_ARG(int, grasp),
                              Q_ARG(QString, QStringLiteral("left")));
    const QPointF at = view->screenPosition(QVector3D(-0.2f, 0.6f, 0.025f));
    click(view, at);
    const CandidateGrasp& g = m_window->document()->task().grasps[std::size_t(grasp)];
    QCOMPARE(g.contacts.size(), std::size_t(1));
    QCOMPARE(g.contacts[0].finger, std::string("left"));
    // Snapped to the rectangle's left side, with the inward normal +x.
    QVERIFY(std::abs(g.contacts[0].point.x() + 0.25) < 1e-9);
    QVERIFY(std::abs(g.contacts[0].point.y() - 0.1) < 0.02);
    QVERIFY(g.contacts[0].normal.has_value());
    QVERIFY((*g.contacts[0].normal - Vec3(1, 0, 0)).norm() < 1e-9);
    // Picking is over: another click adds nothing.
    click(view, at);
    QCOMPARE(m_window->document()->task().grasps[std::size_t(grasp)].contacts.size(), std::size_t(1));
}

int main(int argc, char** argv)
{
    ui::Viewport::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("DexplanTest"));
    QApplication::setApplicationName(QStringLiteral("tst_main_window"));
    TestMainWindow test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_main_window.moc"

#include "core/model/object_model.h"
#include "widgets/editors/load_editor.h"
#include "widgets/editors/motion_editor.h"
#include "widgets/editors/task_document.h"
#include "widgets/editors/task_panel.h"
#include "widgets/editors/waypoint_table_model.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QToolButton>

using namespace dexplan;
using namespace dexplan::ui;

namespace {

const char* const kTask = DEXPLAN_SAMPLES_DIR "/tasks/paper_problem1_2d.json";

template <class T>
T* childWithTip(QWidget* parent, const QString& tipStart)
{
    for (T* w : parent->findChildren<T*>())
        if (w->toolTip().startsWith(tipStart))
            return w;
    return nullptr;
}

QPushButton* buttonWithText(QWidget* parent, const QString& text)
{
    for (QPushButton* b : parent->findChildren<QPushButton*>())
        if (b->text() == text)
            return b;
    return nullptr;
}

} // namespace

class TestEditors : public QObject {
    Q_OBJECT
private slots:
    void init();
    void waypointTableShowsMillimetresAndDegrees();
    void waypointTableEditsGoThroughUndo_data();
    void waypointTableEditsGoThroughUndo();
    void unchangedCellKeepsTheExactValue();
    void motionEditorAddsAndDeletesWaypoints();
    void viaPointSpinBoxSetsTheCount();
    void loadEditorSetsForceAndWeight();
    void taskPanelChangesProblemAndShowsTheRightGroups();
    void taskPanelEditsFrictionAndFingers();
    void taskPanelAddsGraspsAndRequestsPicks();
    void taskPanelFollowsUndo();

private:
    std::unique_ptr<TaskDocument> m_document;
};

void TestEditors::init()
{
    m_document = std::make_unique<TaskDocument>();
    QVERIFY(m_document->open(kTask).has_value());
}

void TestEditors::waypointTableShowsMillimetresAndDegrees()
{
    WaypointTableModel model(m_document.get());
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.columnCount(), int(WaypointTableModel::ColumnCount));
    // The sample pulls down by 0.25 m.
    QCOMPARE(model.data(model.index(0, WaypointTableModel::Dy), Qt::EditRole).toDouble(), -250.0);
    QCOMPARE(model.data(model.index(0, WaypointTableModel::Dy)).toString(), QStringLiteral("-250.00"));
    QCOMPARE(model.data(model.index(0, WaypointTableModel::Yaw), Qt::EditRole).toDouble(), 0.0);
    QVERIFY(model.headerData(WaypointTableModel::Dx, Qt::Horizontal).toString().contains(QStringLiteral("mm")));
    QVERIFY(model.headerData(WaypointTableModel::Yaw, Qt::Horizontal).toString().contains(QStringLiteral("°")));
}

void TestEditors::waypointTableEditsGoThroughUndo_data()
{
    QTest::addColumn<int>("column");
    QTest::addColumn<double>("value");
    QTest::newRow("dx 120 mm") << int(WaypointTableModel::Dx) << 120.0;
    QTest::newRow("dy -300 mm") << int(WaypointTableModel::Dy) << -300.0;
    QTest::newRow("yaw 30°") << int(WaypointTableModel::Yaw) << 30.0;
    QTest::newRow("pitch -15°") << int(WaypointTableModel::Pitch) << -15.0;
}

void TestEditors::waypointTableEditsGoThroughUndo()
{
    QFETCH(int, column);
    QFETCH(double, value);
    WaypointTableModel model(m_document.get());
    const Task original = m_document->task();
    QVERIFY(model.setData(model.index(0, column), value));
    const Motion& w = m_document->task().waypoints[0];
    if (column <= WaypointTableModel::Dz)
        QCOMPARE(w.dp[column], value / 1000.0);
    else
        QVERIFY(std::abs(rpyFromRotation(w.dR)[column - WaypointTableModel::Roll] - value * M_PI / 180.0) < 1e-12);
    QCOMPARE(model.data(model.index(0, column), Qt::EditRole).toDouble(), value);
    QCOMPARE(m_document->undoStack()->count(), 1);
    m_document->undoStack()->undo();
    QVERIFY(m_document->task() == original);
    QCOMPARE(model.data(model.index(0, column), Qt::EditRole).toDouble(),
             column == WaypointTableModel::Dy ? -250.0 : 0.0);
}

void TestEditors::unchangedCellKeepsTheExactValue()
{
    WaypointTableModel model(m_document.get());
    QVERIFY(model.setData(model.index(0, WaypointTableModel::Dy), -250.0));
    QCOMPARE(m_document->undoStack()->count(), 0);
}

void TestEditors::motionEditorAddsAndDeletesWaypoints()
{
    MotionEditor editor(m_document.get());
    editor.addWaypoint();
    const auto& w = m_document->task().waypoints;
    QCOMPARE(w.size(), std::size_t(2));
    // Continues the path by the last step: twice the first waypoint's Δp.
    QCOMPARE(w[1].dp, Vec3(0, -0.5, 0));
    QCOMPARE(editor.currentWaypoint(), 1);
    editor.setCurrentWaypoint(0);
    editor.removeWaypoint();
    QCOMPARE(m_document->task().waypoints.size(), std::size_t(1));
    QCOMPARE(m_document->task().waypoints[0].dp, Vec3(0, -0.5, 0));
    // Planar task: Δz, roll and pitch are hidden.
    QVERIFY(editor.table()->isColumnHidden(WaypointTableModel::Dz));
    QVERIFY(editor.table()->isColumnHidden(WaypointTableModel::Roll));
    QVERIFY(!editor.table()->isColumnHidden(WaypointTableModel::Yaw));
    m_document->undoStack()->undo();
    m_document->undoStack()->undo();
    QCOMPARE(m_document->task().waypoints.size(), std::size_t(1));
    QCOMPARE(m_document->task().waypoints[0].dp, Vec3(0, -0.25, 0));
}

void TestEditors::viaPointSpinBoxSetsTheCount()
{
    MotionEditor editor(m_document.get());
    QSpinBox* via = editor.findChild<QSpinBox*>();
    QVERIFY(via);
    QCOMPARE(via->value(), 10);
    via->setValue(17);
    QCOMPARE(m_document->task().viaPoints, 17);
    m_document->undoStack()->undo();
    QCOMPARE(via->value(), 10);
}

void TestEditors::loadEditorSetsForceAndWeight()
{
    LoadEditor editor(m_document.get());
    auto spins = editor.findChildren<QDoubleSpinBox*>();
    QDoubleSpinBox* fy = childWithTip<QDoubleSpinBox>(&editor, QStringLiteral("External force on the object along y"));
    QVERIFY(fy);
    QCOMPARE(fy->value(), -0.5);
    fy->setValue(-0.75);
    QCOMPARE(m_document->task().forceExt, Vec3(0, -0.75, 0));
    QPushButton* weight = buttonWithText(&editor, QStringLiteral("Weight from mass"));
    QVERIFY(weight);
    weight->click();
    // m g along −y in the plane: 0.05 kg × 9.81.
    QVERIFY((m_document->task().forceExt - Vec3(0, -0.05 * 9.81, 0)).norm() < 1e-12);
    QVERIFY(!m_document->task().addWeight);
    QVERIFY(std::abs(fy->value() + 0.4905) < 1e-9);
    m_document->undoStack()->undo();
    m_document->undoStack()->undo();
    QCOMPARE(m_document->task().forceExt, Vec3(0, -0.5, 0));
}

void TestEditors::taskPanelChangesProblemAndShowsTheRightGroups()
{
    TaskPanel panel(m_document.get());
    panel.show();
    auto group = [&](const QString& title) {
        for (QGroupBox* g : panel.findChildren<QGroupBox*>())
            if (g->title() == title)
                return g;
        return static_cast<QGroupBox*>(nullptr);
    };
    QVERIFY(group(QStringLiteral("Start poses"))->isVisible());
    QVERIFY(!group(QStringLiteral("Start region"))->isVisible());
    QComboBox* problem = panel.problemBox();
    problem->setCurrentIndex(1);
    emit problem->activated(1);
    QCOMPARE(m_document->task().problem, 2);
    QVERIFY(!group(QStringLiteral("Start poses"))->isVisible());
    QVERIFY(group(QStringLiteral("Start region"))->isVisible());
    m_document->undoStack()->undo();
    QCOMPARE(problem->currentIndex(), 0);
    QVERIFY(group(QStringLiteral("Start poses"))->isVisible());
    // The start pose table holds the nine given poses, in mm.
    auto* table = group(QStringLiteral("Start poses"))->findChild<QTableWidget*>();
    QCOMPARE(table->rowCount(), 9);
    QCOMPARE(table->item(3, 1)->data(Qt::EditRole).toDouble(), 1000.0);
    QCOMPARE(table->item(4, 5)->data(Qt::EditRole).toDouble(), 45.0);
    table->item(3, 1)->setData(Qt::EditRole, 1200.0);
    QTRY_COMPARE(m_document->task().startPoses[3].translation().y(), 1.2);
    QCOMPARE(table->item(3, 1)->data(Qt::EditRole).toDouble(), 1200.0);
}

void TestEditors::taskPanelEditsFrictionAndFingers()
{
    TaskPanel panel(m_document.get());
    panel.muBox()->setValue(0.8);
    QCOMPARE(m_document->task().mu, 0.8);
    panel.muBox()->setValue(0.9);
    QCOMPARE(m_document->undoStack()->count(), 1); // merged
    QCOMPARE(panel.fingerBoxes().size(), std::size_t(2));
    panel.fingerBoxes()[0]->setChecked(false);
    QCOMPARE(m_document->task().fingers, std::vector<std::string>{"right"});
    m_document->undoStack()->undo();
    QCOMPARE(m_document->task().fingers, (std::vector<std::string>{"left", "right"}));
    QVERIFY(panel.fingerBoxes()[0]->isChecked());
    m_document->undoStack()->undo();
    QCOMPARE(panel.muBox()->value(), 0.5);
}

void TestEditors::taskPanelAddsGraspsAndRequestsPicks()
{
    TaskPanel panel(m_document.get());
    QCOMPARE(panel.graspList()->count(), 8);
    QSignalSpy selected(&panel, &TaskPanel::currentGraspChanged);
    panel.addGrasp();
    QCOMPARE(m_document->task().grasps.size(), std::size_t(9));
    QCOMPARE(m_document->task().grasps.back().name, std::string("I")); // after A…H
    QCOMPARE(panel.currentGrasp(), 8);
    QVERIFY(!selected.isEmpty());
    QCOMPARE(selected.last().at(0).toInt(), 8);
    // One contact row per used finger, each with a Pick button.
    QSignalSpy picks(&panel, &TaskPanel::pickContactRequested);
    auto* contacts = panel.findChildren<QTableWidget*>().back();
    QCOMPARE(contacts->rowCount(), 2);
    auto* pick = qobject_cast<QToolButton*>(contacts->cellWidget(1, 2));
    QVERIFY(pick);
    pick->click();
    QCOMPARE(picks.count(), 1);
    QCOMPARE(picks.at(0).at(0).toInt(), 8);
    QCOMPARE(picks.at(0).at(1).toString(), QStringLiteral("right"));
    // Renaming in the list.
    panel.graspList()->item(8)->setText(QStringLiteral("Z"));
    QTRY_COMPARE(m_document->task().grasps.back().name, std::string("Z"));
    QCOMPARE(panel.graspList()->item(8)->text(), QStringLiteral("Z"));
    panel.removeGrasp();
    QCOMPARE(m_document->task().grasps.size(), std::size_t(8));
}

void TestEditors::taskPanelFollowsUndo()
{
    TaskPanel panel(m_document.get());
    auto* name = panel.findChild<QLineEdit*>();
    QVERIFY(name);
    QCOMPARE(name->text(), QStringLiteral("paper_problem1_2d"));
    name->setText(QStringLiteral("renamed"));
    emit name->editingFinished();
    QCOMPARE(m_document->task().name, std::string("renamed"));
    m_document->undoStack()->undo();
    QCOMPARE(name->text(), QStringLiteral("paper_problem1_2d"));
}

QTEST_MAIN(TestEditors)
#include "tst_editors.moc"

#include "widgets/editors/motion_editor.h"

#include "core/model/object_model.h"
#include "widgets/editors/number_delegate.h"
#include "widgets/editors/task_commands.h"
#include "widgets/editors/task_document.h"
#include "widgets/editors/waypoint_table_model.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QSpinBox>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

namespace dexplan::ui {

MotionEditor::MotionEditor(TaskDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_model(new WaypointTableModel(document, this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* hint = new QLabel(tr("Waypoints relative to the start pose. Drag them in the view; Ctrl+click adds one."));
    hint->setWordWrap(true);
    hint->setForegroundRole(QPalette::PlaceholderText);
    layout->addWidget(hint);

    m_table = new QTableView;
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 8);
    m_table->setItemDelegate(new NumberDelegate(4, -1e6, 1e6, m_table));
    m_table->setMinimumHeight(90);
    layout->addWidget(m_table, 1);

    auto* buttons = new QHBoxLayout;
    auto* add = new QToolButton;
    add->setText(tr("Add"));
    add->setToolTip(tr("Append a waypoint continuing the path"));
    m_remove = new QToolButton;
    m_remove->setText(tr("Delete"));
    m_remove->setToolTip(tr("Delete the selected waypoint"));
    buttons->addWidget(add);
    buttons->addWidget(m_remove);
    buttons->addStretch();
    auto* viaLabel = new QLabel(tr("Via points:"));
    m_viaPoints = new QSpinBox;
    m_viaPoints->setRange(2, 1000);
    m_viaPoints->setKeyboardTracking(false);
    m_viaPoints->setToolTip(tr("Number of via points n_t along the motion, start and end included"));
    viaLabel->setBuddy(m_viaPoints);
    buttons->addWidget(viaLabel);
    buttons->addWidget(m_viaPoints);
    layout->addLayout(buttons);

    connect(add, &QToolButton::clicked, this, &MotionEditor::addWaypoint);
    connect(m_remove, &QToolButton::clicked, this, &MotionEditor::removeWaypoint);
    connect(m_viaPoints, &QSpinBox::valueChanged, this, [this](int value) {
        if (value != m_document->task().viaPoints)
            m_document->undoStack()->push(new SetViaPointsCommand(m_document, value));
    });
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                m_remove->setEnabled(current.isValid());
                emit currentWaypointChanged(current.isValid() ? current.row() : -1);
            });
    connect(document, &TaskDocument::changed, this, [this](TaskParts parts) {
        if (parts & (TaskPart::Motion | TaskPart::Hand))
            refresh();
    });
    refresh();
}

void MotionEditor::refresh()
{
    const QSignalBlocker block(m_viaPoints);
    m_viaPoints->setValue(m_document->task().viaPoints);
    const bool planar = m_document->task().planar();
    for (int c = 0; c < WaypointTableModel::ColumnCount; ++c)
        m_table->setColumnHidden(c, planar && WaypointTableModel::isSpatialOnly(c));
    m_remove->setEnabled(currentWaypoint() >= 0);
}

int MotionEditor::currentWaypoint() const
{
    const QModelIndex current = m_table->selectionModel()->currentIndex();
    return current.isValid() ? current.row() : -1;
}

void MotionEditor::setCurrentWaypoint(int index)
{
    if (index < 0 || index >= m_model->rowCount()) {
        m_table->clearSelection();
        m_table->selectionModel()->setCurrentIndex({}, QItemSelectionModel::Clear);
        return;
    }
    m_table->selectRow(index);
}

void MotionEditor::addWaypoint()
{
    const auto& waypoints = m_document->task().waypoints;
    Motion next;
    if (waypoints.size() >= 2) {
        const Motion& a = waypoints[waypoints.size() - 2];
        const Motion& b = waypoints.back();
        next.dp = b.dp + (b.dp - a.dp);
        next.dR = b.dR;
    } else if (waypoints.size() == 1) {
        next.dp = waypoints.back().dp * 2.0;
        next.dR = waypoints.back().dR;
    } else {
        const double size = m_document->object() ? m_document->object()->bounds().diagonal().norm() : 0.05;
        next.dp = m_document->task().gravityDirection() * 0.5 * size;
    }
    const int index = int(waypoints.size());
    m_document->undoStack()->push(new AddWaypointCommand(m_document, index, next));
    setCurrentWaypoint(index);
}

void MotionEditor::removeWaypoint()
{
    const int index = currentWaypoint();
    if (index < 0 || index >= int(m_document->task().waypoints.size()))
        return;
    m_document->undoStack()->push(new RemoveWaypointCommand(m_document, index));
}

} // namespace dexplan::ui

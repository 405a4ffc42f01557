#include "widgets/editors/waypoint_table_model.h"

#include "core/model/task_io.h"
#include "widgets/editors/task_commands.h"
#include "widgets/editors/task_document.h"

#include <cmath>

namespace dexplan::ui {

WaypointTableModel::WaypointTableModel(TaskDocument* document, QObject* parent)
    : QAbstractTableModel(parent), m_document(document)
{
    m_rows = int(document->task().waypoints.size());
    connect(document, &TaskDocument::changed, this, [this](TaskParts parts) {
        if (parts & TaskPart::Motion)
            refresh();
    });
}

void WaypointTableModel::refresh()
{
    const int rows = int(m_document->task().waypoints.size());
    if (rows != m_rows) {
        beginResetModel();
        m_rows = rows;
        endResetModel();
    } else if (rows > 0) {
        emit dataChanged(index(0, 0), index(rows - 1, ColumnCount - 1));
    }
}

int WaypointTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : m_rows;
}

int WaypointTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant WaypointTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= int(m_document->task().waypoints.size()))
        return {};
    const Motion& w = m_document->task().waypoints[std::size_t(index.row())];
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        double value = 0.0;
        if (index.column() <= Dz)
            value = w.dp[index.column()] * 1000.0;
        else
            value = radToDeg(rpyFromRotation(w.dR)[index.column() - Roll]);
        if (std::abs(value) < 1e-9)
            value = 0.0; // no "-0"
        if (role == Qt::EditRole)
            return value;
        return QString::number(value, 'f', 2);
    }
    if (role == Qt::TextAlignmentRole)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

bool WaypointTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !index.isValid() || index.row() >= int(m_document->task().waypoints.size()))
        return false;
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return false;
    // An editor that shows fewer digits than the value has must not change it when left as is.
    if (std::abs(v - data(index, Qt::EditRole).toDouble()) < 1e-9)
        return true;
    Motion w = m_document->task().waypoints[std::size_t(index.row())];
    if (index.column() <= Dz) {
        w.dp[index.column()] = v / 1000.0;
    } else {
        Vec3 rpy = rpyFromRotation(w.dR);
        rpy[index.column() - Roll] = degToRad(v);
        w.dR = rotationFromRpy(rpy);
    }
    m_document->undoStack()->push(new SetWaypointCommand(m_document, index.row(), w));
    return true;
}

QVariant WaypointTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    switch (section) {
    case Dx: return tr("Δx (mm)");
    case Dy: return tr("Δy (mm)");
    case Dz: return tr("Δz (mm)");
    case Roll: return tr("Roll (°)");
    case Pitch: return tr("Pitch (°)");
    case Yaw: return tr("Yaw (°)");
    default: return {};
    }
}

Qt::ItemFlags WaypointTableModel::flags(const QModelIndex& index) const
{
    return QAbstractTableModel::flags(index) | Qt::ItemIsEditable;
}

} // namespace dexplan::ui

#pragma once

#include <QAbstractTableModel>

namespace dexplan::ui {

class TaskDocument;

/// The task's waypoints as a table: Δx, Δy, Δz in mm (in H) and roll, pitch, yaw in degrees
/// (about the object's axes). Edits go to the document's undo stack as SetWaypointCommand.
class WaypointTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Dx, Dy, Dz, Roll, Pitch, Yaw, ColumnCount };

    explicit WaypointTableModel(TaskDocument* document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;

    /// Columns that mean nothing in a planar task (Δz, roll, pitch).
    static bool isSpatialOnly(int column) { return column == Dz || column == Roll || column == Pitch; }

private:
    void refresh();

    TaskDocument* m_document;
    int m_rows = 0;
};

} // namespace dexplan::ui

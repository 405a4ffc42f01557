#pragma once

#include <QWidget>

class QSpinBox;
class QTableView;
class QToolButton;

namespace dexplan::ui {

class TaskDocument;
class WaypointTableModel;

/// The motion: the waypoint table (position in mm, orientation in degrees, relative to the
/// start), buttons to add and delete waypoints, and the via point count.
class MotionEditor : public QWidget {
    Q_OBJECT
public:
    explicit MotionEditor(TaskDocument* document, QWidget* parent = nullptr);

    /// The selected waypoint row, -1 if none.
    int currentWaypoint() const;
    void setCurrentWaypoint(int index);

    QTableView* table() const { return m_table; }
    WaypointTableModel* model() const { return m_model; }

public slots:
    /// Appends a waypoint continuing the path by the last step (or a small step down).
    void addWaypoint();
    /// Deletes the selected waypoint.
    void removeWaypoint();

signals:
    void currentWaypointChanged(int index);

private:
    void refresh();

    TaskDocument* m_document;
    WaypointTableModel* m_model;
    QTableView* m_table;
    QSpinBox* m_viaPoints;
    QToolButton* m_remove;
};

} // namespace dexplan::ui

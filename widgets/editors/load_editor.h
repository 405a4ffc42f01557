#pragma once

#include <QWidget>

#include <array>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace dexplan::ui {

class TaskDocument;

/// The external load at the object's CM: force (N) and torque (N·m) in H, whether the weight
/// m·g is added, and a button that sets the force to the weight.
class LoadEditor : public QWidget {
    Q_OBJECT
public:
    explicit LoadEditor(TaskDocument* document, QWidget* parent = nullptr);

public slots:
    /// Sets the force to the object's weight m·g along gravity (and stops adding it separately).
    void setWeightFromMass();

private:
    void refresh();
    void commit();

    TaskDocument* m_document;
    std::array<QDoubleSpinBox*, 3> m_force{};
    std::array<QDoubleSpinBox*, 3> m_torque{};
    std::array<QLabel*, 6> m_labels{};
    QCheckBox* m_addWeight;
    QPushButton* m_weightButton;
    QLabel* m_total;
};

} // namespace dexplan::ui

#include "widgets/editors/load_editor.h"

#include "core/model/object_model.h"
#include "widgets/editors/task_commands.h"
#include "widgets/editors/task_document.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

#include <cmath>

namespace dexplan::ui {
namespace {

QDoubleSpinBox* makeSpin(double range, int decimals, const QString& suffix)
{
    auto* spin = new QDoubleSpinBox;
    spin->setRange(-range, range);
    spin->setDecimals(decimals);
    spin->setSuffix(suffix);
    spin->setKeyboardTracking(false);
    spin->setAccelerated(true);
    return spin;
}

} // namespace

LoadEditor::LoadEditor(TaskDocument* document, QWidget* parent) : QWidget(parent), m_document(document)
{
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(4, 4, 4, 4);
    const QString axes[3] = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
    grid->addWidget(new QLabel(tr("Force at the CM (N):")), 0, 0, 1, 6);
    grid->addWidget(new QLabel(tr("Torque (N·m):")), 2, 0, 1, 6);
    for (int i = 0; i < 3; ++i) {
        m_force[std::size_t(i)] = makeSpin(1e5, 4, QString());
        m_torque[std::size_t(i)] = makeSpin(1e5, 4, QString());
        m_labels[std::size_t(i)] = new QLabel(axes[i]);
        m_labels[std::size_t(i + 3)] = new QLabel(axes[i]);
        grid->addWidget(m_labels[std::size_t(i)], 1, 2 * i);
        grid->addWidget(m_force[std::size_t(i)], 1, 2 * i + 1);
        grid->addWidget(m_labels[std::size_t(i + 3)], 3, 2 * i);
        grid->addWidget(m_torque[std::size_t(i)], 3, 2 * i + 1);
        m_force[std::size_t(i)]->setToolTip(tr("External force on the object along %1 in the hand frame").arg(axes[i]));
        m_torque[std::size_t(i)]->setToolTip(tr("External torque about %1 in the hand frame").arg(axes[i]));
        connect(m_force[std::size_t(i)], &QDoubleSpinBox::valueChanged, this, &LoadEditor::commit);
        connect(m_torque[std::size_t(i)], &QDoubleSpinBox::valueChanged, this, &LoadEditor::commit);
    }
    m_addWeight = new QCheckBox(tr("Add the weight m·g"));
    m_addWeight->setToolTip(tr("Add the object's weight to the force above"));
    connect(m_addWeight, &QCheckBox::toggled, this, &LoadEditor::commit);
    m_weightButton = new QPushButton(tr("Weight from mass"));
    m_weightButton->setToolTip(tr("Set the force to the object's weight m·g"));
    connect(m_weightButton, &QPushButton::clicked, this, &LoadEditor::setWeightFromMass);
    grid->addWidget(m_addWeight, 4, 0, 1, 3);
    grid->addWidget(m_weightButton, 4, 3, 1, 3);
    m_total = new QLabel;
    m_total->setWordWrap(true);
    m_total->setForegroundRole(QPalette::PlaceholderText);
    grid->addWidget(m_total, 5, 0, 1, 6);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    grid->setColumnStretch(5, 1);
    grid->setRowStretch(6, 1);

    connect(document, &TaskDocument::changed, this, [this](TaskParts parts) {
        if (parts & (TaskPart::Load | TaskPart::Object | TaskPart::Hand))
            refresh();
    });
    refresh();
}

void LoadEditor::refresh()
{
    const Task& task = m_document->task();
    const bool planar = task.planar();
    for (int i = 0; i < 3; ++i) {
        const QSignalBlocker f(m_force[std::size_t(i)]);
        const QSignalBlocker t(m_torque[std::size_t(i)]);
        m_force[std::size_t(i)]->setValue(task.forceExt[i]);
        m_torque[std::size_t(i)]->setValue(task.torqueExt[i]);
    }
    // In the plane only fx, fy and τz mean something.
    m_force[2]->setVisible(!planar);
    m_labels[2]->setVisible(!planar);
    m_torque[0]->setVisible(!planar);
    m_labels[3]->setVisible(!planar);
    m_torque[1]->setVisible(!planar);
    m_labels[4]->setVisible(!planar);
    {
        const QSignalBlocker b(m_addWeight);
        m_addWeight->setChecked(task.addWeight);
    }
    const ObjectModel* object = m_document->object();
    m_weightButton->setEnabled(object != nullptr);
    if (object) {
        const Vec3 f = task.externalForce(object->mass());
        m_total->setText(tr("Total force %1 N; the object's weight is %2 N (m = %3 kg).")
                             .arg(planar ? QStringLiteral("(%1, %2)").arg(f.x(), 0, 'g', 4).arg(f.y(), 0, 'g', 4)
                                         : QStringLiteral("(%1, %2, %3)").arg(f.x(), 0, 'g', 4).arg(f.y(), 0, 'g', 4).arg(f.z(), 0, 'g', 4))
                             .arg(object->mass() * task.gravity, 0, 'g', 4)
                             .arg(object->mass(), 0, 'g', 4));
    } else {
        m_total->clear();
    }
}

void LoadEditor::commit()
{
    Load load = loadOf(m_document->task());
    const Load before = load;
    for (int i = 0; i < 3; ++i) {
        // Keep exact values the spin boxes cannot show.
        if (std::abs(m_force[std::size_t(i)]->value() - load.force[i]) > 0.5 * std::pow(10.0, -m_force[0]->decimals()))
            load.force[i] = m_force[std::size_t(i)]->value();
        if (std::abs(m_torque[std::size_t(i)]->value() - load.torque[i]) > 0.5 * std::pow(10.0, -m_torque[0]->decimals()))
            load.torque[i] = m_torque[std::size_t(i)]->value();
    }
    load.addWeight = m_addWeight->isChecked();
    if (load == before)
        return;
    m_document->undoStack()->push(new SetLoadCommand(m_document, load));
}

void LoadEditor::setWeightFromMass()
{
    const ObjectModel* object = m_document->object();
    if (!object)
        return;
    Load load = loadOf(m_document->task());
    load.force = object->mass() * m_document->task().gravity * m_document->task().gravityDirection();
    load.addWeight = false;
    if (load == loadOf(m_document->task()))
        return;
    m_document->undoStack()->push(new SetLoadCommand(m_document, load));
}

} // namespace dexplan::ui

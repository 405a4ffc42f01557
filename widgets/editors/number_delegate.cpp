#include "widgets/editors/number_delegate.h"

#include <QDoubleSpinBox>

namespace dexplan::ui {

NumberDelegate::NumberDelegate(int decimals, double minimum, double maximum, QObject* parent)
    : QStyledItemDelegate(parent), m_decimals(decimals), m_minimum(minimum), m_maximum(maximum)
{
}

QWidget* NumberDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const
{
    auto* spin = new QDoubleSpinBox(parent);
    spin->setDecimals(m_decimals);
    spin->setRange(m_minimum, m_maximum);
    spin->setFrame(false);
    spin->setAlignment(Qt::AlignRight);
    return spin;
}

void NumberDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const
{
    static_cast<QDoubleSpinBox*>(editor)->setValue(index.data(Qt::EditRole).toDouble());
}

void NumberDelegate::setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const
{
    auto* spin = static_cast<QDoubleSpinBox*>(editor);
    spin->interpretText();
    // Unchanged text keeps the exact value behind it (the spin box rounds to its decimals).
    const double shown = QString::number(index.data(Qt::EditRole).toDouble(), 'f', m_decimals).toDouble();
    if (spin->value() == shown)
        return;
    model->setData(index, spin->value(), Qt::EditRole);
}

} // namespace dexplan::ui

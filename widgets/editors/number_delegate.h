#pragma once

#include <QStyledItemDelegate>

namespace dexplan::ui {

/// Edits numbers in a table with a spin box of a given precision and range.
class NumberDelegate : public QStyledItemDelegate {
    Q_OBJECT
public:
    NumberDelegate(int decimals, double minimum, double maximum, QObject* parent = nullptr);

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;

private:
    int m_decimals;
    double m_minimum, m_maximum;
};

} // namespace dexplan::ui

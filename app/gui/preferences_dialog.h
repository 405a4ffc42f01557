#pragma once

#include <QDialog>

class QComboBox;
class QLabel;
class QSpinBox;

namespace dexplan::app {

/// The preferences: the interface language (applied on the next start) and the planner's threads.
class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget* parent = nullptr);

    /// The language chosen: "" (the system's), "en" or "de".
    QString language() const;

    void accept() override;

private:
    QComboBox* m_language;
    QSpinBox* m_threads;
    QLabel* m_restartNote;
    QString m_initialLanguage;
};

} // namespace dexplan::app

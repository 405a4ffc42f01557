#include "app/gui/preferences_dialog.h"

#include "app/gui/settings.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

namespace dexplan::app {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Preferences"));
    QSettings settings;
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_language = new QComboBox;
    m_language->addItem(tr("System default"), QString());
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
    m_initialLanguage = settings.value(settings::kLanguage).toString();
    m_language->setCurrentIndex(std::max(0, m_language->findData(m_initialLanguage)));
    form->addRow(tr("Language:"), m_language);
    m_threads = new QSpinBox;
    m_threads->setRange(0, 1024);
    m_threads->setSpecialValueText(tr("all cores (%1)").arg(QThread::idealThreadCount()));
    m_threads->setValue(settings.value(settings::kThreads, 0).toInt());
    m_threads->setToolTip(tr("Threads the planner uses"));
    form->addRow(tr("Planner threads:"), m_threads);
    layout->addLayout(form);
    m_restartNote = new QLabel(tr("The language changes when Dexplan is started next."));
    m_restartNote->setWordWrap(true);
    m_restartNote->setVisible(false);
    layout->addWidget(m_restartNote);
    connect(m_language, &QComboBox::currentIndexChanged, this,
            [this] { m_restartNote->setVisible(language() != m_initialLanguage); });
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

QString PreferencesDialog::language() const
{
    return m_language->currentData().toString();
}

void PreferencesDialog::accept()
{
    QSettings settings;
    settings.setValue(settings::kLanguage, language());
    settings.setValue(settings::kThreads, m_threads->value());
    QDialog::accept();
}

} // namespace dexplan::app

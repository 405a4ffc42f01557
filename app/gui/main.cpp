// The desktop application: parses the command line, sets up Qt, Coin and the translations, and
// shows the main window. With --screenshot it renders one state into an image and exits.

#include "app/gui/main_window.h"
#include "app/gui/settings.h"
#include "widgets/editors/task_document.h"
#include "widgets/jobs/planning_job.h"
#include "widgets/results/results_panel.h"
#include "widgets/viewer/viewport.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QTranslator>

#include <cstdio>
#include <memory>

namespace {

void installTranslations(QApplication& app, const QString& language)
{
    const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
    auto* own = new QTranslator(&app);
    if (own->load(locale, QStringLiteral("dexplan"), QStringLiteral("_"), QStringLiteral(":/i18n")))
        app.installTranslator(own);
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(qt);
}

// What --screenshot does once the task is open: plan, choose what to show, grab, quit.
struct Screenshot {
    QString file;
    bool plan = false;
    int candidate = -1;          // -1: the best start pose's best candidate
    int via = 0;
    QString view;
    QStringList layers;
    QString tab;
    int resultsHeight = 0;       // 0: as laid out
};

void finishScreenshot(dexplan::app::MainWindow& window, const Screenshot& shot)
{
    using dexplan::ui::ResultsPanel;
    using dexplan::ui::Viewport;
    if (shot.candidate >= 0)
        window.resultsPanel()->selectCandidate(shot.candidate);
    if (shot.via > 0 && window.result())
        window.showCandidate(shot.candidate >= 0 ? shot.candidate : window.resultsPanel()->selectedCandidate(), shot.via);
    if (shot.tab == QLatin1String("poses"))
        window.resultsPanel()->showTab(ResultsPanel::Tab::StartPoses);
    else if (shot.tab == QLatin1String("candidates"))
        window.resultsPanel()->showTab(ResultsPanel::Tab::Candidates);
    else if (shot.tab == QLatin1String("via"))
        window.resultsPanel()->showTab(ResultsPanel::Tab::ViaPoints);
    else if (shot.tab == QLatin1String("heatmap"))
        window.resultsPanel()->showTab(ResultsPanel::Tab::HeatMap);
    else if (shot.tab == QLatin1String("chart"))
        window.resultsPanel()->showTab(ResultsPanel::Tab::Chart);
    if (shot.resultsHeight > 0)
        window.setResultsHeight(shot.resultsHeight);
    // Let layouts settle and the view render, then grab.
    QTimer::singleShot(600, &window, [&window, shot] {
        const QImage image = window.grabWindow();
        const bool ok = !image.isNull() && image.save(shot.file);
        if (!ok)
            std::fprintf(stderr, "dexplan: cannot write %s\n", qPrintable(shot.file));
        QCoreApplication::exit(ok ? 0 : 1);
    });
}

} // namespace

int main(int argc, char** argv)
{
    dexplan::ui::Viewport::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Dexplan"));
    QApplication::setApplicationName(QStringLiteral("Dexplan"));
    QApplication::setApplicationVersion(QStringLiteral(DEXPLAN_VERSION));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/dexplan.svg")));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Plans in-hand manipulation for multi-fingered robot hands."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("task"), QStringLiteral("A task file (.json) to open."));
    const QCommandLineOption language(QStringLiteral("language"), QStringLiteral("Interface language for this run (en, de)."),
                                      QStringLiteral("code"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("Open the task, render, save the window to FILE and exit."),
                                        QStringLiteral("file"));
    const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Window size for --screenshot (default 1280x800)."),
                                  QStringLiteral("WxH"), QStringLiteral("1280x800"));
    const QCommandLineOption plan(QStringLiteral("plan"), QStringLiteral("With --screenshot: plan the task first."));
    const QCommandLineOption candidate(QStringLiteral("candidate"),
                                       QStringLiteral("With --plan: show this candidate (index into the result)."),
                                       QStringLiteral("index"));
    const QCommandLineOption via(QStringLiteral("via"), QStringLiteral("With --plan: show this via point."), QStringLiteral("index"));
    const QCommandLineOption view(QStringLiteral("view"), QStringLiteral("Camera: front, side, top, iso or 2d."),
                                  QStringLiteral("name"));
    const QCommandLineOption layers(QStringLiteral("layers"),
                                    QStringLiteral("Extra layers to show: shell, workspace (comma-separated)."),
                                    QStringLiteral("list"));
    const QCommandLineOption tab(QStringLiteral("tab"),
                                 QStringLiteral("Results tab to show: poses, candidates, via, heatmap, chart."),
                                 QStringLiteral("name"));
    const QCommandLineOption resultsHeight(QStringLiteral("results-height"),
                                           QStringLiteral("With --screenshot: height of the results panel in pixels."),
                                           QStringLiteral("pixels"));
    parser.addOptions({language, screenshot, size, plan, candidate, via, view, layers, tab, resultsHeight});
    parser.process(app);

    // A screenshot run neither reads nor writes the user's settings.
    std::unique_ptr<QTemporaryDir> scratchSettings;
    if (parser.isSet(screenshot)) {
        scratchSettings = std::make_unique<QTemporaryDir>();
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, scratchSettings->path());
    }
    installTranslations(app, parser.isSet(language) ? parser.value(language)
                                                    : QSettings().value(dexplan::app::settings::kLanguage).toString());

    dexplan::app::MainWindow window;
    Screenshot shot;
    if (parser.isSet(screenshot)) {
        shot.file = parser.value(screenshot);
        window.setQuiet(true);
        shot.plan = parser.isSet(plan);
        shot.candidate = parser.isSet(candidate) ? parser.value(candidate).toInt() : -1;
        shot.via = parser.isSet(via) ? parser.value(via).toInt() : 0;
        shot.tab = parser.value(tab);
        const QStringList wh = parser.value(size).split(QLatin1Char('x'));
        if (wh.size() == 2)
            window.resize(wh[0].toInt(), wh[1].toInt());
        shot.resultsHeight = parser.value(resultsHeight).toInt();
    }
    window.show();

    const QStringList positional = parser.positionalArguments();
    if (!positional.isEmpty() && !window.openFile(positional.front(), parser.isSet(screenshot))) {
        if (parser.isSet(screenshot)) {
            std::fprintf(stderr, "dexplan: cannot open %s\n", qPrintable(positional.front()));
            return 1;
        }
    }
    const QString viewName = parser.value(view);
    auto applyView = [&window, viewName] {
        using dexplan::ui::Viewport;
        if (viewName == QLatin1String("front"))
            window.viewport()->setStandardView(Viewport::StandardView::Front);
        else if (viewName == QLatin1String("side"))
            window.viewport()->setStandardView(Viewport::StandardView::Right);
        else if (viewName == QLatin1String("top"))
            window.viewport()->setStandardView(Viewport::StandardView::Top);
        else if (viewName == QLatin1String("iso"))
            window.viewport()->setStandardView(Viewport::StandardView::Iso);
        else if (viewName == QLatin1String("2d"))
            window.viewport()->setPlanarMode(true);
    };
    applyView();
    for (const QString& layer : parser.value(layers).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QString name = layer.trimmed();
        for (QAction* action : window.findChildren<QAction*>()) {
            if ((name == QLatin1String("shell") && action->shortcut() == QKeySequence(QStringLiteral("S")))
                || (name == QLatin1String("workspace") && action->shortcut() == QKeySequence(QStringLiteral("W"))))
                action->setChecked(true);
        }
    }

    if (parser.isSet(screenshot)) {
        if (shot.plan) {
            QObject::connect(&window, &dexplan::app::MainWindow::planningEnded, &window,
                             [&window, shot] { finishScreenshot(window, shot); });
            QTimer::singleShot(0, &window, [&window] {
                if (!window.startPlanning()) {
                    std::fprintf(stderr, "dexplan: cannot plan the task\n");
                    QCoreApplication::exit(1);
                }
            });
        } else if (parser.value(layers).contains(QLatin1String("workspace"))) {
            // The workspace maps are built in the background: wait for them.
            QObject::connect(&window, &dexplan::app::MainWindow::workspaceShown, &window,
                             [&window, shot] { finishScreenshot(window, shot); });
        } else {
            QTimer::singleShot(0, &window, [&window, shot] { finishScreenshot(window, shot); });
        }
    }
    return app.exec();
}

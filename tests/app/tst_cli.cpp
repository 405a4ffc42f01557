// dexplan-cli as a user runs it: verbs, options, exit codes, output files and error messages.

#include "core/planning/result_io.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

const QString kCli = QStringLiteral(DEXPLAN_CLI);
const QString kTasks = QStringLiteral(DEXPLAN_SAMPLES_DIR "/tasks");

struct Run {
    int exitCode = -1;
    QString out, err;
};

Run cli(const QStringList& args, int timeoutMs = 300000)
{
    QProcess p;
    p.start(kCli, args);
    if (!p.waitForFinished(timeoutMs))
        qFatal("dexplan-cli did not finish");
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

QJsonObject readJson(const QString& file)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void usageErrors_data();
    void usageErrors();
    void helpAfterACommand_data();
    void helpAfterACommand();
    void infoDescribesTheTask();
    void planProblem1WritesEverything();
    void heatMapOfAStartRegion();
    void badTaskNamesTheFileAndPlace();
    void shardsMergeToTheSingleRun();
    void threadsGiveIdenticalFiles();

private:
    QTemporaryDir m_dir;
    QString m_cache;
};

void TestCli::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_cache = m_dir.filePath("cache");
}

void TestCli::usageErrors_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("no command") << QStringList{} << "no command given";
    QTest::newRow("unknown command") << QStringList{"frobnicate"} << "unknown command 'frobnicate'";
    QTest::newRow("plan without output") << QStringList{"plan", kTasks + "/paper_problem1_2d.json"} << "plan needs -o RESULT.json";
    QTest::newRow("bad threads") << QStringList{"plan", "t.json", "-o", "r.json", "--threads", "0"}
                                 << "--threads needs a positive number";
    QTest::newRow("bad shard") << QStringList{"plan", "t.json", "-o", "r.json", "--shard", "3/2"}
                               << "--shard needs K/N with 1 <= K <= N";
    QTest::newRow("unknown option") << QStringList{"plan", "t.json", "--fast"} << "unknown option --fast";
}

void TestCli::usageErrors()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Run r = cli(args);
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(r.err.contains("usage:"));
}

void TestCli::helpAfterACommand_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::newRow("alone") << QStringList{"--help"};
    QTest::newRow("plan") << QStringList{"plan", "--help"};
    QTest::newRow("plan with a task") << QStringList{"plan", "t.json", "-h"};
    QTest::newRow("maps") << QStringList{"maps", "--help"};
    QTest::newRow("merge") << QStringList{"merge", "-o", "r.json", "--help"};
}

void TestCli::helpAfterACommand()
{
    QFETCH(QStringList, args);
    const Run r = cli(args);
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("usage:") && r.out.contains("plan options:"), qPrintable(r.out));
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
}

void TestCli::infoDescribesTheTask()
{
    const Run r = cli({"info", kTasks + "/paper_problem1_2d.json"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("problem     1"), qPrintable(r.out));
    QVERIFY(r.out.contains("planar2d"));
    QVERIFY(r.out.contains("* left"));
    QVERIFY(r.out.contains("* right"));
    QVERIFY(r.out.contains("left_j1"));
    QVERIFY(r.out.contains("rectangle"));
    QVERIFY(r.out.contains("start poses 9"));
    QVERIFY(r.out.contains("8 given"));
}

void TestCli::planProblem1WritesEverything()
{
    const QString out = m_dir.filePath("p1.json"), csv = m_dir.filePath("p1.csv"), png = m_dir.filePath("p1.png");
    const Run r = cli({"plan", kTasks + "/paper_problem1_2d.json", "-o", out, "--csv", csv, "--heatmap", png, "--cache",
                       m_cache, "-v"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject j = readJson(out);
    QCOMPARE(j["format"].toString(), QString("dexplan-result"));
    QCOMPARE(j["problem"].toInt(), 1);
    QCOMPARE(j["start_poses"].toArray().size(), 9);
    QCOMPARE(j["candidates"].toArray().size(), 72); // Problem 1 with given grasps: every candidate
    QVERIFY(j["max_quality"].toDouble() > 0.0);
    QCOMPARE(j["parameters"].toObject()["force_model"].toString(), QString("min-norm"));
    const QJsonObject best = j["candidates"].toArray().first().toObject();
    QVERIFY(best["valid"].toBool());
    QCOMPARE(best["rank"].toInt(), 1);
    QCOMPARE(best["via"].toArray().size(), j["parameters"].toObject()["via_points"].toInt());

    QFile c(csv);
    QVERIFY(c.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(c.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 10);
    QVERIFY(lines.first().startsWith("index,x_m,y_m,z_m"));

    // Problem 1 has no start region: the heat map is declined with a warning.
    QVERIFY(!QFile::exists(png));
    QVERIFY(r.err.contains("no heat map written"));

    // A second run reads the maps from the cache.
    QVERIFY(!QDir(m_cache).entryList({"maps-*.bin"}).isEmpty());
    const Run again = cli({"plan", kTasks + "/paper_problem1_2d.json", "-o", out, "--cache", m_cache, "-q"});
    QCOMPARE(again.exitCode, 0);
    QCOMPARE(again.err, QString());
}

void TestCli::heatMapOfAStartRegion()
{
    const QString png = m_dir.filePath("p3.png");
    const Run r = cli({"plan", kTasks + "/dlr_problem3_sphere.json", "-o", m_dir.filePath("p3.json"), "--heatmap", png,
                       "--heatmap-axes", "xz", "--cache", m_cache, "-q"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QFile p(png);
    QVERIFY(p.open(QIODevice::ReadOnly));
    QCOMPARE(p.read(8), QByteArray("\x89PNG\r\n\x1a\n", 8));
}

void TestCli::badTaskNamesTheFileAndPlace()
{
    const QString bad = m_dir.filePath("bad.json");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\n  \"format\": \"dexplan-task\",\n  \"version\": 1,\n  \"name\": [\n");
    f.close();
    const Run r = cli({"plan", bad, "-o", m_dir.filePath("x.json")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(bad), qPrintable(r.err));
    QVERIFY(!QFile::exists(m_dir.filePath("x.json")));

    const Run missing = cli({"info", m_dir.filePath("nowhere.json")});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY(missing.err.contains("nowhere.json"));
}

void TestCli::shardsMergeToTheSingleRun()
{
    const QString task = kTasks + "/paper_problem1_2d.json";
    const QString whole = m_dir.filePath("whole.json");
    QCOMPARE(cli({"plan", task, "-o", whole, "--no-timings", "--cache", m_cache, "-q"}).exitCode, 0);
    QStringList slices;
    for (int k = 1; k <= 2; ++k) {
        slices << m_dir.filePath(QString("slice%1.json").arg(k));
        const Run r = cli({"plan", task, "-o", slices.last(), "--shard", QString("%1/2").arg(k), "--cache", m_cache, "-q"});
        QVERIFY(r.exitCode == 0 || r.exitCode == 6);
    }
    const QString merged = m_dir.filePath("merged.json");
    const Run m = cli(QStringList{"merge", "-o", merged} + slices);
    QVERIFY2(m.exitCode == 0, qPrintable(m.err));
    // Same content as the single run, timings aside.
    auto a = dexplan::readResult(merged.toStdString());
    auto b = dexplan::readResult(whole.toStdString());
    QVERIFY(a && b);
    QCOMPARE(dexplan::resultToJson(*a, false), dexplan::resultToJson(*b, false));

    const Run twice = cli(QStringList{"merge", "-o", merged, slices.first(), slices.first()});
    QCOMPARE(twice.exitCode, 2);
    QVERIFY(twice.err.contains("given twice"));
}

void TestCli::threadsGiveIdenticalFiles()
{
    const QString task = kTasks + "/paper_problem1_2d.json";
    QByteArray files[2];
    for (int t = 1; t <= 2; ++t) {
        const QString out = m_dir.filePath(QString("t%1.json").arg(t));
        QCOMPARE(cli({"plan", task, "-o", out, "--threads", QString::number(t), "--no-timings", "--cache", m_cache, "-q"})
                     .exitCode,
                 0);
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        files[t - 1] = f.readAll();
    }
    QVERIFY(!files[0].isEmpty());
    QCOMPARE(files[0], files[1]);
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"

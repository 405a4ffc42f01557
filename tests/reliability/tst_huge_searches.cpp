// Searches that would not fit: dexplan-cli must refuse them up front (exit code 3, or 2 for a
// task the reader refuses) with the estimate and what to shrink, quickly and in little memory,
// and write no result file.

#include "tests/reliability/cli_runner.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using reliability::CliRun;
using reliability::runCli;

namespace {

const QString kSamples = QStringLiteral(DEXPLAN_SAMPLES_DIR);
const QString kShrink = "; reduce the start region, its steps, the orientations or the point count";

QJsonObject readSample(const QString& name)
{
    QFile f(kSamples + "/tasks/" + name);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(name));
    QJsonObject t = QJsonDocument::fromJson(f.readAll()).object();
    QJsonObject hand = t["hand"].toObject();
    hand["profile"] = QDir::cleanPath(kSamples + "/tasks/" + hand["profile"].toString());
    t["hand"] = hand;
    return t;
}

/// t with t[section][key] (or t[section][sub][key]) set.
void set(QJsonObject& t, const QString& section, const QString& sub, const QString& key, const QJsonValue& v)
{
    QJsonObject s = t[section].toObject();
    if (sub.isEmpty()) {
        s[key] = v;
    } else {
        QJsonObject o = s[sub].toObject();
        if (v.isUndefined())
            o.remove(key);
        else
            o[key] = v;
        s[sub] = o;
    }
    t[section] = s;
}

QString describe(const CliRun& r)
{
    return QString("exit %1%2 after %3 ms; stderr:\n%4")
        .arg(r.exitCode)
        .arg(r.finished ? (r.crashed ? " (crashed)" : "") : " (killed: no answer in time)")
        .arg(r.elapsedMs)
        .arg(QString::fromUtf8(r.err.right(2000)));
}

QString lastLine(const QByteArray& err)
{
    const QList<QByteArray> lines = err.trimmed().split('\n');
    return QString::fromUtf8(lines.isEmpty() ? QByteArray() : lines.last());
}

} // namespace

class TestHugeSearches : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void refusedUpFront_data();
    void refusedUpFront();
    void infoShowsTheEstimate();

private:
    QString write(const QString& name, const QJsonObject& task);
    QTemporaryDir m_dir;
};

void TestHugeSearches::initTestCase()
{
    QVERIFY(m_dir.isValid());
}

QString TestHugeSearches::write(const QString& name, const QJsonObject& task)
{
    const QString file = m_dir.filePath(name + ".json");
    QFile f(file);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(task).toJson()) <= 0)
        qFatal("cannot write %s", qPrintable(file));
    return file;
}

void TestHugeSearches::refusedUpFront_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QJsonObject>("task");
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("pattern"); // the last line of stderr after the file's name, a regular expression

    // The estimate after its pose and via point counts, then what to shrink.
    const QString rest = "[0-9]+ per-finger checks, [0-9]+ MiB, [0-9]+ s" + QRegularExpression::escape(kShrink) + "$";
    QJsonObject p3 = readSample("paper_problem3_2d.json");

    QJsonObject box = p3;
    set(box, "problem", "region", "step", QJsonArray{0.001, 0.001, 0.05});
    QTest::newRow("7.5 million start poses: memory") << "box" << box << QStringList() << 3
                                                     << "problem\\.region: the search would need about 7505501 start poses × 11 via "
                                                        "points, " + rest;

    QJsonObject medium = p3;
    set(medium, "problem", "region", "step", QJsonArray{0.01, 0.01, 0.05});
    QTest::newRow("75551 start poses against --time-limit 60") << "medium" << medium << QStringList{"--time-limit", "60"} << 3
                                                               << "problem\\.region: the search would take about 75551 start poses × 11 "
                                                                  "via points, " + rest;

    QJsonObject beyond = p3;
    set(beyond, "problem", "region", "step", QJsonArray{0.0001, 0.0001, 0.05});
    QTest::newRow("750 million start poses: refused by the reader")
        << "beyond" << beyond << QStringList() << 2
        << QString("problem\\.region: the region has 7\\.5e\\+08 start poses \\(30001 × 25001 × 1 positions × 1 orientations\\), "
                   "more than the limit of 10000000; use larger steps or a smaller box$");

    QJsonObject p2 = readSample("paper_problem2_dlr.json");
    set(p2, "planner", "", "map_resolution", 0.004);
    QTest::newRow("the paper's Problem 2 against --time-limit 1")
        << "p2" << p2 << QStringList{"--time-limit", "1"} << 3
        << "problem\\.region: the search would take about 90552 start poses × 10 via points, " + rest;

    QJsonObject automatic = p3;
    set(automatic, "problem", "region", "automatic", true);
    set(automatic, "problem", "region", "min", QJsonValue::Undefined);
    set(automatic, "problem", "region", "max", QJsonValue::Undefined);
    set(automatic, "problem", "region", "step", QJsonArray{0.00001, 0.00001, 0.05});
    // Counted over a box inside the maps' (from the fingertips' reach) before any map is built: about
    // 2·10¹¹ poses, which sampling would try to allocate.
    QTest::newRow("an automatic region with a 10 µm step")
        << "automatic" << automatic << QStringList() << 3
        << "problem\\.region: the automatic region gives a search of about [0-9]{12} start poses × 11 via points, "
           "[0-9]+ per-finger checks, [0-9]+ MiB, [0-9]+ s \\(more than the limit of 10000000 start poses\\); give a box, "
           "coarser steps or fewer orientations$";

    // Grids of about 10¹³ voxels: refused from the fingertips' reach before one is allocated.
    QJsonObject voxels = p3;
    set(voxels, "planner", "", "map_resolution", 1e-6);
    set(voxels, "problem", "region", "step", QJsonArray{0.5, 0.5, 0.05});
    QTest::newRow("a 1 µm map resolution")
        << "voxels" << voxels << QStringList() << 3
        << "planner\\.map_resolution: a map resolution of 1e-06 m gives workspace maps of about [0-9.]+e\\+[0-9]+ voxels, "
           "[0-9.]+e\\+[0-9]+ MiB, more than the limit of 2048 MiB; use a coarser map_resolution \\(at least 0\\.[0-9]+ m\\)$";
}

void TestHugeSearches::refusedUpFront()
{
    QFETCH(QString, name);
    QFETCH(QJsonObject, task);
    QFETCH(QStringList, options);
    QFETCH(int, exitCode);
    QFETCH(QString, pattern);
    const QString file = write(name, task);
    const QString out = m_dir.filePath(name + ".result.json");
    // Refusing takes seconds and little memory, whatever the search would need.
    const CliRun r = runCli(QStringList{"plan", file, "-o", out, "--no-cache", "-q"} + options, 30000, 1024);
    // The message names the task file, then the field to change.
    const QRegularExpression expected("^dexplan-cli: " + QRegularExpression::escape(file) + ": " + pattern);
    QVERIFY(expected.isValid());
    QVERIFY2(r.exitCode == exitCode, qPrintable(describe(r)));
    QVERIFY2(expected.match(lastLine(r.err)).hasMatch(), qPrintable(lastLine(r.err)));
    QVERIFY(!QFile::exists(out));
    QVERIFY2(r.elapsedMs < 20000 * reliability::kSlowdown, qPrintable(describe(r)));
}

void TestHugeSearches::infoShowsTheEstimate()
{
    // What plan would refuse, info describes, with the same estimate.
    QJsonObject box = readSample("paper_problem3_2d.json");
    set(box, "problem", "region", "step", QJsonArray{0.001, 0.001, 0.05});
    const CliRun r = runCli({"info", write("info", box)}, 30000, 1024);
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    QVERIFY2(r.out.contains("start poses 7505501\n"), r.out.constData());
    const QRegularExpression line(R"(estimate    7505501 start poses × 11 via points, [0-9]+ per-finger checks, ([0-9]+) MiB, [0-9]+ s\n)");
    const QRegularExpressionMatch m = line.match(QString::fromUtf8(r.out));
    QVERIFY2(m.hasMatch(), r.out.constData());
    QVERIFY(m.captured(1).toLongLong() > 2048); // above the CLI's memory limit, which is why plan refuses it
}

QTEST_GUILESS_MAIN(TestHugeSearches)
#include "tst_huge_searches.moc"

// Replays every input the fuzzers keep (fuzz/regressions: inputs that once broke a reader;
// fuzz/corpus: the seed corpora) through the fuzz targets' bodies, each in a process of its own
// (this executable again, with --replay) with a time limit, so that a crash, a hang or a broken
// promise fails its own row.

#include "fuzz/fuzz_targets.h"

#include <QCoreApplication>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTest>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path kFuzz = fs::path(DEXPLAN_FUZZ_DIR);
constexpr const char* kTargets[] = {"task", "hand_profile", "urdf", "mesh", "result"};
constexpr int kSecondsPerInput = 30;
/// A replay whose body reports a broken promise exits with this (a sanitizer's report exits with 1).
constexpr int kBrokenPromise = 3;

/// Inputs that still break a reader, with the bug they show (the row then fails as expected, and
/// passes unexpectedly, which fails the test, once the bug is fixed: remove the entry then).
const std::map<std::string, std::string> kKnownBugs = {};

std::string readFile(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

/// The child's side: one input through one body.
int replayOne(const char* target, const char* file)
{
    const dexplan::fuzz::Body body = dexplan::fuzz::bodyByName(target);
    if (!body)
        return 2;
    const std::string broken = body(readFile(file));
    if (broken.empty())
        return 0;
    std::fputs(broken.c_str(), stdout);
    return kBrokenPromise;
}

/// The parent's side: what went wrong replaying the input in a child, empty if nothing.
QString replayInChild(const QString& target, const QString& file)
{
    QProcess child;
    child.setProcessChannelMode(QProcess::SeparateChannels);
    // Under AddressSanitizer, the one leak known inside assimp is not the reader's (fuzz/lsan.supp).
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (!env.contains("LSAN_OPTIONS"))
        env.insert("LSAN_OPTIONS", QString::fromStdString("suppressions=" + (kFuzz / "lsan.supp").string()));
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {"--replay", target, file});
    if (!child.waitForFinished(kSecondsPerInput * 1000)) {
        child.kill();
        child.waitForFinished();
        return QString("no answer within %1 s").arg(kSecondsPerInput);
    }
    const QString err = QString::fromUtf8(child.readAllStandardError()).right(3000);
    if (child.exitStatus() == QProcess::CrashExit)
        return "crashed:\n" + err;
    if (child.exitCode() == kBrokenPromise)
        return QString::fromUtf8(child.readAllStandardOutput());
    if (child.exitCode() != 0)
        return QString("exited with %1:\n%2").arg(child.exitCode()).arg(err);
    return {};
}

} // namespace

class TestFuzzRegressions : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void replay_data();
    void replay();
    void childrenReportWhatWentWrong();
};

void TestFuzzRegressions::initTestCase()
{
    for (const char* t : kTargets)
        QVERIFY2(dexplan::fuzz::bodyByName(t), t);
    QVERIFY(fs::is_directory(kFuzz / "corpus"));
}

void TestFuzzRegressions::replay_data()
{
    QTest::addColumn<QString>("target");
    QTest::addColumn<QString>("file");
    int rows = 0;
    for (const char* kind : {"regressions", "corpus"})
        for (const char* t : kTargets) {
            const fs::path dir = kFuzz / kind / t;
            if (!fs::is_directory(dir))
                continue;
            std::vector<fs::path> files;
            for (const auto& e : fs::directory_iterator(dir))
                if (e.is_regular_file())
                    files.push_back(e.path());
            std::sort(files.begin(), files.end());
            for (const fs::path& f : files) {
                const std::string name = std::string(kind) + "/" + t + "/" + f.filename().string();
                QTest::newRow(name.c_str()) << QString(t) << QString::fromStdString(f.string());
                ++rows;
            }
        }
    QVERIFY2(rows > 20, "the seed corpora are missing");
}

void TestFuzzRegressions::replay()
{
    QFETCH(QString, target);
    QFETCH(QString, file);
    const QString problem = replayInChild(target, file);
    if (const auto bug = kKnownBugs.find(QTest::currentDataTag()); bug != kKnownBugs.end())
        QEXPECT_FAIL("", bug->second.c_str(), Abort);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestFuzzRegressions::childrenReportWhatWentWrong()
{
    // The oracle itself: good inputs pass, broken ones are reported, unknown targets refused.
    using namespace dexplan::fuzz;
    QCOMPARE(QString::fromStdString(taskInput("{")), QString()); // an error with a message is fine
    QCOMPARE(QString::fromStdString(meshInput("")), QString());
    const std::string cube = readFile(kFuzz / "corpus" / "mesh" / "stl_tiny_cube");
    QVERIFY(!cube.empty());
    QCOMPARE(QString::fromStdString(meshInput(cube)), QString());
    const QString file = QString::fromStdString((kFuzz / "corpus" / "mesh" / "stl_tiny_cube").string());
    QCOMPARE(replayInChild("mesh", file), QString());
    QVERIFY(replayInChild("no_such_target", file).startsWith("exited with 2"));
}

int main(int argc, char** argv)
{
    if (argc == 4 && std::string(argv[1]) == "--replay")
        return replayOne(argv[2], argv[3]);
    QCoreApplication app(argc, argv);
    TestFuzzRegressions test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_fuzz_regressions.moc"

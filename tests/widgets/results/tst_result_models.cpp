#include "sample_result.h"
#include "widgets/results/candidate_table_model.h"
#include "widgets/results/result_roles.h"
#include "widgets/results/result_text.h"
#include "widgets/results/start_pose_table_model.h"
#include "widgets/results/via_point_table_model.h"

#include <QAbstractItemModelTester>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace dexplan;
using namespace dexplan::ui;

class TestResultModels : public QObject {
    Q_OBJECT
private slots:
    void emptyModels();
    void startPoseRows();
    void startPoseHeaders_data();
    void startPoseHeaders();
    void startPoseValues_data();
    void startPoseValues();
    void startPoseReasons_data();
    void startPoseReasons();
    void candidateValues_data();
    void candidateValues();
    void sortByPenalty_data();
    void sortByPenalty();
    void filterValidAndPose_data();
    void filterValidAndPose();
    void viaPointValues();
    void torqueRatios_data();
    void torqueRatios();
    void modelsPassTester();
};

void TestResultModels::emptyModels()
{
    StartPoseTableModel poses;
    CandidateTableModel candidates;
    ViaPointTableModel via;
    QCOMPARE(poses.rowCount(), 0);
    QCOMPARE(candidates.rowCount(), 0);
    QCOMPARE(via.rowCount(), 0);
    QCOMPARE(via.columnCount(), int(ViaPointTableModel::FirstFingerColumn));
    via.setResult(test::makeSampleResult());
    QCOMPARE(via.rowCount(), 0); // no candidate chosen yet
}

void TestResultModels::startPoseRows()
{
    StartPoseTableModel model;
    auto result = test::makeSampleResult();
    model.setResult(result);
    QCOMPARE(model.rowCount(), test::kGridX * test::kGridY);
    QCOMPARE(model.columnCount(), int(StartPoseTableModel::ColumnCount));
    model.setResult(nullptr);
    QCOMPARE(model.rowCount(), 0);
}

void TestResultModels::startPoseHeaders_data()
{
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("header");
    QTest::newRow("x") << int(StartPoseTableModel::X) << QStringLiteral("x (m)");
    QTest::newRow("theta in a planar result") << int(StartPoseTableModel::Yaw) << QStringLiteral("θ (°)");
    QTest::newRow("set") << int(StartPoseTableModel::Set) << QStringLiteral("Set");
    QTest::newRow("best P") << int(StartPoseTableModel::BestPenalty) << QStringLiteral("Best P");
    QTest::newRow("best grasp") << int(StartPoseTableModel::BestGrasp) << QStringLiteral("Best grasp");
}

void TestResultModels::startPoseHeaders()
{
    QFETCH(int, column);
    QFETCH(QString, header);
    StartPoseTableModel model;
    model.setResult(test::makeSampleResult());
    QCOMPARE(model.headerData(column, Qt::Horizontal).toString(), header);
}

void TestResultModels::startPoseValues_data()
{
    QTest::addColumn<int>("ix");
    QTest::addColumn<int>("iy");
    QTest::newRow("invalid corner") << 0 << 0;
    QTest::newRow("optimum") << 2 << 1;
    QTest::newRow("ordinary") << 1 << 2;
    QTest::newRow("other invalid corner") << 3 << 2;
}

void TestResultModels::startPoseValues()
{
    QFETCH(int, ix);
    QFETCH(int, iy);
    StartPoseTableModel model;
    auto result = test::makeSampleResult();
    model.setResult(result);
    const int row = test::poseIndex(ix, iy);
    const double p = test::cellPenalty(ix, iy);
    auto value = [&](int column, int role) { return model.data(model.index(row, column), role); };
    QCOMPARE(value(StartPoseTableModel::X, SortRole).toDouble(), -0.5 + 0.25 * ix);
    QCOMPARE(value(StartPoseTableModel::Y, SortRole).toDouble(), 1.0 + 0.5 * iy);
    QCOMPARE(value(StartPoseTableModel::X, Qt::DisplayRole).toString(), QLocale().toString(-0.5 + 0.25 * ix, 'f', 4));
    QCOMPARE(value(StartPoseTableModel::BestPenalty, SortRole).toDouble(), p);
    QCOMPARE(value(StartPoseTableModel::Yaw, Qt::DisplayRole).toString(), QLocale().toString(0.0, 'f', 1));
    if (std::isfinite(p)) {
        QCOMPARE(value(StartPoseTableModel::Set, Qt::DisplayRole).toString(), QStringLiteral("X_final"));
        QCOMPARE(value(StartPoseTableModel::BestGrasp, Qt::DisplayRole).toString(), QStringLiteral("G%1").arg(row));
        QCOMPARE(value(StartPoseTableModel::BestPenalty, Qt::DisplayRole).toString(), QLocale().toString(p, 'f', 4));
    } else {
        QCOMPARE(value(StartPoseTableModel::Set, Qt::DisplayRole).toString(), QStringLiteral("X_reach"));
        QCOMPARE(value(StartPoseTableModel::BestGrasp, Qt::DisplayRole).toString(), QStringLiteral("—"));
        QCOMPARE(value(StartPoseTableModel::BestPenalty, Qt::DisplayRole).toString(), QStringLiteral("—"));
    }
    QCOMPARE(value(0, PoseIndexRole).toInt(), row);
}

void TestResultModels::startPoseReasons_data()
{
    QTest::addColumn<int>("pose");
    QTest::addColumn<bool>("evaluated");
    QTest::addColumn<QString>("reason");
    QTest::addColumn<QString>("set");
    QTest::newRow("valid") << test::kOptimumPose << true << QString() << QStringLiteral("X_final");
    QTest::newRow("rejected") << test::poseIndex(0, 0) << true
                              << ResultText::rejection(Rejection::FingerCollision) + QStringLiteral(" at via point 1")
                              << QStringLiteral("X_reach");
    QTest::newRow("not evaluated") << test::poseIndex(1, 1) << false << QStringLiteral("not evaluated (stopped)")
                                   << QStringLiteral("—");
}

void TestResultModels::startPoseReasons()
{
    QFETCH(int, pose);
    QFETCH(bool, evaluated);
    QFETCH(QString, reason);
    QFETCH(QString, set);
    auto result = test::makeSampleResult();
    result->poses[std::size_t(pose)].evaluated = evaluated;
    StartPoseTableModel model;
    model.setResult(result);
    QCOMPARE(model.data(model.index(pose, StartPoseTableModel::Reason)).toString(), reason);
    QCOMPARE(model.data(model.index(pose, StartPoseTableModel::Set)).toString(), set);
    QCOMPARE(model.data(model.index(pose, StartPoseTableModel::Reason), Qt::ToolTipRole).toString(),
             QString::fromStdString(result->poses[std::size_t(pose)].detail));
}

void TestResultModels::candidateValues_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<bool>("valid");
    QTest::addColumn<int>("reason");
    QTest::addColumn<QString>("atVia");
    QTest::newRow("optimum") << QStringLiteral("G%1").arg(test::kOptimumPose) << true << int(Rejection::None) << QStringLiteral("—");
    QTest::newRow("palm") << QStringLiteral("R0") << false << int(Rejection::PalmCollision) << QStringLiteral("—");
    QTest::newRow("torque") << QStringLiteral("R1") << false << int(Rejection::TorqueLimit) << QStringLiteral("2");
    QTest::newRow("closure") << QStringLiteral("R2") << false << int(Rejection::NotForceClosure) << QStringLiteral("—");
}

void TestResultModels::candidateValues()
{
    QFETCH(QString, name);
    QFETCH(bool, valid);
    QFETCH(int, reason);
    QFETCH(QString, atVia);
    CandidateTableModel model;
    auto result = test::makeSampleResult();
    model.setResult(result);
    QCOMPARE(model.rowCount(), int(result->candidates.size()));
    QCOMPARE(model.columnCount(), int(CandidateTableModel::ColumnCount));
    int row = -1;
    for (int r = 0; r < model.rowCount(); ++r) {
        if (model.data(model.index(r, CandidateTableModel::Grasp)).toString() == name)
            row = r;
    }
    QVERIFY(row >= 0);
    const CandidateResult& c = result->candidates[std::size_t(row)];
    auto text = [&](int column) { return model.data(model.index(row, column)).toString(); };
    QCOMPARE(text(CandidateTableModel::Rank), QString::number(row + 1));
    QCOMPARE(text(CandidateTableModel::StartPose), QString::number(c.startPose));
    QCOMPARE(text(CandidateTableModel::Valid), valid ? QStringLiteral("valid") : QStringLiteral("rejected"));
    QCOMPARE(text(CandidateTableModel::Reason), ResultText::rejection(Rejection(reason)));
    QCOMPARE(text(CandidateTableModel::Reason).isEmpty(), valid);
    QCOMPARE(text(CandidateTableModel::RejectedAtVia), atVia);
    if (valid) {
        QCOMPARE(text(CandidateTableModel::Penalty), QLocale().toString(c.penalty(), 'f', 4));
        QCOMPARE(model.data(model.index(row, CandidateTableModel::PartTau), SortRole).toDouble(), c.parts.tau);
        QCOMPARE(row, 0); // the optimum ranks first
    } else {
        QCOMPARE(text(CandidateTableModel::Penalty), QStringLiteral("—"));
        QVERIFY(std::isinf(model.data(model.index(row, CandidateTableModel::Penalty), SortRole).toDouble()));
        QCOMPARE(text(CandidateTableModel::Detail), QString::fromStdString(c.detail));
    }
    QCOMPARE(model.headerData(CandidateTableModel::PartFc, Qt::Horizontal).toString(), QStringLiteral("w_fc·P_fc"));
    QCOMPARE(model.headerData(CandidateTableModel::Reason, Qt::Horizontal).toString(), QStringLiteral("Rejection"));
}

void TestResultModels::sortByPenalty_data()
{
    QTest::addColumn<int>("order");
    QTest::newRow("ascending") << int(Qt::AscendingOrder);
    QTest::newRow("descending") << int(Qt::DescendingOrder);
}

void TestResultModels::sortByPenalty()
{
    QFETCH(int, order);
    CandidateTableModel model;
    // Shuffle the ranking so that sorting has work to do.
    auto result = test::makeSampleResult();
    std::reverse(result->candidates.begin(), result->candidates.end());
    model.setResult(result);
    CandidateFilterModel proxy;
    proxy.setSourceModel(&model);
    proxy.sort(CandidateTableModel::Penalty, Qt::SortOrder(order));
    QCOMPARE(proxy.rowCount(), model.rowCount());
    std::vector<double> seen;
    for (int r = 0; r < proxy.rowCount(); ++r)
        seen.push_back(proxy.data(proxy.index(r, CandidateTableModel::Penalty), SortRole).toDouble());
    if (Qt::SortOrder(order) == Qt::AscendingOrder) {
        QVERIFY(std::is_sorted(seen.begin(), seen.end()));
        QCOMPARE(proxy.data(proxy.index(0, CandidateTableModel::Grasp)).toString(),
                 QStringLiteral("G%1").arg(test::kOptimumPose));
        QVERIFY(std::isinf(seen.back()));
    } else {
        QVERIFY(std::is_sorted(seen.rbegin(), seen.rend()));
        QCOMPARE(seen.back(), test::kOptimumPenalty * 1.0);
    }
    // The proxy maps back to the candidate index.
    const int source = proxy.data(proxy.index(0, 0), CandidateIndexRole).toInt();
    QCOMPARE(proxy.data(proxy.index(0, CandidateTableModel::Grasp)).toString(),
             QString::fromStdString(result->candidates[std::size_t(source)].name));
}

void TestResultModels::filterValidAndPose_data()
{
    QTest::addColumn<bool>("validOnly");
    QTest::addColumn<int>("pose");
    QTest::addColumn<int>("rows");
    const int validCount = test::kGridX * test::kGridY - 2;
    QTest::newRow("all") << false << -1 << validCount + 3;
    QTest::newRow("valid only") << true << -1 << validCount;
    QTest::newRow("pose with a valid and a rejected candidate") << false << test::poseIndex(1, 0) << 2;
    QTest::newRow("same pose, valid only") << true << test::poseIndex(1, 0) << 1;
    QTest::newRow("invalid pose, valid only") << true << test::poseIndex(0, 0) << 0;
}

void TestResultModels::filterValidAndPose()
{
    QFETCH(bool, validOnly);
    QFETCH(int, pose);
    QFETCH(int, rows);
    CandidateTableModel model;
    model.setResult(test::makeSampleResult());
    CandidateFilterModel proxy;
    proxy.setSourceModel(&model);
    proxy.setValidOnly(validOnly);
    proxy.setStartPose(pose);
    QCOMPARE(proxy.rowCount(), rows);
    for (int r = 0; r < proxy.rowCount(); ++r) {
        if (validOnly)
            QCOMPARE(proxy.data(proxy.index(r, CandidateTableModel::Valid)).toString(), QStringLiteral("valid"));
        if (pose >= 0)
            QCOMPARE(proxy.data(proxy.index(r, 0), PoseIndexRole).toInt(), pose);
    }
}

void TestResultModels::viaPointValues()
{
    ViaPointTableModel model;
    auto result = test::makeSampleResult();
    model.setResult(result);
    model.setCandidate(0);
    const CandidateResult& c = result->candidates[0];
    QCOMPARE(model.rowCount(), 3);
    QCOMPARE(model.columnCount(), int(ViaPointTableModel::FirstFingerColumn) + 2 * ViaPointTableModel::kFingerColumns);
    const int rightQ = ViaPointTableModel::fingerColumn(1, ViaPointTableModel::FingerQ);
    QCOMPARE(model.headerData(rightQ, Qt::Horizontal).toString(), QStringLiteral("right q (°)"));
    QCOMPARE(ViaPointTableModel::fingerOfColumn(rightQ), 1);
    const double q0 = c.via[2].fingers[1].q[0] * 180.0 / std::numbers::pi;
    const double q1 = c.via[2].fingers[1].q[1] * 180.0 / std::numbers::pi;
    QCOMPARE(model.data(model.index(2, rightQ)).toString(),
             QLocale().toString(q0, 'f', 1) + QStringLiteral(", ") + QLocale().toString(q1, 'f', 1));
    // Planar: forces show two components.
    const int leftForce = ViaPointTableModel::fingerColumn(0, ViaPointTableModel::FingerForce);
    QCOMPARE(model.data(model.index(0, leftForce)).toString(),
             QLocale().toString(0.3, 'f', 3) + QStringLiteral(", ") + QLocale().toString(0.25, 'f', 3));
    QCOMPARE(model.data(model.index(1, ViaPointTableModel::Y), SortRole).toDouble(), c.via[1].X_HO.translation().y());
    QCOMPARE(model.data(model.index(1, ViaPointTableModel::Total), SortRole).toDouble(), c.via[1].parts.total());
    QCOMPARE(model.data(model.index(1, ViaPointTableModel::PartA), SortRole).toDouble(), c.via[1].parts.a);
    model.setCandidate(int(result->candidates.size()) - 1); // rejected: no via details
    QCOMPARE(model.rowCount(), 0);
    model.setCandidate(-1);
    QCOMPARE(model.rowCount(), 0);
}

void TestResultModels::torqueRatios_data()
{
    QTest::addColumn<double>("limit");
    QTest::addColumn<double>("expectedLeft");
    // Left finger torques are (0.2, −0.5), the right finger's (0.4, −0.5).
    QTest::newRow("limit 1") << 1.0 << 0.5;
    QTest::newRow("limit 0.25") << 0.25 << 2.0;
    QTest::newRow("unknown") << -1.0 << -1.0;
}

void TestResultModels::torqueRatios()
{
    QFETCH(double, limit);
    QFETCH(double, expectedLeft);
    ViaPointTableModel model;
    model.setResult(test::makeSampleResult());
    model.setCandidate(0);
    if (limit > 0)
        model.setTorqueLimits({{limit, limit}, {limit, 2 * limit}});
    QCOMPARE(model.torqueRatio(0, 0), expectedLeft);
    const int leftRatio = ViaPointTableModel::fingerColumn(0, ViaPointTableModel::FingerRatio);
    const QString text = model.data(model.index(0, leftRatio)).toString();
    QCOMPARE(text, limit > 0 ? QLocale().toString(expectedLeft, 'f', 3) : QStringLiteral("—"));
    if (limit > 0)
        QCOMPARE(model.torqueRatio(0, 1), std::max(0.4 / limit, 0.5 / (2 * limit)));
}

void TestResultModels::modelsPassTester()
{
    auto result = test::makeSampleResult();
    StartPoseTableModel poses;
    CandidateTableModel candidates;
    ViaPointTableModel via;
    QAbstractItemModelTester t1(&poses, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester t2(&candidates, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester t3(&via, QAbstractItemModelTester::FailureReportingMode::QtTest);
    poses.setResult(result);
    candidates.setResult(result);
    via.setResult(result);
    via.setCandidate(1);
    via.setCandidate(-1);
}

QTEST_MAIN(TestResultModels)
#include "tst_result_models.moc"

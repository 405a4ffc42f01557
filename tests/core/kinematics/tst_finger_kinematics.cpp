#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"

#include <QTest>

#include <filesystem>
#include <numbers>
#include <random>
#include <string>

using namespace dexplan;

namespace {

constexpr double kPi = std::numbers::pi;

std::string handPath(const QString& name)
{
    if (name.startsWith("real/"))
        return DEXPLAN_SAMPLES_DIR "/hands/" + name.toStdString() + ".profile.json";
    return DEXPLAN_SAMPLES_DIR "/hands/" + name.toStdString() + "/" + name.toStdString() + ".profile.json";
}

bool needsSharedData(const QString& name)
{
    return name.startsWith("real/");
}

Eigen::VectorXd randomQ(const Finger& f, std::mt19937& rng, double margin = 0.0)
{
    Eigen::VectorXd q(f.dofCount());
    for (int i = 0; i < f.dofCount(); ++i) {
        const double lo = f.lower()[i], hi = f.upper()[i];
        const double m = margin * (hi - lo);
        q[i] = std::uniform_real_distribution<double>(lo + m, hi - m)(rng);
    }
    return q;
}

void addHandRows()
{
    QTest::addColumn<QString>("hand");
    for (const char* h : {"planar2d", "dlr_hit2", "real/allegro", "real/barrett", "real/shadow"})
        QTest::newRow(h) << QString(h);
}

} // namespace

class TestFingerKinematics : public QObject {
    Q_OBJECT
private slots:
    void jacobiansMatchFiniteDifferences_data() { addHandRows(); }
    void jacobiansMatchFiniteDifferences();
    void linkPosesEndAtTheTip_data() { addHandRows(); }
    void linkPosesEndAtTheTip();
    void ikRoundTrip_data() { addHandRows(); }
    void ikRoundTrip();
    void ikReportsUnreachableTargets_data() { addHandRows(); }
    void ikReportsUnreachableTargets();
    void ikStaysWithinLimits();
    void ikRedundantFingerPrefersTheMiddle();
    void ikRejectsABadSeed();
    void planarTwoLinkClosedForm();
    void mimicJacobianSumsBothJoints();
    void linkPosesMatchTransformProducts_data() { addHandRows(); }
    void linkPosesMatchTransformProducts();
    void everyAxisDirectionTurnsTheRightWay();

private:
    std::optional<HandModel> load(const QString& hand);
};

std::optional<HandModel> TestFingerKinematics::load(const QString& hand)
{
    if (needsSharedData(hand) && !std::filesystem::is_directory(DEXPLAN_SHARED_DATA_DIR "/hands"))
        return std::nullopt;
    auto h = HandModel::load(handPath(hand));
    if (!h)
        qFatal("%s", h.error().toString().c_str());
    return std::move(*h);
}

void TestFingerKinematics::jacobiansMatchFiniteDifferences()
{
    QFETCH(QString, hand);
    const auto h = load(hand);
    if (!h)
        QSKIP("the shared hand models are not available");
    std::mt19937 rng(7);
    const double eps = 1e-6;
    for (const Finger& f : h->fingers()) {
        for (int trial = 0; trial < 20; ++trial) {
            const Eigen::VectorXd q = randomQ(f, rng);
            const FingertipState s = fingertip(f, q);
            QCOMPARE(s.Jc.cols(), Eigen::Index(f.dofCount()));
            for (int i = 0; i < f.dofCount(); ++i) {
                Eigen::VectorXd qp = q, qm = q;
                qp[i] += eps;
                qm[i] -= eps;
                const Vec3 dc = (fingertipCenter(f, qp) - fingertipCenter(f, qm)) / (2 * eps);
                QVERIFY2((dc - s.Jc.col(i)).norm() < 1e-7, f.name.c_str());
                // Angular velocity: R(q+ε) R(q-ε)ᵀ ≈ exp(2ε [ω]).
                const Mat3 dR = tipLinkPose(f, qp).linear() * tipLinkPose(f, qm).linear().transpose();
                const Eigen::AngleAxisd aa(dR);
                const Vec3 w = aa.axis() * aa.angle() / (2 * eps);
                QVERIFY2((w - s.Jw.col(i)).norm() < 1e-6, f.name.c_str());
            }
        }
    }
}

void TestFingerKinematics::linkPosesEndAtTheTip()
{
    QFETCH(QString, hand);
    const auto h = load(hand);
    if (!h)
        QSKIP("the shared hand models are not available");
    std::mt19937 rng(11);
    for (const Finger& f : h->fingers()) {
        const Eigen::VectorXd q = randomQ(f, rng);
        const std::vector<Pose> poses = linkPoses(f, q);
        QCOMPARE(poses.size(), f.chain.size());
        QVERIFY((poses.back() * f.tipCenter_L - fingertip(f, q).center).norm() < 1e-14);
        QCOMPARE(f.chain.back().childLink, f.tipLink);
        QCOMPARE(jointValues(f, q).size(), Eigen::Index(f.chain.size()));
    }
}

void TestFingerKinematics::ikRoundTrip()
{
    QFETCH(QString, hand);
    const auto h = load(hand);
    if (!h)
        QSKIP("the shared hand models are not available");
    std::mt19937 rng(3);
    for (const Finger& f : h->fingers()) {
        int converged = 0;
        const int trials = 40;
        for (int trial = 0; trial < trials; ++trial) {
            const Eigen::VectorXd q = randomQ(f, rng);
            const Vec3 target = fingertipCenter(f, q);
            // A different seed: a nearby one (as the maps give) must always work.
            Eigen::VectorXd seed = q + 0.15 * (randomQ(f, rng) - q);
            seed = seed.cwiseMax(f.lower()).cwiseMin(f.upper());
            const IkResult r = solveFingertipIk(f, target, seed);
            QVERIFY2(r.converged, (f.name + ": " + std::to_string(r.error)).c_str());
            QVERIFY((fingertipCenter(f, r.q) - target).norm() < 1e-6);
            QVERIFY(r.error < 1e-7);
            // From the middle of the ranges, most targets are found too.
            converged += solveFingertipIk(f, target, f.middle(), {1e-7, 200, 1e-4}).converged ? 1 : 0;
        }
        QVERIFY2(converged >= trials * 3 / 4, (f.name + ": " + std::to_string(converged)).c_str());
    }
}

void TestFingerKinematics::ikReportsUnreachableTargets()
{
    QFETCH(QString, hand);
    const auto h = load(hand);
    if (!h)
        QSKIP("the shared hand models are not available");
    for (const Finger& f : h->fingers()) {
        // Far beyond any finger's reach.
        const Vec3 far = f.X_HB.translation() + Vec3(3.0, -4.0, 5.0);
        const IkResult r = solveFingertipIk(f, far, f.middle());
        QVERIFY(!r.converged);
        QVERIFY(r.error > 1.0);
        QVERIFY((r.q.array() >= f.lower().array()).all() && (r.q.array() <= f.upper().array()).all());
        QVERIFY(r.iterations <= IkOptions().maxIterations);
    }
}

void TestFingerKinematics::ikStaysWithinLimits()
{
    // The planar finger's tip can reach (−0.5, 2) only straight up; a target just beyond the reach of
    // q1 ≤ 180° (to the outside, below the palm) is reported as unreachable, with q on the limits.
    const auto h = load("planar2d");
    const Finger& left = h->fingers()[0];
    const IkResult r = solveFingertipIk(left, Vec3(-1.5, -0.5, 0), left.middle());
    QVERIFY(!r.converged);
    QVERIFY((r.q.array() >= left.lower().array()).all() && (r.q.array() <= left.upper().array()).all());
    // Reachable only with q2 at its limit 0 (fully stretched): still found.
    const IkResult s = solveFingertipIk(left, Vec3(-0.5, 2, 0), Eigen::Vector2d(1.0, 0.5));
    QVERIFY(s.converged);
    // At the stretched singularity the centre moves with the square of q2, so q is only as exact as √error.
    QVERIFY(std::abs(s.q[0] - kPi / 2) < 1e-3);
    QVERIFY(s.q[1] >= 0 && s.q[1] < 1e-3);
    // Out of the plane is out of reach.
    QVERIFY(!solveFingertipIk(left, Vec3(-0.5, 1.0, 0.01), left.middle()).converged);
}

void TestFingerKinematics::ikRedundantFingerPrefersTheMiddle()
{
    if (!std::filesystem::is_directory(DEXPLAN_SHARED_DATA_DIR "/hands"))
        QSKIP("the shared hand models are not available");
    // The Allegro finger has 4 DOFs for a 3-D target: the rule keeps the solution near the middle.
    const auto h = load("real/allegro");
    const Finger& f = h->fingers()[0];
    std::mt19937 rng(5);
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::VectorXd q = randomQ(f, rng, 0.1);
        const Vec3 target = fingertipCenter(f, q);
        const IkResult r = solveFingertipIk(f, target, q, {1e-7, 300, 1e-4});
        QVERIFY(r.converged);
        // Starting at an exact solution, the null-space motion only brings q closer to the middle.
        QVERIFY((r.q - f.middle()).norm() <= (q - f.middle()).norm() + 1e-9);
    }
}

void TestFingerKinematics::ikRejectsABadSeed()
{
    const auto h = load("planar2d");
    const Finger& f = h->fingers()[0];
    const IkResult r = solveFingertipIk(f, Vec3(0, 1, 0), Eigen::VectorXd::Zero(3));
    QVERIFY(!r.converged);
    QCOMPARE(r.q.size(), Eigen::Index(2));
}

void TestFingerKinematics::planarTwoLinkClosedForm()
{
    // Right finger: tip = base + (cos q1 + cos(q1+q2), sin q1 + sin(q1+q2)).
    const auto h = load("planar2d");
    const Finger& right = h->fingers()[1];
    const double q1 = 0.7, q2 = 1.3;
    const Vec3 expected(0.5 + std::cos(q1) + std::cos(q1 + q2), std::sin(q1) + std::sin(q1 + q2), 0);
    const FingertipState s = fingertip(right, Eigen::Vector2d(q1, q2));
    QVERIFY((s.center - expected).norm() < 1e-12);
    Eigen::Matrix<double, 3, 2> J;
    J << -std::sin(q1) - std::sin(q1 + q2), -std::sin(q1 + q2), std::cos(q1) + std::cos(q1 + q2), std::cos(q1 + q2), 0, 0;
    QVERIFY((s.Jc - J).norm() < 1e-12);
    QVERIFY((s.Jw - (Eigen::Matrix<double, 3, 2>() << 0, 0, 0, 0, 1, 1).finished()).norm() < 1e-15);
}

void TestFingerKinematics::mimicJacobianSumsBothJoints()
{
    // DLR/HIT II: the distal joint follows the middle one, so the middle DOF's column is the sum of
    // both joints' contributions; checking against a model with the coupling ignored shows it matters.
    const auto h = load("dlr_hit2");
    const Finger& f = h->fingers()[1];
    const Eigen::Vector3d q(0.1, 0.5, 0.6);
    const FingertipState s = fingertip(f, q);
    Finger uncoupled = f;
    uncoupled.chain[3].dof = -1; // distal joint frozen at 0
    uncoupled.chain[3].type = JointType::Fixed;
    const FingertipState u = fingertip(uncoupled, Eigen::Vector3d(0.1, 0.5, 0.0));
    QVERIFY((s.Jc.col(2) - u.Jc.col(2)).norm() > 1e-3);
    QVERIFY(std::abs(s.Jw.col(2).norm() - 2.0) < 1e-12); // two parallel unit axes
}

namespace {

/// Link poses the textbook way: X_HB, then per joint its origin and an angle-axis rotation (or
/// a translation along the axis) as transform products.
std::vector<Pose> referenceLinkPoses(const Finger& f, const Eigen::VectorXd& q)
{
    std::vector<Pose> out;
    Pose X = f.X_HB;
    for (const ChainJoint& j : f.chain) {
        const double v = j.dof < 0 ? 0.0 : j.multiplier * q[j.dof] + j.offset;
        Pose M = Pose::Identity();
        if (j.type == JointType::Revolute)
            M.linear() = Eigen::AngleAxisd(v, j.axis).toRotationMatrix();
        else if (j.type == JointType::Prismatic)
            M.translation() = v * j.axis;
        X = X * j.X_PJ * M;
        out.push_back(X);
    }
    return out;
}

double poseDistance(const Pose& a, const Pose& b)
{
    return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

} // namespace

void TestFingerKinematics::linkPosesMatchTransformProducts()
{
    QFETCH(QString, hand);
    const auto h = load(hand);
    if (!h)
        QSKIP("../shared/data is not available");
    std::mt19937 rng(5);
    for (const Finger& f : h->fingers())
        for (int k = 0; k < 200; ++k) {
            const Eigen::VectorXd q = randomQ(f, rng);
            const std::vector<Pose> got = linkPoses(f, q), want = referenceLinkPoses(f, q);
            QCOMPARE(got.size(), want.size());
            for (std::size_t i = 0; i < got.size(); ++i)
                QVERIFY2(poseDistance(got[i], want[i]) < 1e-12, qPrintable(QString::fromStdString(f.name)));
            QVERIFY((fingertipCenter(f, q) - want.back() * f.tipCenter_L).norm() < 1e-12);
        }
}

void TestFingerKinematics::everyAxisDirectionTurnsTheRightWay()
{
    // One finger whose joints turn about ±x, ±y, ±z and two oblique axes, with a prismatic joint
    // between: each axis case of the forward kinematics against angle-axis products.
    Finger f;
    f.name = "axes";
    const std::vector<Vec3> axes = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(),
                                    -Vec3::UnitZ(), Vec3(1, 2, 3).normalized(), Vec3(-0.3, 0.1, 0.95).normalized()};
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t k = 0; k <= axes.size(); ++k) {
        ChainJoint j;
        j.type = k == 3 ? JointType::Prismatic : JointType::Revolute;
        j.axis = k < axes.size() ? axes[k] : Vec3::UnitZ();
        j.X_PJ = Pose::Identity();
        j.X_PJ.translation() = Vec3(u(rng), u(rng), u(rng)) * 0.03;
        j.X_PJ.linear() = Eigen::AngleAxisd(u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
        j.dof = static_cast<int>(k);
        j.childLink = "l" + std::to_string(k);
        f.chain.push_back(j);
        FingerDof d;
        d.joint = "j" + std::to_string(k);
        d.lower = -3.0;
        d.upper = 3.0;
        d.effort = 1.0;
        f.dofs.push_back(d);
    }
    f.tipCenter_L = Vec3(0.01, 0.02, 0.03);
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::VectorXd q = randomQ(f, rng);
        const std::vector<Pose> got = linkPoses(f, q), want = referenceLinkPoses(f, q);
        for (std::size_t i = 0; i < got.size(); ++i)
            QVERIFY2(poseDistance(got[i], want[i]) < 1e-12, qPrintable(QString("joint %1").arg(i)));
    }
}

QTEST_APPLESS_MAIN(TestFingerKinematics)
#include "tst_finger_kinematics.moc"

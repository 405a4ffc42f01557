#include "core/grasp/contact_forces.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>
#include <thread>

using namespace dexplan;

Q_DECLARE_METATYPE(ForceProblem)

namespace {

// 3 × m Jacobians with entries in [−0.05, 0.05] m, seeded.
std::vector<Eigen::MatrixXd> someJacobians(std::size_t count, int joints, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    std::vector<Eigen::MatrixXd> J;
    for (std::size_t i = 0; i < count; ++i) {
        Eigen::MatrixXd Ji(3, joints);
        for (Eigen::Index k = 0; k < Ji.size(); ++k)
            Ji.data()[k] = u(rng);
        J.push_back(Ji);
    }
    return J;
}

std::vector<Eigen::VectorXd> limits(std::size_t count, const Eigen::VectorXd& tauMax)
{
    return std::vector<Eigen::VectorXd>(count, tauMax);
}

// Planar: the object rests in a V of two fingers below it at (∓1, −1), normals at 45°, under a
// unit weight. J = I so the joint torques are the force components, τmax = 1.
ForceProblem vSupport(double mu)
{
    ForceProblem problem;
    problem.p = {Vec3(-1, -1, 0), Vec3(1, -1, 0)};
    problem.n = {Vec3(1, 1, 0).normalized(), Vec3(-1, 1, 0).normalized()};
    problem.forceExt = Vec3(0, -1, 0);
    problem.friction.mu = mu;
    problem.friction.planar = true;
    problem.J = {Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(3, 3)};
    problem.tauMax = limits(2, Eigen::Vector3d::Ones());
    return problem;
}

// Spatial: three fingers 120° apart on a sphere of radius r at latitude lat, under a weight.
ForceProblem onSphere(double r, double latitude, double mu, int edges)
{
    ForceProblem problem;
    for (int i = 0; i < 3; ++i) {
        const double a = 2 * std::numbers::pi * i / 3 + 0.2;
        const Vec3 p = r * Vec3(std::cos(latitude) * std::cos(a), std::cos(latitude) * std::sin(a),
                                std::sin(latitude));
        problem.p.push_back(p);
        problem.n.push_back(-p.normalized());
    }
    problem.forceExt = Vec3(0, 0, -0.08 * 9.81);
    problem.friction.mu = mu;
    problem.friction.edges = edges;
    problem.J = someJacobians(3, 4, 5);
    problem.tauMax = limits(3, Eigen::Vector4d(0.5, 0.4, 0.3, 0.3));
    return problem;
}

ForceProblem antipodalPinch(double mu, bool planar)
{
    ForceProblem problem;
    problem.p = {Vec3(-0.03, 0, 0), Vec3(0.03, 0, 0)};
    problem.n = {Vec3::UnitX(), -Vec3::UnitX()};
    problem.forceExt = Vec3(0, -0.5, 0);
    problem.friction.mu = mu;
    problem.friction.planar = planar;
    problem.J = someJacobians(2, planar ? 2 : 3, 9);
    if (planar) {
        for (Eigen::MatrixXd& J : problem.J)
            J.row(2).setZero();
    }
    problem.tauMax = limits(2, Eigen::VectorXd::Constant(planar ? 2 : 3, 0.2));
    return problem;
}

// Σ f_i + f_ext and Σ p_i × f_i + τ_ext, written out (planar: only fx, fy, τz count).
double residual(const ForceProblem& problem, const std::vector<Vec3>& f)
{
    Vec3 force = problem.forceExt;
    Vec3 torque = problem.torqueExt;
    for (std::size_t i = 0; i < f.size(); ++i) {
        force += f[i];
        torque += problem.p[i].cross(f[i]);
    }
    if (problem.friction.planar)
        return Eigen::Vector3d(force.x(), force.y(), torque.z()).norm();
    return std::hypot(force.norm(), torque.norm());
}

} // namespace

class TestContactForces : public QObject {
    Q_OBJECT
private slots:
    void graspMatrixLayout();
    void equilibrium_data();
    void equilibrium();
    void torquesAreJacobianTranspose_data();
    void torquesAreJacobianTranspose();
    void frictionForcesInsideCones_data();
    void frictionForcesInsideCones();
    void frictionNoWorseThanMinNorm_data();
    void frictionNoWorseThanMinNorm();
    void frictionOptimumByHand();
    void frictionSecondStageLowersPenalty();
    void infeasibleFriction_data();
    void infeasibleFriction();
    void minNormCannotBalance();
    void malformed_data();
    void malformed();
    void nothingToBalance();
    void withoutJacobians();
    void twoThreadsAgree();
    void benchmarkMinNorm();
    void benchmarkFriction();
};

void TestContactForces::graspMatrixLayout()
{
    const std::vector<Vec3> p{Vec3(0.01, -0.02, 0.03), Vec3(-0.04, 0.01, 0.02), Vec3(0, 0.03, -0.01)};
    const std::vector<Vec3> f{Vec3(1, 2, 3), Vec3(-0.5, 0.1, 0.7), Vec3(0.2, -0.9, 0.4)};
    Eigen::VectorXd stacked(9);
    stacked << f[0], f[1], f[2];
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
        force += f[static_cast<std::size_t>(i)];
        torque += p[static_cast<std::size_t>(i)].cross(f[static_cast<std::size_t>(i)]);
    }
    const Eigen::MatrixXd G = graspMatrix(p, false);
    QCOMPARE(G.rows(), Eigen::Index(6));
    QCOMPARE(G.cols(), Eigen::Index(9));
    const Eigen::VectorXd w = G * stacked;
    QVERIFY((w.head<3>() - force).norm() < 1e-15);
    QVERIFY((w.tail<3>() - torque).norm() < 1e-15);

    const Eigen::MatrixXd P = graspMatrix(p, true);
    QCOMPARE(P.rows(), Eigen::Index(3));
    const Eigen::VectorXd wp = P * stacked;
    QVERIFY(std::abs(wp[0] - force.x()) < 1e-15);
    QVERIFY(std::abs(wp[1] - force.y()) < 1e-15);
    QVERIFY(std::abs(wp[2] - torque.z()) < 1e-15);
    for (int i = 0; i < 3; ++i)
        QVERIFY(P.col(3 * i + 2).isZero(0.0));
}

void TestContactForces::equilibrium_data()
{
    QTest::addColumn<ForceProblem>("problem");
    QTest::newRow("planar V support") << vSupport(1.2);
    QTest::newRow("planar pinch against weight") << antipodalPinch(0.5, true);
    QTest::newRow("sphere below equator") << onSphere(0.02, -std::numbers::pi / 4, 0.8, 8);
    ForceProblem twisted = onSphere(0.02, 0.0, 0.5, 8);
    twisted.torqueExt = Vec3(0.001, -0.002, 0.003);
    QTest::newRow("sphere equator, weight and twist") << twisted;
}

void TestContactForces::equilibrium()
{
    QFETCH(ForceProblem, problem);
    for (const ForceSolution& s : {solveMinNormForces(problem), solveFrictionForces(problem)}) {
        QVERIFY2(s.solved, qPrintable(QString::fromStdString(s.failure)));
        QCOMPARE(s.f.size(), problem.p.size());
        const double r = residual(problem, s.f);
        QVERIFY2(r < 1e-6 * std::max(1.0, problem.forceExt.norm()), qPrintable(QString("residual %1").arg(r)));
        QVERIFY(std::abs(s.equilibriumError - r) < 1e-12);
        if (problem.friction.planar) {
            for (const Vec3& fi : s.f)
                QCOMPARE(fi.z(), 0.0);
        }
    }
}

void TestContactForces::torquesAreJacobianTranspose_data()
{
    equilibrium_data();
}

void TestContactForces::torquesAreJacobianTranspose()
{
    QFETCH(ForceProblem, problem);
    for (const ForceSolution& s : {solveMinNormForces(problem), solveFrictionForces(problem)}) {
        QVERIFY(s.solved);
        QCOMPARE(s.tau.size(), problem.p.size());
        QCOMPARE(s.ratio.size(), problem.p.size());
        double largest = 0;
        for (std::size_t i = 0; i < s.f.size(); ++i) {
            const Eigen::MatrixXd& J = problem.J[i];
            QCOMPARE(s.tau[i].size(), J.cols());
            double ratio = 0;
            for (Eigen::Index j = 0; j < J.cols(); ++j) {
                const double tau = J.col(j).dot(s.f[i]);
                QVERIFY(std::abs(s.tau[i][j] - tau) < 1e-15);
                ratio = std::max(ratio, std::abs(tau) / problem.tauMax[i][j]);
            }
            QVERIFY(std::abs(s.ratio[i] - ratio) < 1e-14);
            largest = std::max(largest, ratio);
        }
        QCOMPARE(s.maxRatio(), largest);
    }
}

void TestContactForces::frictionForcesInsideCones_data()
{
    equilibrium_data();
}

void TestContactForces::frictionForcesInsideCones()
{
    QFETCH(ForceProblem, problem);
    const ForceSolution s = solveFrictionForces(problem);
    QVERIFY(s.solved);
    const double mu = problem.friction.mu;
    for (std::size_t i = 0; i < s.f.size(); ++i) {
        const Vec3 n = problem.n[i].normalized();
        const double normal = s.f[i].dot(n);
        const double tangential = (s.f[i] - normal * n).norm();
        QVERIFY(normal >= -1e-12);
        // The linearised cone is inscribed in the circular one.
        QVERIFY2(tangential <= mu * normal + 1e-9, qPrintable(QString("contact %1: %2 > μ·%3").arg(i).arg(tangential).arg(normal)));
    }
}

void TestContactForces::frictionNoWorseThanMinNorm_data()
{
    // Cases whose min-norm forces lie inside the linearised cones, so they are candidates of the
    // LP: the V support (min-norm f_i = (0, ½), 45° off the normal, inside μ = 1.2) and a sphere
    // held from 45° below its equator (min-norm forces nearly vertical, 45° off the normals; the
    // 8-edge cone with μ = 1.2 contains every direction within atan(1.2 cos(π/8)) = 47.9°).
    QTest::addColumn<ForceProblem>("problem");
    QTest::newRow("planar V support") << vSupport(1.2);
    QTest::newRow("sphere 45° below equator") << onSphere(0.02, -std::numbers::pi / 4, 1.2, 8);
}

void TestContactForces::frictionNoWorseThanMinNorm()
{
    QFETCH(ForceProblem, problem);
    const ForceSolution minNorm = solveMinNormForces(problem);
    QVERIFY(minNorm.solved);
    const double s = problem.friction.planar ? 2 : problem.friction.edges;
    const double inscribed = problem.friction.planar ? problem.friction.mu
                                                     : problem.friction.mu * std::cos(std::numbers::pi / s);
    for (std::size_t i = 0; i < minNorm.f.size(); ++i) {
        const double normal = minNorm.f[i].dot(problem.n[i]);
        const double tangential = (minNorm.f[i] - normal * problem.n[i]).norm();
        QVERIFY2(tangential < inscribed * normal, "precondition: min-norm force inside the linearised cone");
    }
    const ForceSolution friction = solveFrictionForces(problem);
    QVERIFY(friction.solved);
    QVERIFY(minNorm.maxRatio() > 0);
    QVERIFY2(friction.maxRatio() <= minNorm.maxRatio() + 1e-9,
             qPrintable(QString("friction %1 > min-norm %2").arg(friction.maxRatio()).arg(minNorm.maxRatio())));
}

void TestContactForces::frictionOptimumByHand()
{
    // V support with J = I: equilibrium leaves f1 = (d, ½), f2 = (−d, ½) (the torque fixes the
    // rest), so the largest ratio is max(|d|, ½) = ½ for every |d| ≤ ½ the cones allow. Among
    // those the least edge force Σα = √(1+μ²) Σ f_i·n_i = √(1+μ²)·√2·(d + ½) wants d as low as
    // the cone lets it: f1 on the cone's edge, tan(atan μ − 45°) = (μ − 1)/(μ + 1) below…
    // i.e. d = −½ (μ − 1)/(μ + 1) = −1/22 for μ = 1.2.
    const ForceSolution s = solveFrictionForces(vSupport(1.2));
    QVERIFY(s.solved);
    QVERIFY(std::abs(s.maxRatio() - 0.5) < 1e-6);
    const double d = -1.0 / 22.0;
    QVERIFY2((s.f[0] - Vec3(d, 0.5, 0)).norm() < 1e-6, qPrintable(QString("f1 = (%1, %2)").arg(s.f[0].x()).arg(s.f[0].y())));
    QVERIFY((s.f[1] - Vec3(-d, 0.5, 0)).norm() < 1e-6);
    // The min-norm reading takes d = 0.
    const ForceSolution m = solveMinNormForces(vSupport(1.2));
    QVERIFY((m.f[0] - Vec3(0, 0.5, 0)).norm() < 1e-12);
}

void TestContactForces::frictionSecondStageLowersPenalty()
{
    // The V support again, but finger 2 has a single joint with τ2 = J2ᵀ f2 = −d + 0.05
    // (J2 = (1, 0.1, 0)ᵀ, τmax 1). The largest ratio is finger 1's ½ for every d in
    // [−1/22, ½], so the first stage leaves d open; the second minimises P_τ = ½ + |0.05 − d|,
    // which takes d = 0.05 and finger 2's ratio to 0.
    ForceProblem problem = vSupport(1.2);
    problem.J[1] = Eigen::Vector3d(1, 0.1, 0);
    problem.tauMax[1] = Eigen::VectorXd::Ones(1);
    const ForceSolution s = solveFrictionForces(problem);
    QVERIFY(s.solved);
    QVERIFY(std::abs(s.maxRatio() - 0.5) < 1e-6);
    QVERIFY2((s.f[0] - Vec3(0.05, 0.5, 0)).norm() < 1e-6,
             qPrintable(QString("f1 = (%1, %2)").arg(s.f[0].x()).arg(s.f[0].y())));
    QVERIFY(s.ratio[1] < 1e-6);
}

void TestContactForces::infeasibleFriction_data()
{
    QTest::addColumn<bool>("planar");
    QTest::newRow("spatial") << false;
    QTest::newRow("planar") << true;
}

void TestContactForces::infeasibleFriction()
{
    // Frictionless fingers pushing along x cannot hold a sideways (−y) load.
    QFETCH(bool, planar);
    const ForceProblem problem = antipodalPinch(0.0, planar);
    const ForceSolution s = solveFrictionForces(problem);
    QVERIFY(!s.solved);
    QVERIFY(s.f.empty());
    QVERIFY(QString::fromStdString(s.failure).contains("friction cones"));
    // The min-norm reading ignores friction and balances the load with tangential forces.
    const ForceSolution m = solveMinNormForces(problem);
    QVERIFY(m.solved);
    QVERIFY(residual(problem, m.f) < 1e-12);
    QVERIFY(std::abs(m.f[0].y() - 0.25) < 1e-12);
}

void TestContactForces::minNormCannotBalance()
{
    // One finger cannot apply a pure torque: G⁺ gives the least-squares forces, not solved.
    ForceProblem problem;
    problem.p = {Vec3(0.02, 0, 0)};
    problem.n = {-Vec3::UnitX()};
    problem.torqueExt = Vec3(0.01, 0, 0); // about the line through the contact and the CM
    const ForceSolution s = solveMinNormForces(problem);
    QVERIFY(!s.solved);
    QCOMPARE(s.f.size(), std::size_t(1));
    QVERIFY(s.f[0].norm() < 1e-12); // nothing in G's range helps, so G⁺ applies no force
    QVERIFY(std::abs(s.equilibriumError - 0.01) < 1e-12);
    QVERIFY(QString::fromStdString(s.failure).contains("cannot balance"));
}

void TestContactForces::malformed_data()
{
    QTest::addColumn<ForceProblem>("problem");
    QTest::addColumn<QString>("expected");
    ForceProblem base = onSphere(0.02, -0.5, 0.5, 8);
    ForceProblem normals = base;
    normals.n.pop_back();
    QTest::newRow("normals") << normals << "expected 3 normals";
    ForceProblem jacobians = base;
    jacobians.J.pop_back();
    QTest::newRow("jacobians") << jacobians << "expected 3 Jacobians";
    ForceProblem rows = base;
    rows.J[1] = Eigen::MatrixXd::Zero(2, 4);
    QTest::newRow("jacobian rows") << rows << "contact 1: expected a Jacobian with 3 rows, got 2";
    ForceProblem limitSize = base;
    limitSize.tauMax[2] = Eigen::Vector3d::Ones();
    QTest::newRow("limit size") << limitSize << "contact 2: expected 4 torque limits";
    ForceProblem zeroLimit = base;
    zeroLimit.tauMax[0][3] = 0.0;
    QTest::newRow("zero limit") << zeroLimit << "contact 0, joint 3: expected a torque limit > 0";
    ForceProblem empty;
    QTest::newRow("no contacts") << empty << "no contacts";
}

void TestContactForces::malformed()
{
    QFETCH(ForceProblem, problem);
    QFETCH(QString, expected);
    for (const ForceSolution& s : {solveMinNormForces(problem), solveFrictionForces(problem)}) {
        QVERIFY(!s.solved);
        QVERIFY(s.f.empty());
        QVERIFY2(QString::fromStdString(s.failure).contains(expected), qPrintable(QString::fromStdString(s.failure)));
    }
}

void TestContactForces::nothingToBalance()
{
    ForceProblem problem = onSphere(0.02, 0.0, 0.5, 8);
    problem.forceExt = Vec3::Zero();
    for (const ForceSolution& s : {solveMinNormForces(problem), solveFrictionForces(problem)}) {
        QVERIFY(s.solved);
        for (const Vec3& f : s.f)
            QCOMPARE(f.norm(), 0.0);
        QCOMPARE(s.maxRatio(), 0.0);
    }
}

void TestContactForces::withoutJacobians()
{
    // Forces only: the friction model then uses the least total force.
    ForceProblem problem = vSupport(1.2);
    problem.J.clear();
    problem.tauMax.clear();
    const ForceSolution s = solveFrictionForces(problem);
    QVERIFY(s.solved);
    QVERIFY(s.tau.empty());
    QVERIFY(s.ratio.empty());
    QVERIFY((s.f[0] - Vec3(-1.0 / 22.0, 0.5, 0)).norm() < 1e-6);
    QVERIFY(residual(problem, s.f) < 1e-7);
}

void TestContactForces::twoThreadsAgree()
{
    std::vector<ForceProblem> problems;
    for (int i = 0; i < 20; ++i) {
        ForceProblem p = onSphere(0.02, -0.1 * i, 0.6, 8);
        p.torqueExt = Vec3(0.0005 * i, 0, -0.0003 * i);
        problems.push_back(p);
    }
    std::vector<ForceSolution> reference;
    for (const ForceProblem& p : problems)
        reference.push_back(solveFrictionForces(p));
    std::vector<ForceSolution> first, second;
    auto run = [&](std::vector<ForceSolution>& out) {
        for (int round = 0; round < 5; ++round) {
            out.clear();
            for (const ForceProblem& p : problems)
                out.push_back(solveFrictionForces(p));
        }
    };
    std::thread a(run, std::ref(first));
    std::thread b(run, std::ref(second));
    a.join();
    b.join();
    int solved = 0;
    for (std::size_t k = 0; k < problems.size(); ++k) {
        QCOMPARE(first[k].solved, reference[k].solved);
        QCOMPARE(second[k].solved, reference[k].solved);
        for (std::size_t i = 0; i < reference[k].f.size(); ++i) {
            QVERIFY(first[k].f[i] == reference[k].f[i]);
            QVERIFY(second[k].f[i] == reference[k].f[i]);
        }
        solved += reference[k].solved ? 1 : 0;
    }
    QVERIFY(solved > 0);
}

void TestContactForces::benchmarkMinNorm()
{
    const ForceProblem problem = onSphere(0.02, -0.5, 0.5, 8);
    ForceSolution s;
    QBENCHMARK {
        s = solveMinNormForces(problem);
    }
    QVERIFY(s.solved);
}

void TestContactForces::benchmarkFriction()
{
    // Three contacts × eight edges, four joints each.
    const ForceProblem problem = onSphere(0.02, -0.5, 0.5, 8);
    ForceSolution s;
    QBENCHMARK {
        s = solveFrictionForces(problem);
    }
    QVERIFY(s.solved);
}

QTEST_APPLESS_MAIN(TestContactForces)
#include "tst_contact_forces.moc"

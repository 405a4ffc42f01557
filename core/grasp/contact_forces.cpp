#include "core/grasp/contact_forces.h"

#include <coin/ClpSimplex.hpp>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <span>
#include <sstream>

namespace dexplan {

namespace {

int wrenchRows(const ForceProblem& problem)
{
    return problem.friction.planar ? 3 : 6;
}

// Readable messages without <format>, which GCC 12 lacks.
template <class... Parts>
std::string text(const Parts&... parts)
{
    std::ostringstream out;
    out.precision(3);
    (out << ... << parts);
    return out.str();
}

bool finite(const Vec3& v)
{
    return v.allFinite();
}

// A readable reason when the problem's sizes or values do not fit together; empty when they do.
std::string checkProblem(const ForceProblem& problem)
{
    const std::size_t count = problem.p.size();
    if (count == 0)
        return "no contacts";
    if (problem.n.size() != count)
        return text("expected ", count, " normals (one per contact point), got ",
                    problem.n.size());
    if (!problem.J.empty() && problem.J.size() != count)
        return text("expected ", count, " Jacobians (one per contact) or none, got ",
                    problem.J.size());
    if (!problem.tauMax.empty() && problem.tauMax.size() != problem.J.size())
        return text("expected ", problem.J.size(),
                    " torque-limit vectors (one per Jacobian) or none, got ", problem.tauMax.size());
    for (std::size_t i = 0; i < count; ++i) {
        if (!finite(problem.p[i]) || !finite(problem.n[i]) || !(problem.n[i].norm() > 0.0))
            return text("contact ", i, ": expected a finite point and a non-zero normal");
    }
    if (!finite(problem.forceExt) || !finite(problem.torqueExt))
        return "expected a finite external wrench";
    for (std::size_t i = 0; i < problem.J.size(); ++i) {
        const Eigen::MatrixXd& J = problem.J[i];
        if (J.rows() != 3)
            return text("contact ", i, ": expected a Jacobian with 3 rows, got ", J.rows());
        if (!J.allFinite())
            return text("contact ", i, ": expected a finite Jacobian");
        if (problem.tauMax.empty())
            continue;
        const Eigen::VectorXd& limits = problem.tauMax[i];
        if (limits.size() != J.cols())
            return text("contact ", i, ": expected ", J.cols(),
                        " torque limits (one per Jacobian column), got ", limits.size());
        for (Eigen::Index j = 0; j < limits.size(); ++j) {
            if (!(limits[j] > 0.0) || !std::isfinite(limits[j]))
                return text("contact ", i, ", joint ", j, ": expected a torque limit > 0, got ",
                            limits[j]);
        }
    }
    if (!std::isfinite(problem.friction.mu) || problem.friction.mu < 0.0)
        return text("expected a friction coefficient ≥ 0, got ", problem.friction.mu);
    return {};
}

// Torques, ratios and the equilibrium residual of the forces in solution; the vectors keep
// their storage from one call to the next.
template <class GMat, class WVec>
void completeSolution(const ForceProblem& problem, const GMat& G, const WVec& wrench, ForceSolution& solution)
{
    WVec residual = wrench;
    for (std::size_t i = 0; i < solution.f.size(); ++i)
        residual.noalias() += G.template middleCols<3>(3 * static_cast<Eigen::Index>(i)) * solution.f[i];
    solution.equilibriumError = residual.norm();
    solution.tau.resize(problem.J.size());
    solution.ratio.resize(problem.tauMax.empty() ? 0 : problem.J.size());
    for (std::size_t i = 0; i < problem.J.size(); ++i) {
        solution.tau[i].noalias() = problem.J[i].transpose() * solution.f[i];
        if (problem.tauMax.empty())
            continue;
        double largest = 0.0;
        for (Eigen::Index j = 0; j < solution.tau[i].size(); ++j)
            largest = std::max(largest, std::abs(solution.tau[i][j]) / problem.tauMax[i][j]);
        solution.ratio[i] = largest;
    }
}

/// G of the contacts into an existing matrix (of any storage).
template <class GMat>
void fillGraspMatrix(std::span<const Vec3> p, bool planar, GMat& G)
{
    const auto count = static_cast<Eigen::Index>(p.size());
    G.setZero(planar ? 3 : 6, 3 * count);
    for (Eigen::Index i = 0; i < count; ++i) {
        const Vec3& pi = p[static_cast<std::size_t>(i)];
        if (planar) {
            // τz = px fy − py fx; fz does not enter the plane's wrench.
            G(0, 3 * i) = 1.0;
            G(1, 3 * i + 1) = 1.0;
            G(2, 3 * i) = -pi.y();
            G(2, 3 * i + 1) = pi.x();
        } else {
            G.template block<3, 3>(0, 3 * i).setIdentity();
            G.template block<3, 3>(3, 3 * i) = skew(pi);
        }
    }
}

template <class WVec>
void fillExternalWrench(const ForceProblem& problem, WVec& wrench)
{
    if (problem.friction.planar) {
        wrench.resize(3);
        wrench << problem.forceExt.x(), problem.forceExt.y(), problem.torqueExt.z();
    } else {
        wrench.resize(6);
        wrench << problem.forceExt, problem.torqueExt;
    }
}

// The second stage may give back this much of the least largest ratio, relative.
constexpr double kSecondStageSlack = 1e-7;
// Weight of Σα (on the unit wrench) against Σ u_i in the second stage: a tie-break.
constexpr double kForceTieWeight = 1e-6;

double equilibriumBound(const Eigen::VectorXd& wrench)
{
    return kEquilibriumTolerance * std::max(1.0, wrench.norm());
}

} // namespace

double ForceSolution::maxRatio() const
{
    return ratio.empty() ? 0.0 : *std::max_element(ratio.begin(), ratio.end());
}

Eigen::MatrixXd graspMatrix(std::span<const Vec3> p, bool planar)
{
    Eigen::MatrixXd G;
    fillGraspMatrix(p, planar, G);
    return G;
}

Eigen::VectorXd externalWrench(const ForceProblem& problem)
{
    Eigen::VectorXd wrench;
    fillExternalWrench(problem, wrench);
    return wrench;
}

namespace {

/// The least-norm forces for Rows wrench rows (3 planar, 6 spatial) on matrices of at most
/// MaxColumns columns (Eigen::Dynamic: any), so that a grasp of a few contacts is solved with
/// fixed-size factorisations and without touching the heap.
template <int Rows, int MaxColumns>
void minNormForces(const ForceProblem& problem, ForceSolution& solution)
{
    using GMat = Eigen::Matrix<double, Rows, Eigen::Dynamic, 0, Rows, MaxColumns>;
    using WVec = Eigen::Matrix<double, Rows, 1>;
    using FVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxColumns, 1>;
    GMat G;
    fillGraspMatrix(problem.p, problem.friction.planar, G);
    WVec wrench;
    fillExternalWrench(problem, wrench);
    // With G of full row rank, G⁺ w = Gᵀ (G Gᵀ)⁻¹ w: a 3 × 3 or 6 × 6 solve, the common case
    // in the planner's inner loop. Ill-conditioned G Gᵀ falls back to the complete orthogonal
    // decomposition, which gives G⁺ also when G is rank-deficient.
    using Small = Eigen::Matrix<double, Rows, Rows>;
    const Small A = G * G.transpose();
    const Eigen::LDLT<Small> ldlt(A);
    const auto& d = ldlt.vectorD();
    const double dMax = d.cwiseAbs().maxCoeff(), dMin = d.minCoeff();
    FVec f;
    Eigen::Index rank = G.rows();
    if (ldlt.info() == Eigen::Success && dMin > 1e-12 * std::max(dMax, 1e-300)) {
        f.noalias() = -G.transpose() * ldlt.solve(wrench);
    } else {
        const Eigen::MatrixXd Gd = G;
        const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(Gd);
        f = -cod.solve(Eigen::VectorXd(wrench));
        rank = cod.rank();
    }
    solution.f.resize(problem.p.size());
    for (std::size_t i = 0; i < problem.p.size(); ++i)
        solution.f[i] = f.template segment<3>(3 * static_cast<Eigen::Index>(i));
    completeSolution(problem, G, wrench, solution);
    solution.solved = solution.equilibriumError <= equilibriumBound(wrench);
    if (!solution.solved) {
        solution.failure = text("the contacts cannot balance the external wrench (grasp matrix rank ",
                                rank, " of ", G.rows(), "): least-squares residual ",
                                solution.equilibriumError);
    }
}

// Grasps of up to this many contacts are solved on the stack.
constexpr int kStackContacts = 8;

} // namespace

void solveMinNormForces(const ForceProblem& problem, ForceSolution& solution)
{
    solution.solved = false;
    solution.equilibriumError = 0.0;
    solution.failure = checkProblem(problem);
    if (!solution.failure.empty()) {
        solution.f.clear();
        solution.tau.clear();
        solution.ratio.clear();
        return;
    }
    const bool small = problem.p.size() <= static_cast<std::size_t>(kStackContacts);
    if (problem.friction.planar)
        small ? minNormForces<3, 3 * kStackContacts>(problem, solution) : minNormForces<3, Eigen::Dynamic>(problem, solution);
    else
        small ? minNormForces<6, 3 * kStackContacts>(problem, solution) : minNormForces<6, Eigen::Dynamic>(problem, solution);
}

ForceSolution solveMinNormForces(const ForceProblem& problem)
{
    ForceSolution solution;
    solveMinNormForces(problem, solution);
    return solution;
}

namespace {

ForceSolution solveFrictionLp(const ForceProblem& problem)
{
    ForceSolution solution;
    const int rows = wrenchRows(problem);
    const Eigen::MatrixXd G = graspMatrix(problem.p, problem.friction.planar);
    const Eigen::VectorXd wrench = externalWrench(problem);
    const double wrenchNorm = wrench.norm();
    const std::size_t contacts = problem.p.size();
    const int fingers = static_cast<int>(contacts);
    solution.f.assign(contacts, Vec3::Zero());
    if (wrenchNorm == 0.0) {
        // Nothing to balance: no force is the least force and needs no torque.
        completeSolution(problem, G, wrench, solution);
        solution.solved = true;
        return solution;
    }

    // The LP is positively homogeneous in w_ext (α, u and t scale with it): solve for the unit
    // wrench, which keeps Clp's absolute tolerances meaningful, and scale back.
    const Eigen::VectorXd unitWrench = wrench / wrenchNorm;
    const int perContact = frictionConeEdgeCount(problem.friction);
    std::vector<std::vector<Vec3>> edges(contacts);
    for (std::size_t i = 0; i < contacts; ++i)
        edges[i] = frictionConeEdges(problem.n[i], problem.friction);
    const bool limited = !problem.tauMax.empty();

    // Columns: α_il (contact after contact, edge after edge); when limited also u_i, finger i's
    // largest ratio, and t, the largest of all.
    // Rows: G E α = −ŵ; when limited, per joint j of contact i a_ij·α − u_i ≤ 0 and
    // a_ij·α + u_i ≥ 0 with a_ij = (J_iᵀ e_il)_j / τmax_ij, then per finger u_i − t ≤ 0.
    const int alphaColumns = fingers * perContact;
    const int tColumn = alphaColumns + fingers;
    const int columns = limited ? tColumn + 1 : alphaColumns;
    std::vector<int> firstTorqueRow(contacts, 0);
    int rowCount = rows;
    if (limited) {
        for (std::size_t i = 0; i < contacts; ++i) {
            firstTorqueRow[i] = rowCount;
            rowCount += 2 * static_cast<int>(problem.J[i].cols());
        }
    }
    const int firstFingerRow = rowCount;
    if (limited)
        rowCount += fingers;

    std::vector<CoinBigIndex> start;
    std::vector<int> index;
    std::vector<double> value;
    start.reserve(static_cast<std::size_t>(columns) + 1);
    auto add = [&](int row, double coefficient) {
        index.push_back(row);
        value.push_back(coefficient);
    };
    // Torque rows divided by the grasp's size, so that all equality rows are of the same order
    // and Clp runs unscaled (its scaling pass costs more than the solve at this size).
    double length = 0.0;
    for (const Vec3& p : problem.p)
        length = std::max(length, p.norm());
    if (!(length > 0.0))
        length = 1.0;
    Eigen::VectorXd rowWeight = Eigen::VectorXd::Ones(rows);
    rowWeight.tail(problem.friction.planar ? 1 : 3).setConstant(1.0 / length);
    for (std::size_t i = 0; i < contacts; ++i) {
        const Eigen::MatrixXd Gi = G.middleCols<3>(3 * static_cast<Eigen::Index>(i));
        for (const Vec3& e : edges[i]) {
            start.push_back(static_cast<CoinBigIndex>(index.size()));
            const Eigen::VectorXd wrenchOfEdge = (Gi * e).cwiseProduct(rowWeight);
            for (int r = 0; r < rows; ++r) {
                if (wrenchOfEdge[r] != 0.0)
                    add(r, wrenchOfEdge[r]);
            }
            if (!limited)
                continue;
            const Eigen::VectorXd a = (problem.J[i].transpose() * e).cwiseQuotient(problem.tauMax[i]);
            for (Eigen::Index j = 0; j < a.size(); ++j) {
                if (a[j] == 0.0)
                    continue;
                const int row = firstTorqueRow[i] + 2 * static_cast<int>(j);
                add(row, a[j]);
                add(row + 1, a[j]);
            }
        }
    }
    if (limited) {
        for (std::size_t i = 0; i < contacts; ++i) {
            start.push_back(static_cast<CoinBigIndex>(index.size()));
            for (Eigen::Index j = 0; j < problem.J[i].cols(); ++j) {
                const int row = firstTorqueRow[i] + 2 * static_cast<int>(j);
                add(row, -1.0);
                add(row + 1, 1.0);
            }
            add(firstFingerRow + static_cast<int>(i), 1.0);
        }
        start.push_back(static_cast<CoinBigIndex>(index.size()));
        for (int i = 0; i < fingers; ++i)
            add(firstFingerRow + i, -1.0);
    }
    start.push_back(static_cast<CoinBigIndex>(index.size()));

    const double inf = COIN_DBL_MAX;
    const auto columnsSize = static_cast<std::size_t>(columns);
    const auto rowsSize = static_cast<std::size_t>(rowCount);
    std::vector<double> columnLower(columnsSize, 0.0);
    std::vector<double> columnUpper(columnsSize, inf);
    std::vector<double> objective(columnsSize, 0.0);
    std::vector<double> rowLower(rowsSize, -inf);
    std::vector<double> rowUpper(rowsSize, 0.0);
    for (int r = 0; r < rows; ++r)
        rowLower[static_cast<std::size_t>(r)] = rowUpper[static_cast<std::size_t>(r)] =
            -unitWrench[r] * rowWeight[r];
    for (int row = rows; row < firstFingerRow; row += 2) {
        rowLower[static_cast<std::size_t>(row) + 1] = 0.0;
        rowUpper[static_cast<std::size_t>(row) + 1] = inf;
    }
    if (limited)
        objective[static_cast<std::size_t>(tColumn)] = 1.0;
    else
        std::fill(objective.begin(), objective.end(), 1.0);

    ClpSimplex model;
    model.setLogLevel(0);
    model.scaling(0);
    model.loadProblem(columns, rowCount, start.data(), index.data(), value.data(),
                      columnLower.data(), columnUpper.data(), objective.data(), rowLower.data(),
                      rowUpper.data());
    // Costs are ≥ 0 on variables at their lower bound 0: the slack basis is dual feasible.
    // Keep the factorisation for the second stage.
    model.dual(0, 1);
    if (model.isProvenPrimalInfeasible()) {
        solution.failure = "no force inside the linearised friction cones balances the external wrench";
        solution.f.clear();
        return solution;
    }
    if (!model.isProvenOptimal()) {
        solution.failure =
            text("the force LP did not reach an optimum (Clp status ", model.status(), ")");
        solution.f.clear();
        return solution;
    }
    if (limited) {
        // Second, lexicographic stage: keep the least largest ratio t*, then minimise the sum of
        // the fingers' largest ratios (the paper's P_τ), with a small weight on the edge forces to
        // pick the least force among equals.
        const double best = model.primalColumnSolution()[tColumn];
        model.setColumnUpper(tColumn, best * (1.0 + kSecondStageSlack) + 1e-12);
        for (int c = 0; c < columns; ++c) {
            const double cost = c < alphaColumns ? kForceTieWeight : c < tColumn ? 1.0 : 0.0;
            model.setObjectiveCoefficient(c, cost);
        }
        model.primal(0, 2);
        if (!model.isProvenOptimal()) {
            solution.failure = text("the force LP's second stage did not reach an optimum ",
                                    "(Clp status ", model.status(), ")");
            solution.f.clear();
            return solution;
        }
    }
    const double* alpha = model.primalColumnSolution();
    for (std::size_t i = 0; i < contacts; ++i) {
        Vec3 force = Vec3::Zero();
        for (int l = 0; l < perContact; ++l) {
            const double a = std::max(0.0, alpha[static_cast<int>(i) * perContact + l]);
            force += a * edges[i][static_cast<std::size_t>(l)];
        }
        solution.f[i] = force * wrenchNorm;
    }
    completeSolution(problem, G, wrench, solution);
    // Clp's primal tolerance (1e-7 on the unit wrench) bounds the residual.
    solution.solved = true;
    return solution;
}

} // namespace

ForceSolution solveFrictionForces(const ForceProblem& problem)
{
    ForceSolution solution;
    solution.failure = checkProblem(problem);
    if (!solution.failure.empty())
        return solution;
    try {
        return solveFrictionLp(problem);
    } catch (const CoinError& error) {
        solution.failure = text("the force LP failed: ", error.message());
    } catch (const std::exception& error) {
        solution.failure = text("the force LP failed: ", error.what());
    }
    return solution;
}

} // namespace dexplan

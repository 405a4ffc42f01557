#include "core/kinematics/finger_kinematics.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>

namespace dexplan {

namespace {

/// X ← X · Rot(axis, v): a rotation about a coordinate axis (the common URDF case) touches two
/// columns; any other axis goes through Rodrigues' formula.
void rotateBy(Pose& X, const Vec3& axis, double v)
{
    const double c = std::cos(v), s = std::sin(v);
    auto R = X.linear();
    auto turn = [&](int i, int k, double sign) { // columns i, k of a rotation by sign·v about i × k
        const Vec3 ci = R.col(i), ck = R.col(k);
        R.col(i) = c * ci + sign * s * ck;
        R.col(k) = c * ck - sign * s * ci;
    };
    for (int a = 0; a < 3; ++a) {
        const int i = (a + 1) % 3, k = (a + 2) % 3;
        if (axis[i] == 0.0 && axis[k] == 0.0 && std::abs(axis[a]) == 1.0) {
            turn(i, k, axis[a]);
            return;
        }
    }
    Mat3 K;
    K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    const Mat3 rot = Mat3::Identity() + s * K + (1.0 - c) * K * K;
    R = R * rot;
}

/// X ← X · (motion of joint j by value v).
void moveBy(Pose& X, const ChainJoint& j, double v)
{
    if (j.type == JointType::Revolute)
        rotateBy(X, j.axis, v);
    else if (j.type == JointType::Prismatic)
        X.translation() += X.linear() * (v * j.axis);
}

template <class Q>
double jointValue(const ChainJoint& j, const Q& q)
{
    return j.dof < 0 ? 0.0 : j.multiplier * q[j.dof] + j.offset;
}

/// Walks the chain, calling visit(joint, X_HJ after the joint's motion, world axis, world origin) per joint.
template <class Q, class Visit>
Pose walk(const Finger& finger, const Q& q, Visit&& visit)
{
    Pose X = finger.X_HB;
    for (const ChainJoint& j : finger.chain) {
        if (j.translationOnly)
            X.translation() += X.linear() * j.X_PJ.translation();
        else
            X = X * j.X_PJ;
        const Vec3 axis_H = X.linear() * j.axis;
        const Vec3 origin_H = X.translation();
        moveBy(X, j, jointValue(j, q));
        visit(j, X, axis_H, origin_H);
    }
    return X;
}

/// A driven joint's axis and origin in H, for the Jacobians.
struct Axis {
    const ChainJoint* joint;
    Vec3 axis, origin;
};

/// The driven joints' axes at q (a few on the stack; a chain longer than that spills to the heap).
class Axes {
public:
    void add(const ChainJoint& j, const Vec3& a, const Vec3& o)
    {
        if (m_count < m_local.size())
            m_local[m_count] = {&j, a, o};
        else
            m_more.push_back({&j, a, o});
        ++m_count;
    }
    std::size_t size() const { return m_count; }
    const Axis& operator[](std::size_t k) const { return k < m_local.size() ? m_local[k] : m_more[k - m_local.size()]; }

private:
    std::array<Axis, 16> m_local{};
    std::vector<Axis> m_more;
    std::size_t m_count = 0;
};

/// Pose of the tip link at q, the driven joints' axes collected on the way.
template <class Q>
Pose walkAxes(const Finger& finger, const Q& q, Axes& axes)
{
    return walk(finger, q, [&](const ChainJoint& j, const Pose&, const Vec3& a, const Vec3& o) {
        if (j.dof >= 0)
            axes.add(j, a, o);
    });
}

/// d centre / d q from the axes: revolute joints ω × (c − o), prismatic ones their axis.
template <class J>
void centerJacobian(const Axes& axes, const Vec3& center, J& Jc)
{
    Jc.setZero();
    for (std::size_t k = 0; k < axes.size(); ++k) {
        const Axis& ax = axes[k];
        const double m = ax.joint->multiplier;
        if (ax.joint->type == JointType::Revolute)
            Jc.col(ax.joint->dof) += m * ax.axis.cross(center - ax.origin);
        else
            Jc.col(ax.joint->dof) += m * ax.axis;
    }
}

/// A⁻¹ b for a symmetric positive definite 3 × 3 A, by an unrolled Cholesky factorisation (the
/// IK's damped J Jᵀ + μI); LDLT with pivoting if rounding leaves a pivot that is not positive.
Vec3 solveSpd3(const Mat3& A, const Vec3& b)
{
    const double l00 = std::sqrt(A(0, 0));
    const double l10 = A(1, 0) / l00, l20 = A(2, 0) / l00;
    const double d11 = A(1, 1) - l10 * l10;
    const double l11 = std::sqrt(d11);
    const double l21 = (A(2, 1) - l20 * l10) / l11;
    const double d22 = A(2, 2) - l20 * l20 - l21 * l21;
    if (!(A(0, 0) > 0.0) || !(d11 > 0.0) || !(d22 > 0.0))
        return A.ldlt().solve(b);
    const double l22 = std::sqrt(d22);
    const double y0 = b[0] / l00, y1 = (b[1] - l10 * y0) / l11, y2 = (b[2] - l20 * y0 - l21 * y1) / l22;
    const double x2 = y2 / l22, x1 = (y1 - l21 * x2) / l11, x0 = (y0 - l10 * x1 - l20 * x2) / l00;
    return Vec3(x0, x1, x2);
}

/// 2 if every revolute axis is parallel (and prismatic axes perpendicular to it): the fingertip
/// centre then moves in a plane; else 3. Rotations about parallel axes keep them parallel, so
/// this holds at every q if it holds at one.
int taskDimension(const Axes& axes)
{
    Vec3 first = Vec3::Zero();
    for (std::size_t k = 0; k < axes.size(); ++k)
        if (axes[k].joint->type == JointType::Revolute) {
            first = axes[k].axis;
            break;
        }
    if (first.isZero())
        return 3;
    for (std::size_t k = 0; k < axes.size(); ++k) {
        const Axis& ax = axes[k];
        if (ax.joint->type == JointType::Revolute ? first.cross(ax.axis).norm() > 1e-9
                                                  : std::abs(first.dot(ax.axis)) > 1e-9)
            return 3;
    }
    return 2;
}

} // namespace

Eigen::VectorXd jointValues(const Finger& finger, const Eigen::VectorXd& q)
{
    Eigen::VectorXd v(static_cast<Eigen::Index>(finger.chain.size()));
    for (std::size_t k = 0; k < finger.chain.size(); ++k)
        v[static_cast<Eigen::Index>(k)] = jointValue(finger.chain[k], q);
    return v;
}

std::vector<Pose> linkPoses(const Finger& finger, const Eigen::VectorXd& q)
{
    std::vector<Pose> poses;
    poses.reserve(finger.chain.size());
    walk(finger, q, [&](const ChainJoint&, const Pose& X, const Vec3&, const Vec3&) { poses.push_back(X); });
    return poses;
}

Pose tipLinkPose(const Finger& finger, const Eigen::VectorXd& q)
{
    return walk(finger, q, [](const ChainJoint&, const Pose&, const Vec3&, const Vec3&) {});
}

Vec3 fingertipCenter(const Finger& finger, const Eigen::VectorXd& q)
{
    return tipLinkPose(finger, q) * finger.tipCenter_L;
}

FingertipState fingertip(const Finger& finger, const Eigen::VectorXd& q, std::vector<Pose>* links)
{
    Axes axes;
    if (links) {
        links->clear();
        links->reserve(finger.chain.size());
    }
    const Pose X = walk(finger, q, [&](const ChainJoint& j, const Pose& X_HL, const Vec3& a, const Vec3& o) {
        if (j.dof >= 0)
            axes.add(j, a, o);
        if (links)
            links->push_back(X_HL);
    });
    FingertipState s;
    s.center = X * finger.tipCenter_L;
    s.padNormal = (X.linear() * finger.padNormal_L).normalized();
    s.Jc.resize(3, finger.dofCount());
    centerJacobian(axes, s.center, s.Jc);
    s.Jw = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, finger.dofCount());
    for (std::size_t k = 0; k < axes.size(); ++k)
        if (axes[k].joint->type == JointType::Revolute)
            s.Jw.col(axes[k].joint->dof) += axes[k].joint->multiplier * axes[k].axis;
    return s;
}

namespace {

/// The solver, on vectors of at most Max entries (Eigen::Dynamic: any), so that a finger of a
/// usual size solves without a heap allocation per iteration.
template <int Max>
IkResult solveIk(const Finger& finger, const Vec3& target_H, const Eigen::VectorXd& seed, const IkOptions& options)
{
    using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, Max, 1>;
    using Jac = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, Max>;
    const int n = finger.dofCount();
    VecN lo(n), hi(n);
    for (int i = 0; i < n; ++i) {
        lo[i] = finger.dofs[static_cast<std::size_t>(i)].lower;
        hi[i] = finger.dofs[static_cast<std::size_t>(i)].upper;
    }
    const VecN mid = 0.5 * (lo + hi);
    IkResult result;
    if (seed.size() != n || !seed.allFinite()) {
        result.q = mid;
        result.error = (target_H - fingertipCenter(finger, result.q)).norm();
        return result;
    }

    // The fingertip centre and its Jacobian at a configuration.
    struct State {
        Vec3 center;
        Jac Jc;
    };
    Axes firstAxes;
    auto evaluate = [&](const VecN& at, Axes& axes) {
        State st;
        st.center = walkAxes(finger, at, axes) * finger.tipCenter_L;
        st.Jc.resize(3, n);
        centerJacobian(axes, st.center, st.Jc);
        return st;
    };
    auto stateAt = [&](const VecN& at) {
        Axes axes;
        return evaluate(at, axes);
    };

    VecN q = seed.cwiseMax(lo).cwiseMin(hi);
    State s = evaluate(q, firstAxes);
    double err = (target_H - s.center).norm();
    const int task = taskDimension(firstAxes);
    const bool redundant = n > task;
    double mu = options.damping * options.damping;
    constexpr double kNullGain = 0.5;   // fraction of the way to the middle per step, in the null space
    constexpr double kNullDone = 1e-6;  // rad (or m): the null-space step below which we stop
    bool useNull = redundant;

    // At a joint limit where the finger is singular (a stretched finger, q at 0) the error gradient
    // can point out of the range although the target lies inside it: the solver then stalls on the
    // limit. Moving such DOFs a little inward and going on escapes that trap.
    constexpr int kMaxEscapes = 3;
    constexpr double kAtLimit = 1e-9;        // rad or m: this close to a limit counts as on it
    constexpr double kEscapeFraction = 0.03; // of the joint range
    int escapes = 0, stalls = 0;
    VecN bestQ = q;
    double bestErr = err;
    // Where each escape started: an escape from (nearly) the same configuration as an earlier one
    // would retrace the same path back to the same point, so it is not tried.
    std::array<VecN, kMaxEscapes> escapedFrom;
    constexpr double kSameStart = 1e-9; // rad or m, per DOF
    auto escape = [&] {
        if (escapes >= kMaxEscapes)
            return false;
        for (int k = 0; k < escapes; ++k)
            if ((escapedFrom[static_cast<std::size_t>(k)] - q).cwiseAbs().maxCoeff() < kSameStart)
                return false;
        escapedFrom[static_cast<std::size_t>(escapes)] = q;
        ++escapes;
        bool moved = false;
        for (int i = 0; i < n; ++i) {
            const double step = kEscapeFraction * (hi[i] - lo[i]);
            if (q[i] <= lo[i] + kAtLimit && step > 0) {
                q[i] = lo[i] + step;
                moved = true;
            } else if (q[i] >= hi[i] - kAtLimit && step > 0) {
                q[i] = hi[i] - step;
                moved = true;
            }
        }
        if (moved) {
            s = stateAt(q);
            err = (target_H - s.center).norm();
            mu = options.damping * options.damping;
            stalls = 0;
        }
        return moved;
    };

    VecN dq(n), nullStep(n), gradient(n), mask(n), qTrial(n);
    Jac J(3, n);
    int it = 0;
    for (; it < options.maxIterations; ++it) {
        if (err < bestErr) {
            bestErr = err;
            bestQ = q;
        }
        // Converged: a non-redundant finger needs no step to tell (a redundant one still moves
        // toward the middle of its ranges until the null-space step is small).
        if (err < options.tolerance && !useNull)
            break;
        const Vec3 e = target_H - s.center;
        // Active set: DOFs at a limit that the step would push further out are held (mask 0).
        mask.setOnes();
        double jacobianNorm = 0.0;
        for (int pass = 0; pass <= n; ++pass) {
            J = s.Jc;
            for (int i = 0; i < n; ++i)
                if (mask[i] == 0.0)
                    J.col(i).setZero();
            gradient = J.transpose() * e;
            jacobianNorm = J.norm();
            nullStep.setZero();
            if (useNull) {
                // dq = Σ_k s_k / (s_k² + μ) (u_k · e) v_k, and the null-space projector from the same SVD.
                const Eigen::JacobiSVD<Jac> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
                const auto& sv = svd.singularValues();
                dq.setZero();
                Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, Max, Max> N = mask.asDiagonal();
                const double smax = sv.size() > 0 ? sv[0] : 0.0;
                for (Eigen::Index k = 0; k < sv.size(); ++k) {
                    const double sk = sv[k];
                    dq += (sk / (sk * sk + mu)) * svd.matrixU().col(k).dot(e) * svd.matrixV().col(k);
                    if (k < task && sk > 1e-9 * std::max(1.0, smax))
                        N -= svd.matrixV().col(k) * svd.matrixV().col(k).transpose();
                }
                nullStep = N * (mask.asDiagonal() * (kNullGain * (mid - q)));
                dq += nullStep;
            } else {
                // The same damped step without the SVD: dq = Jᵀ (J Jᵀ + μ I)⁻¹ e, a 3 × 3 solve.
                const Mat3 A = J * J.transpose() + mu * Mat3::Identity();
                dq = J.transpose() * solveSpd3(A, e);
            }
            bool changed = false;
            for (int i = 0; i < n; ++i) {
                if (mask[i] == 0.0)
                    continue;
                if ((q[i] <= lo[i] + kAtLimit && dq[i] < 0) || (q[i] >= hi[i] - kAtLimit && dq[i] > 0)) {
                    mask[i] = 0.0;
                    changed = true;
                }
            }
            if (!changed)
                break;
        }

        if (err < options.tolerance && (!useNull || nullStep.norm() < kNullDone))
            break;
        // Stuck: at the limits, or at a stationary point of the error over the free DOFs (e normal to
        // what they can move the centre along, to rounding); no damping makes progress from here.
        constexpr double kStationary = 1e-9;
        if (dq.norm() < 1e-15 || (err >= options.tolerance && gradient.norm() <= kStationary * jacobianNorm * err)) {
            if (err >= options.tolerance && escape())
                continue;
            break;
        }

        qTrial = (q + dq).cwiseMax(lo).cwiseMin(hi);
        State trial = stateAt(qTrial);
        const double errTrial = (target_H - trial.center).norm();
        if (errTrial < err || errTrial < options.tolerance) {
            stalls = errTrial > 0.5 * err && errTrial >= options.tolerance ? stalls + 1 : 0;
            q = qTrial;
            s = trial;
            err = errTrial;
            mu = std::max(mu * 0.25, 1e-16);
            useNull = redundant;
        } else if (useNull && nullStep.norm() > 0) {
            useNull = false; // the null-space motion cost too much accuracy: retry with the primary task alone
        } else {
            mu = mu * 8.0 + 1e-12;
            ++stalls;
            if (mu > 1e6 && !escape())
                break;
        }
        if (stalls >= 4 && escape())
            continue;
    }
    if (err < bestErr) {
        bestErr = err;
        bestQ = q;
    }
    result.iterations = it;
    result.q = bestQ;
    result.error = bestErr;
    result.converged = bestErr < options.tolerance;
    return result;
}

// Fingers of up to this many DOFs solve on the stack (real hands have 3 to 5 per finger).
constexpr int kStackDofs = 8;

} // namespace

IkResult solveFingertipIk(const Finger& finger, const Vec3& target_H, const Eigen::VectorXd& seed,
                          const IkOptions& options)
{
    return finger.dofCount() <= kStackDofs ? solveIk<kStackDofs>(finger, target_H, seed, options)
                                           : solveIk<Eigen::Dynamic>(finger, target_H, seed, options);
}

} // namespace dexplan

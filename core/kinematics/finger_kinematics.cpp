#include "core/kinematics/finger_kinematics.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace dexplan {

namespace {

Pose jointMotion(const ChainJoint& j, double v)
{
    Pose M = Pose::Identity();
    if (j.type == JointType::Revolute)
        M.linear() = Eigen::AngleAxisd(v, j.axis).toRotationMatrix();
    else if (j.type == JointType::Prismatic)
        M.translation() = v * j.axis;
    return M;
}

double jointValue(const ChainJoint& j, const Eigen::VectorXd& q)
{
    return j.dof < 0 ? 0.0 : j.multiplier * q[j.dof] + j.offset;
}

/// Walks the chain, calling visit(joint, X_HJ after the joint's motion, world axis) per joint.
template <class Visit>
Pose walk(const Finger& finger, const Eigen::VectorXd& q, Visit&& visit)
{
    Pose X = finger.X_HB;
    for (const ChainJoint& j : finger.chain) {
        X = X * j.X_PJ;
        const Vec3 axis_H = X.linear() * j.axis;
        const Vec3 origin_H = X.translation();
        X = X * jointMotion(j, jointValue(j, q));
        visit(j, X, axis_H, origin_H);
    }
    return X;
}

Eigen::VectorXd clampTo(const Eigen::VectorXd& q, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi)
{
    return q.cwiseMax(lo).cwiseMin(hi);
}

/// 2 if every revolute axis is parallel (and prismatic axes perpendicular to it): the fingertip
/// centre then moves in a plane; else 3.
int taskDimension(const Finger& finger, const Eigen::VectorXd& q)
{
    Vec3 first = Vec3::Zero();
    bool planar = true;
    walk(finger, q, [&](const ChainJoint& j, const Pose&, const Vec3& a, const Vec3&) {
        if (j.type != JointType::Revolute)
            return;
        if (first.isZero())
            first = a;
        else if (first.cross(a).norm() > 1e-9)
            planar = false;
    });
    if (first.isZero())
        return 3;
    walk(finger, q, [&](const ChainJoint& j, const Pose&, const Vec3& a, const Vec3&) {
        if (j.type == JointType::Prismatic && std::abs(first.dot(a)) > 1e-9)
            planar = false;
    });
    return planar ? 2 : 3;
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

FingertipState fingertip(const Finger& finger, const Eigen::VectorXd& q)
{
    struct Axis {
        const ChainJoint* joint;
        Vec3 axis, origin;
    };
    Axis axes[32];
    std::vector<Axis> more;
    std::size_t count = 0;
    const Pose X = walk(finger, q, [&](const ChainJoint& j, const Pose&, const Vec3& a, const Vec3& o) {
        if (j.dof < 0)
            return;
        if (count < std::size(axes))
            axes[count] = {&j, a, o};
        else
            more.push_back({&j, a, o});
        ++count;
    });
    FingertipState s;
    s.center = X * finger.tipCenter_L;
    s.padNormal = (X.linear() * finger.padNormal_L).normalized();
    s.Jc = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, finger.dofCount());
    s.Jw = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, finger.dofCount());
    for (std::size_t k = 0; k < count; ++k) {
        const Axis& ax = k < std::size(axes) ? axes[k] : more[k - std::size(axes)];
        const double m = ax.joint->multiplier;
        if (ax.joint->type == JointType::Revolute) {
            s.Jc.col(ax.joint->dof) += m * ax.axis.cross(s.center - ax.origin);
            s.Jw.col(ax.joint->dof) += m * ax.axis;
        } else {
            s.Jc.col(ax.joint->dof) += m * ax.axis;
        }
    }
    return s;
}

IkResult solveFingertipIk(const Finger& finger, const Vec3& target_H, const Eigen::VectorXd& seed,
                          const IkOptions& options)
{
    const int n = finger.dofCount();
    const Eigen::VectorXd lo = finger.lower(), hi = finger.upper();
    const Eigen::VectorXd mid = 0.5 * (lo + hi);
    IkResult result;
    if (seed.size() != n || !seed.allFinite()) {
        result.q = mid;
        result.error = (target_H - fingertipCenter(finger, mid)).norm();
        return result;
    }

    Eigen::VectorXd q = clampTo(seed, lo, hi);
    FingertipState s = fingertip(finger, q);
    double err = (target_H - s.center).norm();
    const int task = taskDimension(finger, q);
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
    Eigen::VectorXd bestQ = q;
    double bestErr = err;
    // Where each escape started: an escape from (nearly) the same configuration as an earlier one
    // would retrace the same path back to the same point, so it is not tried.
    std::vector<Eigen::VectorXd> escapedFrom;
    constexpr double kSameStart = 1e-9; // rad or m, per DOF
    auto escape = [&] {
        if (escapes >= kMaxEscapes)
            return false;
        for (const Eigen::VectorXd& from : escapedFrom)
            if ((from - q).cwiseAbs().maxCoeff() < kSameStart)
                return false;
        escapedFrom.push_back(q);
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
            s = fingertip(finger, q);
            err = (target_H - s.center).norm();
            mu = options.damping * options.damping;
            stalls = 0;
        }
        return moved;
    };

    int it = 0;
    for (; it < options.maxIterations; ++it) {
        if (err < bestErr) {
            bestErr = err;
            bestQ = q;
        }
        const Vec3 e = target_H - s.center;
        // Active set: DOFs at a limit that the step would push further out are held.
        std::vector<bool> freeDof(static_cast<std::size_t>(n), true);
        Eigen::VectorXd dq(n), nullStep(n), gradient(n);
        double jacobianNorm = 0.0;
        for (int pass = 0; pass <= n; ++pass) {
            Eigen::Matrix<double, 3, Eigen::Dynamic> J = s.Jc;
            Eigen::VectorXd mask = Eigen::VectorXd::Ones(n);
            for (int i = 0; i < n; ++i)
                if (!freeDof[static_cast<std::size_t>(i)]) {
                    J.col(i).setZero();
                    mask[i] = 0;
                }
            gradient = J.transpose() * e;
            jacobianNorm = J.norm();
            nullStep.setZero();
            if (useNull) {
                // dq = Σ_k s_k / (s_k² + μ) (u_k · e) v_k, and the null-space projector from the same SVD.
                const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
                const Eigen::VectorXd& sv = svd.singularValues();
                dq.setZero();
                Eigen::MatrixXd N = mask.asDiagonal();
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
                const Eigen::Matrix3d A = J * J.transpose() + mu * Eigen::Matrix3d::Identity();
                dq = J.transpose() * A.ldlt().solve(e);
            }
            bool changed = false;
            for (int i = 0; i < n; ++i) {
                if (!freeDof[static_cast<std::size_t>(i)])
                    continue;
                if ((q[i] <= lo[i] + kAtLimit && dq[i] < 0) || (q[i] >= hi[i] - kAtLimit && dq[i] > 0)) {
                    freeDof[static_cast<std::size_t>(i)] = false;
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

        const Eigen::VectorXd qTrial = clampTo(q + dq, lo, hi);
        FingertipState trial = fingertip(finger, qTrial);
        const double errTrial = (target_H - trial.center).norm();
        if (errTrial < err || errTrial < options.tolerance) {
            stalls = errTrial > 0.5 * err && errTrial >= options.tolerance ? stalls + 1 : 0;
            q = qTrial;
            s = std::move(trial);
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

} // namespace dexplan

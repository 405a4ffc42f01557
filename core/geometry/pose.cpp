#include "core/geometry/pose.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dexplan {

Mat3 rotationFromRpy(const Vec3& rpy)
{
    return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY())
            * Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
        .toRotationMatrix();
}

Vec3 rpyFromRotation(const Mat3& R)
{
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    if (std::abs(std::cos(pitch)) < 1e-9) {
        // Gimbal lock: put all of the rotation about z into yaw.
        return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
    }
    return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Pose makePose(const Vec3& p, const Vec3& rpy)
{
    Pose X = Pose::Identity();
    X.linear() = rotationFromRpy(rpy);
    X.translation() = p;
    return X;
}

Pose applyMotion(const Pose& X_HO_start, const Motion& motion)
{
    Pose X = Pose::Identity();
    X.translation() = X_HO_start.translation() + motion.dp;
    X.linear() = X_HO_start.linear() * motion.dR;
    return X;
}

std::vector<Motion> interpolateMotion(const std::vector<Motion>& waypoints, int count,
                                      double rotationLengthScale)
{
    assert(count >= 2);
    std::vector<Motion> knots;
    knots.reserve(waypoints.size() + 1);
    knots.push_back(Motion{});
    knots.insert(knots.end(), waypoints.begin(), waypoints.end());

    // Cumulative length along the polyline of knots.
    std::vector<double> length(knots.size(), 0.0);
    for (std::size_t k = 1; k < knots.size(); ++k) {
        const double dp = (knots[k].dp - knots[k - 1].dp).norm();
        const double da = Eigen::AngleAxisd(knots[k - 1].dR.transpose() * knots[k].dR).angle();
        length[k] = length[k - 1] + dp + rotationLengthScale * da;
    }

    std::vector<Motion> via;
    via.reserve(static_cast<std::size_t>(count));
    const double total = length.back();
    for (int i = 0; i < count; ++i) {
        const double s = total * i / (count - 1);
        if (knots.size() == 1 || total <= 0.0) {
            via.push_back(knots.back());
            continue;
        }
        std::size_t k = 1;
        while (k + 1 < knots.size() && length[k] < s)
            ++k;
        const double span = length[k] - length[k - 1];
        const double t = span > 0.0 ? std::clamp((s - length[k - 1]) / span, 0.0, 1.0) : 1.0;
        Motion m;
        m.dp = (1.0 - t) * knots[k - 1].dp + t * knots[k].dp;
        const Eigen::Quaterniond q0(knots[k - 1].dR), q1(knots[k].dR);
        m.dR = q0.slerp(t, q1).toRotationMatrix();
        via.push_back(m);
    }
    return via;
}

Mat3 skew(const Vec3& a)
{
    Mat3 S;
    S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    return S;
}

} // namespace dexplan

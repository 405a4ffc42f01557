#pragma once

// Frames in names, where a transform could be misread:
//   X_AB   pose of frame B expressed in frame A (so p_A = X_AB * p_B)
//   p_AC   point C expressed in frame A
//   R_AB   rotation of B in A
// H is the hand frame (the root link of the hand's URDF), O the object frame at its centre of
// mass, L a link frame, B a finger's base frame. SI units throughout: m, rad, N, N·m.

#include <Eigen/Geometry>
#include <vector>

namespace dexplan {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Pose = Eigen::Isometry3d;

/// Rotation from roll, pitch, yaw in rad (fixed axes x, then y, then z: R = Rz(yaw) Ry(pitch) Rx(roll)).
Mat3 rotationFromRpy(const Vec3& rpy);

/// Roll, pitch, yaw in rad of a rotation, inverse of rotationFromRpy (pitch in [-π/2, π/2]).
Vec3 rpyFromRotation(const Mat3& R);

/// Pose from a translation and roll, pitch, yaw in rad.
Pose makePose(const Vec3& p, const Vec3& rpy = Vec3::Zero());

/// A relative motion step: Δp in H, ΔR about the object's own axes at its CM.
struct Motion {
    Vec3 dp = Vec3::Zero();
    Mat3 dR = Mat3::Identity();
};

/// Object pose after a relative motion from a start pose: p = p0 + Δp, R = R0 ΔR.
Pose applyMotion(const Pose& X_HO_start, const Motion& motion);

/// Interpolates waypoints (relative to the start; the start itself is implicit, Δ = 0) into
/// count via points, start and end included, evenly spaced along the path length of the
/// polyline of waypoints (position length plus rotation angle times scale). count >= 2.
std::vector<Motion> interpolateMotion(const std::vector<Motion>& waypoints, int count,
                                      double rotationLengthScale);

/// Skew-symmetric matrix of a, so that skew(a) * b = a × b.
Mat3 skew(const Vec3& a);

} // namespace dexplan

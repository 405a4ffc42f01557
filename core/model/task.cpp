#include "core/model/task.h"

#include <array>
#include <cmath>
#include <utility>

namespace dexplan {

namespace {

constexpr std::array<std::pair<ForceModel, std::string_view>, 2> kForceModelNames{{
    {ForceModel::MinNorm, "min-norm"},
    {ForceModel::Friction, "friction"},
}};

bool samePose(const Pose& a, const Pose& b)
{
    return a.matrix() == b.matrix();
}

bool sameMotion(const Motion& a, const Motion& b)
{
    return a.dp == b.dp && a.dR == b.dR;
}

template <class T, class Equal>
bool sameList(const std::vector<T>& a, const std::vector<T>& b, Equal equal)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!equal(a[i], b[i]))
            return false;
    return true;
}

} // namespace

std::string_view forceModelName(ForceModel model)
{
    for (const auto& [m, name] : kForceModelNames)
        if (m == model)
            return name;
    return "unknown";
}

std::optional<ForceModel> forceModelFromName(std::string_view name)
{
    for (const auto& [m, n] : kForceModelNames)
        if (n == name)
            return m;
    return std::nullopt;
}

std::size_t gridCount(double lo, double hi, double step)
{
    if (!(hi > lo) || !(step > 0.0))
        return 1;
    return static_cast<std::size_t>(std::floor((hi - lo) / step + 1e-9)) + 1;
}

std::size_t regionPositionCount(const StartRegion& region)
{
    std::size_t n = 1;
    for (int i = 0; i < 3; ++i)
        n *= gridCount(region.min[i], region.max[i], region.step[i]);
    return n;
}

std::size_t regionOrientationCount(const StartRegion& region)
{
    std::size_t n = 1;
    for (int i = 0; i < 3; ++i)
        n *= gridCount(region.rpyMin[i], region.rpyMax[i], region.rpyStep[i]);
    return n;
}

std::vector<Mat3> regionOrientations(const StartRegion& region)
{
    std::array<std::size_t, 3> n{};
    for (int i = 0; i < 3; ++i)
        n[static_cast<std::size_t>(i)] = gridCount(region.rpyMin[i], region.rpyMax[i], region.rpyStep[i]);
    const Mat3 base = rotationFromRpy(region.orientation);
    std::vector<Mat3> out;
    out.reserve(n[0] * n[1] * n[2]);
    for (std::size_t k = 0; k < n[2]; ++k)
        for (std::size_t j = 0; j < n[1]; ++j)
            for (std::size_t i = 0; i < n[0]; ++i) {
                const Vec3 rpy(region.rpyMin.x() + static_cast<double>(i) * region.rpyStep.x(),
                               region.rpyMin.y() + static_cast<double>(j) * region.rpyStep.y(),
                               region.rpyMin.z() + static_cast<double>(k) * region.rpyStep.z());
                out.push_back(base * rotationFromRpy(rpy));
            }
    return out;
}

std::vector<Pose> regionPoses(const StartRegion& region, const Eigen::AlignedBox3d* box_H)
{
    Vec3 lo = region.min, hi = region.max;
    if (region.automatic) {
        if (!box_H || box_H->isEmpty())
            return {};
        lo = box_H->min();
        hi = box_H->max();
    }
    std::array<std::size_t, 3> n{};
    for (int i = 0; i < 3; ++i)
        n[static_cast<std::size_t>(i)] = gridCount(lo[i], hi[i], region.step[i]);
    const std::vector<Mat3> orientations = regionOrientations(region);
    std::vector<Pose> poses;
    poses.reserve(n[0] * n[1] * n[2] * orientations.size());
    for (std::size_t k = 0; k < n[2]; ++k)
        for (std::size_t j = 0; j < n[1]; ++j)
            for (std::size_t i = 0; i < n[0]; ++i) {
                const Vec3 p(lo.x() + static_cast<double>(i) * region.step.x(),
                             lo.y() + static_cast<double>(j) * region.step.y(),
                             lo.z() + static_cast<double>(k) * region.step.z());
                for (const Mat3& R : orientations) {
                    Pose X = Pose::Identity();
                    X.linear() = R;
                    X.translation() = p;
                    poses.push_back(X);
                }
            }
    return poses;
}

Vec3 Task::gravityDirection() const
{
    return planar() ? Vec3(0.0, -1.0, 0.0) : Vec3(0.0, 0.0, -1.0);
}

Vec3 Task::externalForce(double mass) const
{
    return addWeight ? Vec3(forceExt + mass * gravity * gravityDirection()) : forceExt;
}

std::size_t Task::startPoseCount() const
{
    if (problem == 1)
        return startPoses.size();
    if (region.automatic)
        return 0;
    return regionPositionCount(region) * regionOrientationCount(region);
}

bool operator==(const Task& a, const Task& b)
{
    return a.version == b.version && a.name == b.name && a.description == b.description
        && a.handProfile == b.handProfile && a.packagePaths == b.packagePaths && a.fingers == b.fingers
        && a.declaredPlanar == b.declaredPlanar && a.object == b.object
        && sameList(a.waypoints, b.waypoints, sameMotion) && a.viaPoints == b.viaPoints
        && a.forceExt == b.forceExt && a.torqueExt == b.torqueExt && a.addWeight == b.addWeight
        && a.gravity == b.gravity && a.mu == b.mu && a.coneEdges == b.coneEdges && a.torqueScale == b.torqueScale
        && a.lambdaQ == b.lambdaQ && a.lambdaA == b.lambdaA && a.forceModel == b.forceModel
        && a.problem == b.problem && sameList(a.startPoses, b.startPoses, samePose) && a.region == b.region
        && a.grasps == b.grasps && a.enumerateGrasps == b.enumerateGrasps && a.graspStride == b.graspStride
        && a.mapResolution == b.mapResolution && a.topK == b.topK
        && a.collisionTolerance == b.collisionTolerance;
}

} // namespace dexplan

#include "core/planning/start_poses.h"

#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "core/model/task.h"
#include "core/planning/planner.h"

#include <cmath>

namespace dexplan {

double sampleCountReal(double lo, double hi, double step)
{
    if (!(step > 0.0) || !(hi > lo))
        return 1.0;
    return std::floor((hi - lo) / step + 1e-9) + 1.0;
}

int sampleCount(double lo, double hi, double step)
{
    return static_cast<int>(sampleCountReal(lo, hi, step));
}

Eigen::AlignedBox3d mapWorkspace(const HandMaps& maps)
{
    Eigen::AlignedBox3d box;
    for (const FingerMap& m : maps.fingers())
        box.extend(m.bounds());
    return box;
}

Eigen::AlignedBox3d startRegionBox(const LoadedTask& loaded, const Eigen::AlignedBox3d& workspace_H)
{
    const Task& task = *loaded.task;
    const StartRegion& region = task.region;
    if (!region.automatic)
        return Eigen::AlignedBox3d(region.min, region.max);
    if (workspace_H.isEmpty())
        return Eigen::AlignedBox3d(region.min, region.min);
    const double grow = loaded.object->maxRadius();
    Vec3 lo = workspace_H.min() - Vec3::Constant(grow);
    Vec3 hi = workspace_H.max() + Vec3::Constant(grow);
    // Shift against the motion so that every via point stays inside the grown box.
    Vec3 dmin = Vec3::Zero(), dmax = Vec3::Zero();
    for (const Motion& m : task.waypoints) {
        dmin = dmin.cwiseMin(m.dp);
        dmax = dmax.cwiseMax(m.dp);
    }
    lo -= dmin;
    hi -= dmax;
    if (loaded.hand->planar()) {
        lo.z() = 0.0;
        hi.z() = 0.0;
    }
    // A motion longer than the box leaves no position: AlignedBox3d would call that empty, the
    // grid one position at lo (as sampleCount does for hi <= lo).
    return Eigen::AlignedBox3d(lo, hi.cwiseMax(lo));
}

double startPoseCount(const LoadedTask& loaded, const Eigen::AlignedBox3d& box_H)
{
    const Task& task = *loaded.task;
    if (task.problem == 1)
        return static_cast<double>(task.startPoses.size());
    const StartRegion& region = task.region;
    double count = 1.0;
    for (int a = 0; a < 3; ++a) {
        count *= sampleCountReal(box_H.min()[a], box_H.max()[a], region.step[a]);
        count *= sampleCountReal(region.rpyMin[a], region.rpyMax[a], region.rpyStep[a]);
    }
    return count;
}

std::vector<StartPoseResult> sampleStartPoses(const LoadedTask& loaded, const HandMaps* maps)
{
    const Task& task = *loaded.task;
    std::vector<StartPoseResult> poses;
    if (task.problem == 1) {
        poses.reserve(task.startPoses.size());
        for (const Pose& X : task.startPoses) {
            StartPoseResult r;
            r.index = static_cast<int>(poses.size());
            r.X_HO = X;
            r.position = X.translation();
            r.rpy = rpyFromRotation(X.linear());
            r.gridIndex = {r.index, 0, 0};
            poses.push_back(r);
        }
        return poses;
    }

    const StartRegion& region = task.region;
    const Eigen::AlignedBox3d box = startRegionBox(loaded, maps ? mapWorkspace(*maps) : Eigen::AlignedBox3d());
    const Vec3& lo = box.min();
    const Vec3& hi = box.max();
    std::array<int, 3> n{}, m{};
    std::size_t total = 1;
    for (int a = 0; a < 3; ++a) {
        n[a] = sampleCount(lo[a], hi[a], region.step[a]);
        m[a] = sampleCount(region.rpyMin[a], region.rpyMax[a], region.rpyStep[a]);
        total *= static_cast<std::size_t>(n[a]) * static_cast<std::size_t>(m[a]);
    }
    poses.reserve(total);
    const Mat3 R0 = rotationFromRpy(region.orientation);
    for (int ix = 0; ix < n[0]; ++ix)
        for (int iy = 0; iy < n[1]; ++iy)
            for (int iz = 0; iz < n[2]; ++iz)
                for (int ra = 0; ra < m[0]; ++ra)
                    for (int rb = 0; rb < m[1]; ++rb)
                        for (int rc = 0; rc < m[2]; ++rc) {
                            StartPoseResult r;
                            r.index = static_cast<int>(poses.size());
                            r.position = Vec3(lo.x() + ix * region.step.x(), lo.y() + iy * region.step.y(),
                                              lo.z() + iz * region.step.z());
                            if (n[0] == 1) r.position.x() = lo.x();
                            if (n[1] == 1) r.position.y() = lo.y();
                            if (n[2] == 1) r.position.z() = lo.z();
                            const Vec3 d(region.rpyMin.x() + ra * region.rpyStep.x(),
                                         region.rpyMin.y() + rb * region.rpyStep.y(),
                                         region.rpyMin.z() + rc * region.rpyStep.z());
                            r.X_HO = Pose::Identity();
                            r.X_HO.translation() = r.position;
                            r.X_HO.linear() = R0 * rotationFromRpy(d);
                            r.rpy = rpyFromRotation(r.X_HO.linear());
                            r.gridIndex = {ix, iy, iz};
                            r.orientationIndex = {ra, rb, rc};
                            poses.push_back(std::move(r));
                        }
    return poses;
}

} // namespace dexplan

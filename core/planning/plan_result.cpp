#include "core/planning/plan_result.h"

namespace dexplan {

const char* rejectionId(Rejection r)
{
    switch (r) {
    case Rejection::None: return "valid";
    case Rejection::PalmCollision: return "palm-collision";
    case Rejection::Unreachable: return "unreachable";
    case Rejection::InfeasibleNormal: return "infeasible-normal";
    case Rejection::FingerCollision: return "finger-collision";
    case Rejection::FingerFinger: return "finger-finger-collision";
    case Rejection::NotForceClosure: return "not-force-closure";
    case Rejection::ForceInfeasible: return "force-infeasible";
    case Rejection::TorqueLimit: return "torque-limit";
    case Rejection::Stopped: return "stopped";
    }
    return "unknown";
}

const char* poseSetId(PoseSet s)
{
    switch (s) {
    case PoseSet::X: return "X";
    case PoseSet::XReach: return "X_reach";
    case PoseSet::XFeas: return "X_feas";
    case PoseSet::XFinal: return "X_final";
    }
    return "X";
}

} // namespace dexplan

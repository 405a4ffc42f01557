#include "widgets/results/result_text.h"

#include <QLocale>

#include <cmath>
#include <numbers>

namespace dexplan::ui {

QString ResultText::rejection(Rejection r)
{
    switch (r) {
    case Rejection::None: return {};
    case Rejection::PalmCollision: return tr("palm collision");
    case Rejection::Unreachable: return tr("contact unreachable");
    case Rejection::InfeasibleNormal: return tr("normal outside the fingertip's usable angle");
    case Rejection::FingerCollision: return tr("finger collides with the object");
    case Rejection::FingerFinger: return tr("fingers collide with each other");
    case Rejection::NotForceClosure: return tr("not force closure");
    case Rejection::ForceInfeasible: return tr("no balancing contact forces");
    case Rejection::TorqueLimit: return tr("joint torque above its limit");
    case Rejection::Stopped: return tr("not evaluated (stopped)");
    }
    return tr("unknown");
}

QString ResultText::poseSet(PoseSet s)
{
    switch (s) {
    case PoseSet::X: return tr("X: sampled only");
    case PoseSet::XReach: return tr("X_reach: the fingers reach the object");
    case PoseSet::XFeas: return tr("X_feas: the fingers have feasible contacts");
    case PoseSet::XFinal: return tr("X_final: a valid grasp exists");
    }
    return tr("unknown");
}

QString ResultText::poseSetSymbol(PoseSet s)
{
    switch (s) {
    case PoseSet::X: return QStringLiteral("X");
    case PoseSet::XReach: return QStringLiteral("X_reach");
    case PoseSet::XFeas: return QStringLiteral("X_feas");
    case PoseSet::XFinal: return QStringLiteral("X_final");
    }
    return QStringLiteral("?");
}

QString ResultText::penaltyPart(int part)
{
    switch (part) {
    case 0: return tr("w_q·P_q (joint limits)");
    case 1: return tr("w_a·P_a (normal direction)");
    case 2: return tr("w_fc·P_fc (grasp quality)");
    case 3: return tr("w_τ·P_τ (joint torques)");
    default: return {};
    }
}

QString ResultText::metres(double v)
{
    return QLocale().toString(v, 'f', 4);
}

QString ResultText::degreesFromRad(double rad)
{
    return QLocale().toString(rad * 180.0 / std::numbers::pi, 'f', 1);
}

QString ResultText::penalty(double p)
{
    if (!std::isfinite(p))
        return QStringLiteral("—");
    return QLocale().toString(p, 'f', 4);
}

} // namespace dexplan::ui

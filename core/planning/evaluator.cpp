#include "core/planning/evaluator.h"

#include "core/grasp/contact_forces.h"
#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "core/model/task.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dexplan {

namespace {

// From a seed near the solution (the map's nearest sample, or the previous via point) IK
// converges in a handful of steps: over the sample problems 2 and 3 (2·10⁶ converged solves)
// none needed more than 16, most 2 or 3. A target not reached in 25 is taken as out of reach;
// solves that fail crawl along a limit or the workspace boundary, and most reach any cap.
const IkOptions kIkOptions{.tolerance = 1e-7, .maxIterations = 25};

double angleBetween(const Vec3& a, const Vec3& b)
{
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

double jointLimitPenalty(const Finger& finger, const Eigen::VectorXd& q, double lambda)
{
    double p = 0.0;
    for (int j = 0; j < finger.dofCount(); ++j) {
        const FingerDof& dof = finger.dofs[static_cast<std::size_t>(j)];
        p += std::exp(lambda * (dof.lower - q[j])) + std::exp(lambda * (q[j] - dof.upper));
    }
    return p;
}

/// Jacobian of the material point of the tip link at p_H: J = Jc − [p − c]× Jw.
/// d p / d q of the contact point p_H on the fingertip, into J (reusing its storage).
void contactJacobian(const FingertipState& tip, const Vec3& p_H, Eigen::MatrixXd& J)
{
    J = tip.Jc;
    J.noalias() -= skew(p_H - tip.center) * tip.Jw;
}

} // namespace

EvaluationSetup makeSetup(const LoadedTask& loaded, const HandMaps& maps)
{
    EvaluationSetup s;
    s.loaded = &loaded;
    s.maps = &maps;
    const Task& task = *loaded.task;
    const HandModel& hand = *loaded.hand;
    s.collision = HandCollisionModel::build(hand);
    int totalDofs = 0;
    for (std::size_t slot = 0; slot < loaded.fingers.size(); ++slot) {
        const int index = loaded.fingers[slot];
        const Finger& f = hand.fingers()[static_cast<std::size_t>(index)];
        s.fingers.push_back(&f);
        s.fingerMaps.push_back(&maps.fingers()[slot]);
        s.fingerIndices.push_back(index);
        s.effort.push_back(f.effort());
        totalDofs += f.dofCount();
    }
    const double rho = task.torqueScale.value_or(loaded.object->maxRadius());
    s.friction.mu = task.mu;
    s.friction.planar = hand.planar();
    s.friction.edges = s.friction.planar ? 2 : task.coneEdges;
    s.friction.torqueScale = rho;
    s.frictionForces = task.forceModel == ForceModel::Friction;
    s.theta = std::atan(task.mu);
    s.lambdaQ = task.lambdaQ;
    s.lambdaA = task.lambdaA;
    const double n = static_cast<double>(s.fingers.size());
    s.wq = totalDofs > 0 ? 1.0 / totalDofs : 0.0;
    s.wa = 1.0 / n;
    s.wtau = 1.0 / n;
    s.tolerance = task.collisionTolerance;
    s.forceExt = task.externalForce(loaded.object->mass());
    s.torqueExt = task.torqueExt;
    const double rotationScale = std::max(loaded.object->maxRadius(), 1e-6);
    s.via = interpolateMotion(task.waypoints, task.viaPoints, rotationScale);
    return s;
}

int palmCollisionVia(const EvaluationSetup& setup, const Pose& X_HO_start, std::string* detail)
{
    const fcl::CollisionGeometryd& object = *setup.loaded->object->collisionGeometry();
    for (int t = 0; t < setup.viaCount(); ++t) {
        if (auto link = setup.collision.palmVsObject(object, applyMotion(X_HO_start, setup.via[static_cast<std::size_t>(t)]))) {
            if (detail)
                *detail = "palm link " + *link;
            return t;
        }
    }
    return -1;
}

FingerTrack trackFinger(const EvaluationSetup& setup, int slot, const Pose& X_HO_start, const Vec3& p_O,
                        const Vec3& n_O, int lastVia)
{
    const Finger& finger = *setup.fingers[static_cast<std::size_t>(slot)];
    const FingerMap& map = *setup.fingerMaps[static_cast<std::size_t>(slot)];
    const fcl::CollisionGeometryd& object = *setup.loaded->object->collisionGeometry();
    const int nt = lastVia >= 0 ? std::min(lastVia + 1, setup.viaCount()) : setup.viaCount();
    FingerTrack track;
    Eigen::VectorXd seed;
    // Most tracks fail at the start (10⁵ and more in a search): the failure is recorded as what
    // failed and its figure, the text made only if it is reported.
    auto fail = [&](Rejection r, int t, TrackFailure what, double value = 0.0) {
        track.rejection = r;
        track.failedVia = t;
        track.failure = what;
        track.failedValue = value;
    };
    for (int t = 0; t < nt; ++t) {
        const Pose X_HO = applyMotion(X_HO_start, setup.via[static_cast<std::size_t>(t)]);
        const Vec3 p_H = X_HO * p_O;
        const Vec3 n_H = X_HO.linear() * n_O;
        const Vec3 c_H = p_H - finger.tipRadius * n_H;

        // Reach: the voxel map rules out what no configuration reaches; exact IK decides the rest.
        if (t == 0) {
            if (!map.reachable(c_H)) {
                fail(Rejection::Unreachable, t, TrackFailure::OutsideMap);
                return track;
            }
            const FeasibilitySample* nearest = map.nearest(c_H);
            if (!nearest) {
                fail(Rejection::Unreachable, t, TrackFailure::EmptyMap);
                return track;
            }
            seed = nearest->q;
        }
        if (t > 0 && !map.reachable(c_H)) {
            fail(Rejection::Unreachable, t, TrackFailure::LeavesMap);
            return track;
        }
        IkResult ik = solveFingertipIk(finger, c_H, seed, kIkOptions);
        ++track.ikSolves;
        if (!ik.converged && t > 0 && map.reachable(c_H)) {
            // The previous configuration may sit on the wrong side of a limit: retry from the map.
            if (const FeasibilitySample* nearest = map.nearest(c_H)) {
                ik = solveFingertipIk(finger, c_H, nearest->q, kIkOptions);
                ++track.ikSolves;
            }
        }
        if (!ik.converged) {
            fail(Rejection::Unreachable, t, TrackFailure::IkMissed, ik.error);
            return track;
        }
        seed = ik.q;
        std::vector<Pose> links;
        FingertipState tip = fingertip(finger, ik.q, &links);
        const double beta = angleBetween(tip.padNormal, n_H);
        const bool feasible = beta <= finger.contactAngle + setup.theta + 1e-12;
        const auto hit = setup.collision.fingerVsObject(setup.fingerIndices[static_cast<std::size_t>(slot)], links,
                                                        object, X_HO, tip.center, finger.tipRadius, setup.tolerance);
        if (t == 0) {
            track.reachableAtStart = !hit.has_value();
            track.feasibleAtStart = track.reachableAtStart && feasible;
        }
        if (!feasible) {
            fail(Rejection::InfeasibleNormal, t, TrackFailure::Normal, beta);
            return track;
        }
        if (hit) {
            fail(Rejection::FingerCollision, t, TrackFailure::Collision);
            track.failedLink = *hit;
            return track;
        }
        if (t == 0) {
            track.q.reserve(static_cast<std::size_t>(nt));
            track.tip.reserve(static_cast<std::size_t>(nt));
            track.links.reserve(static_cast<std::size_t>(nt));
            track.beta.reserve(static_cast<std::size_t>(nt));
            track.jointPenalty.reserve(static_cast<std::size_t>(nt));
            track.normalPenalty.reserve(static_cast<std::size_t>(nt));
        }
        track.jointPenalty.push_back(jointLimitPenalty(finger, ik.q, setup.lambdaQ));
        track.q.push_back(std::move(ik.q));
        track.tip.push_back(std::move(tip));
        track.links.push_back(std::move(links));
        track.beta.push_back(beta);
        track.normalPenalty.push_back(std::exp(setup.lambdaA * (beta - finger.contactAngle - setup.theta)));
    }
    return track;
}

std::string trackDetail(const EvaluationSetup& setup, int slot, const FingerTrack& track)
{
    const Finger& finger = *setup.fingers[static_cast<std::size_t>(slot)];
    switch (track.failure) {
    case TrackFailure::None:
        return {};
    case TrackFailure::OutsideMap:
        return finger.name + ": contact outside the workspace";
    case TrackFailure::EmptyMap:
        return finger.name + ": empty workspace map";
    case TrackFailure::LeavesMap:
        return finger.name + ": contact leaves the workspace";
    case TrackFailure::IkMissed:
        return fmt::format("{}: fingertip centre {:.3g} mm from the contact at the closest", finger.name,
                           track.failedValue * 1e3);
    case TrackFailure::Normal:
        return fmt::format("{}: normal {:.1f}° off the pad, more than γ + θ = {:.1f}°", finger.name,
                           track.failedValue * 180.0 / M_PI, (finger.contactAngle + setup.theta) * 180.0 / M_PI);
    case TrackFailure::Collision:
        return finger.name + ": link " + track.failedLink + " collides with the object";
    }
    return {};
}

std::vector<FingerTrack> trackCandidate(const EvaluationSetup& setup, const Pose& X_HO_start,
                                        const std::vector<GraspContact>& contacts, int palmVia)
{
    std::vector<FingerTrack> tracks(contacts.size());
    // Every finger's start (for the sets of Fig. 5), then each one only up to the earliest failure so far.
    int last = palmVia >= 0 ? palmVia : setup.viaCount() - 1;
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        tracks[i] = trackFinger(setup, static_cast<int>(i), X_HO_start, contacts[i].p_O, contacts[i].n_O, last);
        if (!tracks[i].ok())
            last = std::min(last, tracks[i].failedVia);
    }
    return tracks;
}

std::optional<std::string> fingersCollide(const EvaluationSetup& setup, const std::vector<const FingerTrack*>& tracks, int t)
{
    const auto via = static_cast<std::size_t>(t);
    for (std::size_t i = 0; i < tracks.size(); ++i)
        for (std::size_t j = i + 1; j < tracks.size(); ++j)
            if (auto hit = setup.collision.fingerVsFinger(setup.fingerIndices[i], tracks[i]->links[via],
                                                          setup.fingerIndices[j], tracks[j]->links[via]))
                return setup.fingers[i]->name + " and " + setup.fingers[j]->name + " collide (" + *hit + ")";
    return std::nullopt;
}

void evaluateCandidate(const EvaluationSetup& setup, const Pose& X_HO_start, int palmVia,
                       const std::string& palmDetail, const std::vector<const FingerTrack*>& tracks,
                       CandidateResult& c, bool record)
{
    const int nt = setup.viaCount();
    const std::size_t n = tracks.size();
    c.rejection = Rejection::None;
    c.rejectedAtVia = -1;
    c.detail.clear();
    c.parts = PenaltyParts{};
    c.penaltyWithoutFc = 0.0;
    c.via.clear();
    auto reject = [&](Rejection r, int t, std::string detail) {
        c.rejection = r;
        c.rejectedAtVia = t;
        c.detail = std::move(detail);
    };

    // The force problem and its solution keep their storage from candidate to candidate (on this
    // thread): a search evaluates 10⁵ and more.
    thread_local ForceProblem forces;
    thread_local ForceSolution sol;
    forces.friction = setup.friction;
    forces.forceExt = setup.forceExt;
    forces.torqueExt = setup.torqueExt;
    forces.p.resize(n);
    forces.n.resize(n);
    forces.J.resize(n);
    forces.tauMax.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        forces.tauMax[i] = setup.effort[i];

    for (int t = 0; t < nt; ++t) {
        if (t == palmVia) {
            reject(Rejection::PalmCollision, t, palmDetail);
            return;
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (tracks[i]->failedVia == t) {
                reject(tracks[i]->rejection, t, trackDetail(setup, static_cast<int>(i), *tracks[i]));
                return;
            }
        }
        const Pose X_HO = applyMotion(X_HO_start, setup.via[static_cast<std::size_t>(t)]);
        if (auto hit = fingersCollide(setup, tracks, t)) {
            reject(Rejection::FingerFinger, t, *hit);
            return;
        }
        if (t == 0 && c.qualityEpsilon <= 0.0) {
            reject(Rejection::NotForceClosure, t, "the grasp is not force closure");
            return;
        }

        // Contact forces balancing the external wrench, and the joint torques they need.
        for (std::size_t i = 0; i < n; ++i) {
            const GraspContact& gc = c.contacts[i];
            const Vec3 p_H = X_HO * gc.p_O;
            forces.p[i] = p_H - X_HO.translation();
            forces.n[i] = X_HO.linear() * gc.n_O;
            contactJacobian(tracks[i]->tip[static_cast<std::size_t>(t)], p_H, forces.J[i]);
        }
        if (setup.frictionForces)
            sol = solveFrictionForces(forces);
        else
            solveMinNormForces(forces, sol);
        if (!sol.solved) {
            reject(Rejection::ForceInfeasible, t, sol.failure.empty() ? "no contact forces balance the load" : sol.failure);
            return;
        }
        double torquePenalty = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (sol.ratio[i] > 1.0) {
                Eigen::Index j = 0;
                (sol.tau[i].cwiseAbs().cwiseQuotient(forces.tauMax[i])).maxCoeff(&j);
                const Finger& f = *setup.fingers[i];
                reject(Rejection::TorqueLimit, t,
                       fmt::format("{}: joint {} at {:.0f}% of its torque limit", f.name,
                                   f.dofs[static_cast<std::size_t>(j)].joint, sol.ratio[i] * 100.0));
                return;
            }
            torquePenalty += sol.ratio[i];
        }

        PenaltyParts parts;
        for (std::size_t i = 0; i < n; ++i) {
            parts.q += tracks[i]->jointPenalty[static_cast<std::size_t>(t)];
            parts.a += tracks[i]->normalPenalty[static_cast<std::size_t>(t)];
        }
        parts.q *= setup.wq;
        parts.a *= setup.wa;
        parts.tau = setup.wtau * torquePenalty;
        c.parts.q += parts.q;
        c.parts.a += parts.a;
        c.parts.tau += parts.tau;
        if (record) {
            ViaPointResult v;
            v.X_HO = X_HO;
            v.parts = parts;
            for (std::size_t i = 0; i < n; ++i) {
                FingerState fs;
                fs.q = tracks[i]->q[static_cast<std::size_t>(t)];
                fs.contact_H = X_HO * c.contacts[i].p_O;
                fs.force_H = sol.f[i];
                fs.tau = sol.tau[i];
                fs.beta = tracks[i]->beta[static_cast<std::size_t>(t)];
                v.fingers.push_back(std::move(fs));
            }
            c.via.push_back(std::move(v));
        }
    }
    c.penaltyWithoutFc = c.parts.q + c.parts.a + c.parts.tau;
}

void applyQualityPenalty(int viaCount, double maxQuality, CandidateResult& c)
{
    if (!c.valid() || maxQuality <= 0.0)
        return;
    const double perVia = (maxQuality - c.qualityEpsilon) / maxQuality;
    c.parts.fc = perVia * viaCount;
    for (ViaPointResult& v : c.via)
        v.parts.fc = perVia;
}

} // namespace dexplan

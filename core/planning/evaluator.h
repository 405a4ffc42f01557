#pragma once

// The evaluation of (start pose, grasp) candidates over the via points of a motion, shared by the
// fast planner and the reference evaluator so that both compute exactly the same numbers.

#include "core/collision/hand_collision.h"
#include "core/grasp/contact.h"
#include "core/kinematics/finger_kinematics.h"
#include "core/planning/plan_result.h"
#include "core/planning/planner.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace dexplan {

class FingerMap;
struct Finger;

/// Everything fixed for one run: the used fingers with their maps, the via-point motions,
/// friction, weights and the collision model.
struct EvaluationSetup {
    const LoadedTask* loaded = nullptr;
    const HandMaps* maps = nullptr;
    HandCollisionModel collision;
    std::vector<const Finger*> fingers;      ///< used fingers, task order
    std::vector<const FingerMap*> fingerMaps;
    std::vector<int> fingerIndices;          ///< into hand->fingers()
    std::vector<Eigen::VectorXd> effort;     ///< used fingers' DOF effort limits, task order
    std::vector<Motion> via;                 ///< relative motion at each via point
    FrictionModel friction;                  ///< μ, s, ρ, planar
    bool frictionForces = false;             ///< force model "friction" (else min-norm)
    double theta = 0.0;                      ///< friction cone half-angle atan μ
    double lambdaQ = 10.0, lambdaA = 10.0;
    double wq = 1.0, wa = 1.0, wtau = 1.0;   ///< weights of eq. (10), w_fc applied with max Q
    double tolerance = 1e-4;                 ///< collision tolerance, m
    Vec3 forceExt = Vec3::Zero(), torqueExt = Vec3::Zero();
    int viaCount() const { return static_cast<int>(via.size()); }
};

/// Builds the setup for a loaded task and its maps.
EvaluationSetup makeSetup(const LoadedTask& loaded, const HandMaps& maps);

/// Which per-finger check failed, for the readable detail (made only when it is reported).
enum class TrackFailure { None, OutsideMap, EmptyMap, LeavesMap, IkMissed, Normal, Collision };

/// One finger following one contact along the whole motion.
struct FingerTrack {
    Rejection rejection = Rejection::None; ///< first failing per-finger condition
    int failedVia = -1;                    ///< via point of the failure, -1 if none
    TrackFailure failure = TrackFailure::None;
    double failedValue = 0.0;              ///< IkMissed: the closest distance, m; Normal: β, rad
    std::string failedLink;                ///< Collision: the link
    bool reachableAtStart = false;         ///< IK succeeded and no finger–object collision at via 0
    bool feasibleAtStart = false;          ///< and the normal is feasible at via 0
    std::vector<Eigen::VectorXd> q;        ///< per via point up to the failure
    std::vector<FingertipState> tip;       ///< fingertip state per via point
    std::vector<std::vector<Pose>> links;  ///< link poses per via point
    std::vector<double> beta;              ///< angle pad normal–object normal, per via
    std::vector<double> jointPenalty;      ///< P_q of this finger, per via
    std::vector<double> normalPenalty;     ///< P_a of this finger, per via
    long long ikSolves = 0;
    bool ok() const { return rejection == Rejection::None; }
};

/// What failed in a track, as a readable line ("index: contact outside the workspace"); empty
/// for a track that did not fail.
std::string trackDetail(const EvaluationSetup& setup, int slot, const FingerTrack& track);

/// The first via point at which the palm collides with the object, -1 if never; link in detail.
int palmCollisionVia(const EvaluationSetup& setup, const Pose& X_HO_start, std::string* detail);

/// Follows a contact (p_O, n_O in O) with finger slot `slot` from X_HO_start over every via
/// point: reach (map pre-filter, then exact IK seeded from the map at via 0 and from the
/// previous via point after), normal feasibility, finger–object collision. Stops at the first
/// failure, except that the via-0 reach/feasibility flags are always filled. With lastVia >= 0
/// the track stops after that via point (a candidate already known to fail there needs no more).
FingerTrack trackFinger(const EvaluationSetup& setup, int slot, const Pose& X_HO_start, const Vec3& p_O,
                        const Vec3& n_O, int lastVia = -1);

/// The tracks of one candidate's contacts, each only as far as the candidate can still be valid:
/// after the earliest failure of any finger (or the palm at palmVia) nothing more is needed.
std::vector<FingerTrack> trackCandidate(const EvaluationSetup& setup, const Pose& X_HO_start,
                                        const std::vector<GraspContact>& contacts, int palmVia);

/// The first pair of fingers colliding at via point t, as a readable line, or nothing.
std::optional<std::string> fingersCollide(const EvaluationSetup& setup, const std::vector<const FingerTrack*>& tracks,
                                          int t);

/// Completes a candidate from its finger tracks: palm, per-finger failures, finger–finger
/// collision, force closure (Q_g given; at via point 0), forces and torques, in that order per
/// via point; fills rejection, via, detail, penaltyWithoutFc and the parts except fc. With
/// `record`, fills per-via details.
void evaluateCandidate(const EvaluationSetup& setup, const Pose& X_HO_start, int palmVia,
                       const std::string& palmDetail, const std::vector<const FingerTrack*>& tracks,
                       CandidateResult& candidate, bool record);

/// Sets the fc part of a valid candidate's penalty from the run's max Q (w_fc = 1 / max Q).
void applyQualityPenalty(int viaCount, double maxQuality, CandidateResult& candidate);

} // namespace dexplan

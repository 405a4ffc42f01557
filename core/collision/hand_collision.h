#pragma once

#include "core/geometry/pose.h"

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace dexplan {

class HandModel;

/// The FCL geometry of every hand link with collision shapes, ready for queries.
/// Immutable after build; queries are const and safe from many threads.
class HandCollisionModel {
public:
    /// Builds the geometry and disables finger–finger link pairs that already touch with every
    /// finger at the middle of its joint ranges (adjacent knuckles, as an SRDF would).
    static HandCollisionModel build(const HandModel& hand);

    HandCollisionModel();
    HandCollisionModel(HandCollisionModel&&) noexcept;
    HandCollisionModel& operator=(HandCollisionModel&&) noexcept;
    ~HandCollisionModel();

    /// The first palm link colliding with the object at X_HO, or nothing.
    std::optional<std::string> palmVsObject(const fcl::CollisionGeometry<double>& object, const Pose& X_HO) const;

    /// The first link of one finger colliding with the object, or nothing. X_HL are the finger's
    /// link poses (linkPoses). The tip link may touch the object within tipRadius·1.25 + tolerance
    /// of the fingertip centre (its own contact); the fingertip sphere itself must not sink deeper
    /// than tolerance.
    std::optional<std::string> fingerVsObject(int finger, std::span<const Pose> X_HL,
                                              const fcl::CollisionGeometry<double>& object, const Pose& X_HO,
                                              const Vec3& tipCenter_H, double tipRadius, double tolerance) const;

    /// The first pair of colliding links of two fingers ("a/b"), or nothing.
    std::optional<std::string> fingerVsFinger(int fingerA, std::span<const Pose> X_HL_a, int fingerB,
                                              std::span<const Pose> X_HL_b) const;

    /// Link pairs excluded from finger–finger checks because they touch at the reference pose.
    std::size_t disabledPairCount() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace dexplan

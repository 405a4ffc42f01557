#pragma once

// Reachability and feasibility maps of a hand's fingers (docs/maps.md).

#include "core/common/error.h"
#include "core/common/stop_condition.h"
#include "core/geometry/pose.h"

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace dexplan {

class HandModel;

/// How finely to map the workspace.
struct MapSettings {
    double voxelSize = 0.002;          ///< m, edge of a reachability voxel
    int samplesPerDof = 0;             ///< joint-space samples per DOF; 0: so that the fingertip moves < one voxel per step
    int maxSamples = 2'000'000;        ///< cap on joint-space samples per finger (the step grows to fit)
    bool operator==(const MapSettings&) const = default;
};

/// One joint-space sample of a finger.
struct FeasibilitySample {
    Eigen::VectorXd q;                 ///< joint angles of the finger's DOFs
    Vec3 center = Vec3::Zero();        ///< fingertip sphere centre in H
    Vec3 padNormal = Vec3::UnitX();    ///< pad normal in H
};

/// One finger's reachability voxels and feasibility samples (k-d tree). Immutable after build.
class FingerMap {
public:
    FingerMap();
    FingerMap(FingerMap&&) noexcept;
    FingerMap& operator=(FingerMap&&) noexcept;
    ~FingerMap();

    /// True if the fingertip centre may be at this point (its voxel, grown by the sampling
    /// error, is marked). A fast pre-filter: exact IK decides.
    bool reachable(const Vec3& center_H) const;

    /// The feasibility sample whose fingertip centre is nearest; nullptr if the map is empty.
    const FeasibilitySample* nearest(const Vec3& center_H) const;

    const std::string& finger() const;
    Eigen::AlignedBox3d bounds() const;            ///< of the marked voxels, in H
    std::size_t sampleCount() const;
    std::size_t voxelCount() const;                ///< marked voxels
    bool planar() const;                           ///< a 2-D grid in H's x–y plane
    double voxelSize() const;
    std::vector<Vec3> voxelCenters() const;        ///< centres of the marked voxels (for drawing)
    std::span<const FeasibilitySample> samples() const;

    struct Impl;

private:
    friend class MapAccess;
    std::unique_ptr<Impl> m;
};

/// The maps of a hand's used fingers.
class HandMaps {
public:
    std::span<const FingerMap> fingers() const { return m_fingers; }
    const MapSettings& settings() const { return m_settings; }
    const std::string& key() const { return m_key; }     ///< what the maps were built for (hash)
    bool fromCache() const { return m_fromCache; }

private:
    friend class MapAccess;
    std::vector<FingerMap> m_fingers;
    MapSettings m_settings;
    std::string m_key;
    bool m_fromCache = false;
};

/// Builds the maps of the given fingers (indices into hand.fingers()) in parallel (threads = 0:
/// all cores), with progress and stop; a stopped build returns an Error saying so.
Expected<HandMaps> buildHandMaps(const HandModel& hand, std::span<const int> fingers, const MapSettings& settings,
                                 int threads, const StopCondition& stop, const ProgressSink& progress);

/// Loads the maps from a cache folder when a valid entry exists for (hand, fingers, settings),
/// else builds and saves them. A stale, truncated or corrupt cache file is detected (magic,
/// version, key, sizes, checksum) and rebuilt; an unwritable cache gives a warning, never a failure.
Expected<HandMaps> loadOrBuildHandMaps(const HandModel& hand, std::span<const int> fingers, const MapSettings& settings,
                                       const std::filesystem::path& cacheDir, int threads, const StopCondition& stop,
                                       const ProgressSink& progress, std::vector<std::string>* warnings = nullptr);

/// The cache file name for (hand, fingers, settings).
std::string mapCacheKey(const HandModel& hand, std::span<const int> fingers, const MapSettings& settings);

} // namespace dexplan

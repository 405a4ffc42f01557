#pragma once

#include "core/common/error.h"
#include "core/geometry/pose.h"

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace dexplan {

/// One finger as a hand profile describes it (what URDF cannot say).
struct FingerProfile {
    std::string name;
    std::string tipLink;            ///< URDF link that carries the fingertip sphere
    Vec3 tipCenter_L = Vec3::Zero(); ///< fingertip sphere centre in the tip link frame, m
    double tipRadius = 0.0;         ///< m, > 0
    Vec3 padNormal_L = Vec3::UnitX(); ///< unit pad normal in the tip link frame (normalised on reading)
    double contactAngle = 0.0;      ///< usable contact angle γ around the pad normal, rad, in [0, π]
};

/// A hand profile: the small JSON file beside a URDF that names the fingers and the palm.
/// The format is documented in docs/hand-profile.md.
struct HandProfile {
    static constexpr std::string_view kFormat = "dexplan-hand-profile";
    static constexpr int kVersion = 1;

    std::string name;
    std::filesystem::path urdf;     ///< absolute (resolved against the profile's folder)
    bool planar = false;            ///< the hand works in H's x–y plane
    std::vector<std::string> palmLinks;
    std::vector<FingerProfile> fingers;
    std::vector<std::filesystem::path> packagePaths; ///< absolute; extra folders for package:// URIs
    std::map<std::string, double> baseJointValues; ///< joint name → reference value (rad or m) for joints off the fingers
    std::string description;        ///< free text, may be empty

    std::filesystem::path file;     ///< the profile file read, empty if parsed from text
    std::string text;               ///< the profile text as read
};

/// Reads a hand profile strictly: unknown or duplicate fields, wrong types, non-finite numbers and
/// missing fields are errors naming the file and the field path (e.g. `fingers[1].tip_radius`).
Expected<HandProfile> readHandProfile(const std::filesystem::path& file);

/// Parses profile text; relative paths resolve against baseDir; file names the source in errors.
Expected<HandProfile> parseHandProfile(std::string_view text, const std::filesystem::path& baseDir,
                                       const std::string& file);

} // namespace dexplan

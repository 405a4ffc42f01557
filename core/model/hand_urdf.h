#pragma once

// URDF reading for the hand model (used by hand_model.cpp; not part of the public API).

#include "core/common/error.h"

#include <urdf_model/model.h>

#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace dexplan::detail {

/// A parsed URDF with what the parser said and where each element is in the text.
struct UrdfDocument {
    std::shared_ptr<urdf::ModelInterface> model;
    std::vector<std::string> warnings;       ///< parser warnings (e.g. undefined materials)
    std::map<std::string, int> linkLines;    ///< link name → line of its <link> element
    std::map<std::string, int> jointLines;   ///< joint name → line of its <joint> element
    std::vector<std::string> linkOrder;      ///< link names in document order
};

/// Parses URDF text. Malformed XML names the line; parser errors (which urdfdom only logs)
/// become the error message; a link with two parents or a loop is refused.
Expected<UrdfDocument> parseUrdf(const std::string& text, const std::string& file);

/// "link 'name' (line N)" or "joint 'name' (line N)", for error places.
std::string linkPlace(const UrdfDocument& doc, const std::string& link);
std::string jointPlace(const UrdfDocument& doc, const std::string& joint);

/// Resolves a mesh URI of a URDF: relative to the URDF's folder, file://, or package://PKG/...
/// (searched upward from the URDF for a folder PKG holding package.xml, then in packagePaths, then
/// upward for any folder named PKG). Returns the path even if the file does not exist, or an
/// error naming the folders searched if the package cannot be found.
Expected<std::filesystem::path> resolveMeshUri(const std::string& uri, const std::filesystem::path& urdfDir,
                                               std::span<const std::filesystem::path> packagePaths);

} // namespace dexplan::detail

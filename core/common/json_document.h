#pragma once

// Reading JSON files for the readers in core (task files, result files); not part of the public
// API: it needs nlohmann/json, which only the core links.

#include "core/common/error.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace dexplan::detail {

/// How deep a file of one kind may nest, and how messages call it.
struct JsonFileKind {
    std::string name;          ///< "a task file"
    std::size_t neededDepth;   ///< the most objects and arrays open at once in a valid file
};

/// Parses text into a document whose objects keep the file's order. Refuses, naming the place (a
/// field path such as `motion.via_points`, or "line L, column C" for a syntax error) but not the
/// file, which the caller adds: a syntax error, a field given twice in one object, a number too
/// large for a double, and values nested more than 64 levels deep (each open value keeps its field
/// path: without a limit, 100,000 brackets would need gigabytes).
Expected<nlohmann::ordered_json> parseJsonDocument(const std::string& text, const JsonFileKind& kind);

} // namespace dexplan::detail

#pragma once

// The bodies of the fuzz targets, shared by the libFuzzer executables (fuzz/fuzz_*.cpp) and the
// regression test that replays the checked-in inputs (tests/reliability/tst_fuzz_regressions.cpp).

#include <string>
#include <string_view>

namespace dexplan::fuzz {

/// Reads the bytes as a task file (parseTask) and checks what the reader promises: an error with a
/// message, or a task whose canonical JSON reads back equal. Returns what was broken, empty if nothing.
std::string taskInput(std::string_view bytes);

/// Reads the bytes as a hand profile (parseHandProfile): an error with a message, or fingers with a
/// positive radius, a unit pad normal and a contact angle in [0, π].
std::string handProfileInput(std::string_view bytes);

/// Reads the bytes as a URDF (parseUrdf), then loads it as a hand through a fixed profile naming the
/// planar sample hand's links: an error with a message, or fingers whose limits are ordered, whose
/// efforts are positive and whose fingertip is finite at the middle of the joint ranges.
std::string urdfInput(std::string_view bytes);

/// Writes the bytes after the first to a file whose extension the first byte picks (.stl, .obj,
/// .ply, .dae) and loads it (loadMesh), then makes an object of it: an error with a message, or a mesh
/// with finite vertices and triangle indices in range.
std::string meshInput(std::string_view bytes);

/// Reads the bytes as a result file (parseResult): an error with a message, or a result whose JSON
/// reads back to the same JSON and whose CSV table and one-slice merge can be made.
std::string resultInput(std::string_view bytes);

/// The five bodies by name ("task", "hand_profile", "urdf", "mesh", "result"); nullptr if unknown.
using Body = std::string (*)(std::string_view);
Body bodyByName(std::string_view name);

} // namespace dexplan::fuzz

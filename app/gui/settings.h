#pragma once

// The keys of the desktop application's settings (QSettings, organisation and application "Dexplan").

namespace dexplan::app::settings {

inline constexpr const char* kGeometry = "window/geometry";
inline constexpr const char* kWindowState = "window/state";
inline constexpr const char* kRecentFiles = "files/recent";
inline constexpr const char* kLanguage = "ui/language";      ///< "" (system), "en" or "de"
inline constexpr const char* kThreads = "planner/threads";   ///< 0: all cores
inline constexpr const char* kShowShell = "view/pointShell";
inline constexpr const char* kShowCones = "view/frictionCones";
inline constexpr const char* kShowGhosts = "view/ghosts";
inline constexpr const char* kShowMarkers = "view/markers";

} // namespace dexplan::app::settings

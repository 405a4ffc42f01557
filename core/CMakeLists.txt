# dexplan_core: the planning library. Plain C++ (no Qt); it never prints.
# Each area lists its own sources in <area>/sources.cmake, appended to DEXPLAN_CORE_SOURCES.
set(DEXPLAN_CORE_SOURCES)
foreach(area common geometry model kinematics collision maps grasp planning)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}/sources.cmake)
endforeach()

add_library(dexplan_core SHARED ${DEXPLAN_CORE_SOURCES})
add_library(dexplan::core ALIAS dexplan_core)
dexplan_target(dexplan_core)
target_include_directories(dexplan_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(dexplan_core
    PUBLIC Eigen3::Eigen fcl fmt::fmt
    PRIVATE assimp::assimp urdfdom::urdfdom_model Qhull::qhullcpp Qhull::qhull_r
            nanoflann::nanoflann nlohmann_json::nlohmann_json PkgConfig::CLP)
find_package(Threads REQUIRED)
target_link_libraries(dexplan_core PUBLIC Threads::Threads)
target_compile_definitions(dexplan_core PUBLIC DEXPLAN_VERSION="${PROJECT_VERSION}")

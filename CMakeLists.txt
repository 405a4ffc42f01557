cmake_minimum_required(VERSION 3.25)
project(Dexplan VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "In-hand manipulation planning for multi-fingered robot hands")

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(DEXPLAN_BUILD_GUI "Build the Qt widgets library and the desktop application" ON)
option(DEXPLAN_BUILD_TESTS "Build the test suite" ON)
option(DEXPLAN_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(DEXPLAN_WERROR "Treat warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/warnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(assimp 5 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Qhull 8 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# GCC 12 has no std::format; fmt provides the same formatting.
find_package(fmt 9 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)

set(DEXPLAN_SAMPLES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/samples")
set(DEXPLAN_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")

add_subdirectory(core)

if(DEXPLAN_BUILD_GUI)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent
                 Test LinguistTools Svg Charts)
    find_package(Coin 4 REQUIRED CONFIG)
    set(CMAKE_AUTOMOC ON)
    set(CMAKE_AUTORCC ON)
    add_subdirectory(widgets)
endif()

add_subdirectory(app)

if(DEXPLAN_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

if(DEXPLAN_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

option(DEXPLAN_BUILD_FUZZERS "Build the libFuzzer targets (clang; see fuzz/clang-fuzz.cmake)" OFF)
if(DEXPLAN_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()

# libFuzzer targets for the readers of untrusted files (docs/reliability.md). Configure with
# fuzz/clang-fuzz.cmake as the toolchain so that the core is instrumented too.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DEXPLAN_BUILD_FUZZERS needs clang: configure with --toolchain fuzz/clang-fuzz.cmake")
endif()

add_library(dexplan_fuzz_targets STATIC fuzz_targets.cpp fuzz_targets.h)
dexplan_target(dexplan_fuzz_targets)
target_include_directories(dexplan_fuzz_targets PUBLIC ${CMAKE_SOURCE_DIR})
# hand_urdf.h exposes urdfdom's model types.
target_link_libraries(dexplan_fuzz_targets PUBLIC dexplan_core urdfdom::urdfdom_model)

foreach(body task handProfile urdf mesh result)
    string(REGEX REPLACE "([A-Z])" "_\\1" name "${body}")
    string(TOLOWER "${name}" name)
    add_executable(fuzz_${name} fuzz_main.cpp)
    dexplan_target(fuzz_${name})
    target_compile_definitions(fuzz_${name} PRIVATE DEXPLAN_FUZZ_BODY=${body}Input)
    target_link_libraries(fuzz_${name} PRIVATE dexplan_fuzz_targets)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# The test suite: QtTest executables run by ctest.
set(CMAKE_AUTOMOC ON)
if(NOT TARGET Qt6::Test)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
endif()

# dexplan_add_test(NAME SOURCES a.cpp ... [LIBS ...] [LABELS ...] [XVFB])
# Builds a QtTest executable and registers it with ctest. Widget tests get the offscreen
# platform; XVFB tests run under xvfb-run on the xcb platform (they need real GL).
function(dexplan_add_test name)
    cmake_parse_arguments(T "XVFB" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    dexplan_target(${name})
    target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS})
    target_compile_definitions(${name} PRIVATE
        DEXPLAN_SAMPLES_DIR="${DEXPLAN_SAMPLES_DIR}"
        DEXPLAN_SHARED_DATA_DIR="${DEXPLAN_SHARED_DATA_DIR}"
        DEXPLAN_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
    if(T_XVFB)
        add_test(NAME ${name} COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:${name}>)
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
    else()
        add_test(NAME ${name} COMMAND ${name})
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    endif()
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 300)
    endif()
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
endfunction()

add_subdirectory(core)
add_subdirectory(app)
if(DEXPLAN_BUILD_GUI)
    add_subdirectory(widgets)
endif()
add_subdirectory(reliability)

# The command-line tool (core only) and the desktop application.
add_executable(dexplan-cli
    cli/main.cpp
    cli/heatmap.cpp
    cli/heatmap.h
    cli/png_image.cpp
    cli/png_image.h)
dexplan_target(dexplan-cli)
target_include_directories(dexplan-cli PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(dexplan-cli PRIVATE dexplan_core)

if(DEXPLAN_BUILD_GUI)
    include(${CMAKE_CURRENT_SOURCE_DIR}/gui/sources.cmake)
endif()

# The desktop application `dexplan`: its window and dialogs in a library (shared with the tests),
# and main.cpp with the command line.
add_library(dexplan_gui STATIC
    ${CMAKE_CURRENT_LIST_DIR}/main_window.h
    ${CMAKE_CURRENT_LIST_DIR}/main_window.cpp
    ${CMAKE_CURRENT_LIST_DIR}/preferences_dialog.h
    ${CMAKE_CURRENT_LIST_DIR}/preferences_dialog.cpp
    ${CMAKE_CURRENT_LIST_DIR}/settings.h)
dexplan_target(dexplan_gui)
target_include_directories(dexplan_gui PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(dexplan_gui PUBLIC dexplan_widgets)
# Where the bundled samples are in the source tree (also looked for next to the executable).
target_compile_definitions(dexplan_gui PRIVATE DEXPLAN_SAMPLES_DIR="${DEXPLAN_SAMPLES_DIR}")

add_executable(dexplan
    ${CMAKE_CURRENT_LIST_DIR}/main.cpp
    ${CMAKE_SOURCE_DIR}/resources/dexplan.qrc)
dexplan_target(dexplan)
target_link_libraries(dexplan PRIVATE dexplan_gui)

# The German translation, embedded under :/i18n. The widgets' strings are translated here too.
get_target_property(_dexplan_widget_sources dexplan_widgets SOURCES)
qt_add_translations(dexplan
    TS_FILES ${CMAKE_SOURCE_DIR}/translations/dexplan_de.ts
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/main.cpp ${CMAKE_CURRENT_LIST_DIR}/main_window.cpp
            ${CMAKE_CURRENT_LIST_DIR}/preferences_dialog.cpp ${_dexplan_widget_sources}
    LUPDATE_OPTIONS -no-obsolete -locations none)

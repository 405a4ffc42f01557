# The desktop application `dexplan`.
add_executable(dexplan
    ${CMAKE_CURRENT_LIST_DIR}/main.cpp
    ${CMAKE_CURRENT_LIST_DIR}/main_window.h
    ${CMAKE_CURRENT_LIST_DIR}/main_window.cpp
    ${CMAKE_CURRENT_LIST_DIR}/preferences_dialog.h
    ${CMAKE_CURRENT_LIST_DIR}/preferences_dialog.cpp
    ${CMAKE_CURRENT_LIST_DIR}/settings.h
    ${CMAKE_SOURCE_DIR}/resources/dexplan.qrc)
dexplan_target(dexplan)
target_include_directories(dexplan PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(dexplan PRIVATE dexplan_widgets)
target_compile_definitions(dexplan PRIVATE DEXPLAN_SAMPLES_DIR="${DEXPLAN_SAMPLES_DIR}")

# The German translation, embedded under :/i18n. The widgets' strings are translated here too.
get_target_property(_dexplan_widget_sources dexplan_widgets SOURCES)
qt_add_translations(dexplan
    TS_FILES ${CMAKE_SOURCE_DIR}/translations/dexplan_de.ts
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/main.cpp ${CMAKE_CURRENT_LIST_DIR}/main_window.cpp
            ${CMAKE_CURRENT_LIST_DIR}/preferences_dialog.cpp ${_dexplan_widget_sources}
    LUPDATE_OPTIONS -no-obsolete -locations none)

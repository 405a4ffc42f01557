# Tests of the widgets library and the desktop application. Viewer and screenshot tests need
# real GL and run under Xvfb; the others run on the offscreen platform.
dexplan_add_test(tst_viewport SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/viewer/tst_viewport.cpp
                 LIBS dexplan_widgets LABELS widgets XVFB)
dexplan_add_test(tst_hand_scene SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/viewer/tst_hand_scene.cpp
                 LIBS dexplan_widgets LABELS widgets)
dexplan_add_test(tst_task_scene SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/viewer/tst_task_scene.cpp
                 LIBS dexplan_widgets LABELS widgets)
dexplan_add_test(tst_task_commands SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/editors/tst_task_commands.cpp
                 LIBS dexplan_widgets LABELS widgets)
dexplan_add_test(tst_editors SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/editors/tst_editors.cpp
                 LIBS dexplan_widgets LABELS widgets)
dexplan_add_test(tst_main_window SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/tst_main_window.cpp
                 LIBS dexplan_gui LABELS widgets XVFB)

include(${CMAKE_CURRENT_LIST_DIR}/results.cmake OPTIONAL)

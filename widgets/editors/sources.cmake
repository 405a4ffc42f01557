list(APPEND DEXPLAN_WIDGETS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/task_document.cpp
    ${CMAKE_CURRENT_LIST_DIR}/task_commands.cpp
    ${CMAKE_CURRENT_LIST_DIR}/number_delegate.cpp
    ${CMAKE_CURRENT_LIST_DIR}/waypoint_table_model.cpp
    ${CMAKE_CURRENT_LIST_DIR}/motion_editor.cpp
    ${CMAKE_CURRENT_LIST_DIR}/load_editor.cpp
    ${CMAKE_CURRENT_LIST_DIR}/task_panel.cpp)

list(APPEND DEXPLAN_WIDGETS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/coin_nodes.cpp
    ${CMAKE_CURRENT_LIST_DIR}/hand_scene.cpp
    ${CMAKE_CURRENT_LIST_DIR}/task_scene.cpp)

list(APPEND DEXPLAN_CORE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/object_mesh.cpp
    ${CMAKE_CURRENT_LIST_DIR}/point_shell.cpp
    ${CMAKE_CURRENT_LIST_DIR}/object_model.cpp
    ${CMAKE_CURRENT_LIST_DIR}/task.cpp
    ${CMAKE_CURRENT_LIST_DIR}/task_io.cpp)

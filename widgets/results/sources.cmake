# Result models and the results panel.
list(APPEND DEXPLAN_WIDGETS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/result_roles.h
    ${CMAKE_CURRENT_LIST_DIR}/result_text.h
    ${CMAKE_CURRENT_LIST_DIR}/result_text.cpp
    ${CMAKE_CURRENT_LIST_DIR}/start_pose_table_model.h
    ${CMAKE_CURRENT_LIST_DIR}/start_pose_table_model.cpp
    ${CMAKE_CURRENT_LIST_DIR}/candidate_table_model.h
    ${CMAKE_CURRENT_LIST_DIR}/candidate_table_model.cpp
    ${CMAKE_CURRENT_LIST_DIR}/via_point_table_model.h
    ${CMAKE_CURRENT_LIST_DIR}/via_point_table_model.cpp
    ${CMAKE_CURRENT_LIST_DIR}/results_panel.h
    ${CMAKE_CURRENT_LIST_DIR}/results_panel.cpp)

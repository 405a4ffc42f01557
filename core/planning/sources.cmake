list(APPEND DEXPLAN_CORE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/evaluator.cpp
    ${CMAKE_CURRENT_LIST_DIR}/plan_result.cpp
    ${CMAKE_CURRENT_LIST_DIR}/planner.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ranking.cpp
    ${CMAKE_CURRENT_LIST_DIR}/reference_planner.cpp
    ${CMAKE_CURRENT_LIST_DIR}/result_io.cpp
    ${CMAKE_CURRENT_LIST_DIR}/start_poses.cpp)

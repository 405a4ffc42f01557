# Planning on worker threads.
list(APPEND DEXPLAN_WIDGETS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/planning_job.h
    ${CMAKE_CURRENT_LIST_DIR}/planning_job.cpp)

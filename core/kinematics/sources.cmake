list(APPEND DEXPLAN_CORE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/finger_kinematics.cpp)

list(APPEND DEXPLAN_CORE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/hand_profile.cpp
    ${CMAKE_CURRENT_LIST_DIR}/hand_urdf.cpp
    ${CMAKE_CURRENT_LIST_DIR}/hand_model.cpp)

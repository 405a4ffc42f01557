list(APPEND DEXPLAN_CORE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/mesh_loader.cpp)
# Hand model and profile; object model and task file (each keeps its own list).
include(${CMAKE_CURRENT_LIST_DIR}/hand_sources.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/object_sources.cmake)

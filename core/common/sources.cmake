list(APPEND DEXPLAN_CORE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/error.cpp
    ${CMAKE_CURRENT_LIST_DIR}/json_document.cpp
    ${CMAKE_CURRENT_LIST_DIR}/json_writer.cpp
    ${CMAKE_CURRENT_LIST_DIR}/stop_condition.cpp
    ${CMAKE_CURRENT_LIST_DIR}/utf8.cpp)

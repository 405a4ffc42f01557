list(APPEND DEXPLAN_CORE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/contact.cpp
    ${CMAKE_CURRENT_LIST_DIR}/contact_forces.cpp
    ${CMAKE_CURRENT_LIST_DIR}/grasp_quality.cpp
    ${CMAKE_CURRENT_LIST_DIR}/wrench_hull.cpp)
# Qhull 2020.2's C++ headers use template-id constructors, which C++20 removed: the one file that
# includes them is compiled as C++17 (its interface is plain C types). The last -std wins.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/wrench_hull.cpp
    PROPERTIES COMPILE_OPTIONS "-std=c++17")

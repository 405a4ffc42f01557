# Tests of core/grasp.
dexplan_add_test(tst_friction_cone SOURCES ${CMAKE_CURRENT_LIST_DIR}/grasp/tst_friction_cone.cpp LIBS dexplan_core LABELS core)
dexplan_add_test(tst_grasp_quality SOURCES ${CMAKE_CURRENT_LIST_DIR}/grasp/tst_grasp_quality.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/grasp/brute_force_hull.h LIBS dexplan_core LABELS core)
dexplan_add_test(tst_wrench_hull SOURCES ${CMAKE_CURRENT_LIST_DIR}/grasp/tst_wrench_hull.cpp LIBS dexplan_core LABELS core)
dexplan_add_test(tst_contact_forces SOURCES ${CMAKE_CURRENT_LIST_DIR}/grasp/tst_contact_forces.cpp LIBS dexplan_core LABELS core)

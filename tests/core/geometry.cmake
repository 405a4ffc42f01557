# Tests of core/geometry.
dexplan_add_test(tst_pose SOURCES ${CMAKE_CURRENT_LIST_DIR}/geometry/tst_pose.cpp LIBS dexplan_core LABELS core)

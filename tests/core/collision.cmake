# Tests of core/collision.
dexplan_add_test(tst_hand_collision SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/tst_hand_collision.cpp LIBS dexplan_core fcl LABELS core)

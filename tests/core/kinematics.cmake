# Tests of core/kinematics.
dexplan_add_test(tst_finger_kinematics SOURCES ${CMAKE_CURRENT_LIST_DIR}/kinematics/tst_finger_kinematics.cpp LIBS dexplan_core LABELS core)

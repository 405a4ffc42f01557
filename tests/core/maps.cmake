# Tests of core/maps.
dexplan_add_test(tst_workspace_map SOURCES ${CMAKE_CURRENT_LIST_DIR}/maps/tst_workspace_map.cpp LIBS dexplan_core LABELS core)

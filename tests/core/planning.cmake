# Tests of core/planning.
dexplan_add_test(tst_planner SOURCES ${CMAKE_CURRENT_LIST_DIR}/planning/tst_planner.cpp LIBS dexplan_core nlohmann_json::nlohmann_json LABELS core
                 TIMEOUT 600)

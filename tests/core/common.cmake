# Tests of core/common.
dexplan_add_test(tst_json_writer SOURCES ${CMAKE_CURRENT_LIST_DIR}/common/tst_json_writer.cpp LIBS dexplan_core nlohmann_json::nlohmann_json LABELS core)
dexplan_add_test(tst_utf8 SOURCES ${CMAKE_CURRENT_LIST_DIR}/common/tst_utf8.cpp LIBS dexplan_core LABELS core)

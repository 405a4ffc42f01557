# Tests of the command-line tool, run as a user runs it.
dexplan_add_test(tst_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_cli.cpp LIBS dexplan_core LABELS app TIMEOUT 600)
target_compile_definitions(tst_cli PRIVATE DEXPLAN_CLI="$<TARGET_FILE:dexplan-cli>")
add_dependencies(tst_cli dexplan-cli)

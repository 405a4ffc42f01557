# Reliability tests (docs/reliability.md): fuzz regressions, hostile inputs through the CLI,
# searches too large to run, cancellation, map cache faults and determinism.
set(DEXPLAN_FUZZ_DIR ${CMAKE_SOURCE_DIR}/fuzz)

dexplan_add_test(tst_fuzz_regressions
                 SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_fuzz_regressions.cpp ${DEXPLAN_FUZZ_DIR}/fuzz_targets.cpp
                 LIBS dexplan_core urdfdom::urdfdom_model LABELS reliability)
target_include_directories(tst_fuzz_regressions PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(tst_fuzz_regressions PRIVATE DEXPLAN_FUZZ_DIR="${DEXPLAN_FUZZ_DIR}")

dexplan_add_test(tst_bad_inputs SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_bad_inputs.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli_runner.h
                 LIBS dexplan_core LABELS reliability TIMEOUT 600)
target_include_directories(tst_bad_inputs PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(tst_bad_inputs PRIVATE DEXPLAN_CLI="$<TARGET_FILE:dexplan-cli>")
add_dependencies(tst_bad_inputs dexplan-cli)

dexplan_add_test(tst_faults SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_faults.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli_runner.h
                 LIBS dexplan_core LABELS reliability threads TIMEOUT 600)
target_include_directories(tst_faults PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(tst_faults PRIVATE DEXPLAN_CLI="$<TARGET_FILE:dexplan-cli>")
add_dependencies(tst_faults dexplan-cli)

dexplan_add_test(tst_huge_searches SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_huge_searches.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli_runner.h
                 LIBS dexplan_core LABELS reliability TIMEOUT 600)
target_include_directories(tst_huge_searches PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(tst_huge_searches PRIVATE DEXPLAN_CLI="$<TARGET_FILE:dexplan-cli>")
add_dependencies(tst_huge_searches dexplan-cli)

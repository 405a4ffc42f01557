# Tests of the object model and the task file.
set(DEXPLAN_OBJECT_TESTS ${CMAKE_CURRENT_LIST_DIR}/model_object)
dexplan_add_test(tst_point_shell SOURCES ${DEXPLAN_OBJECT_TESTS}/tst_point_shell.cpp LIBS dexplan_core LABELS core)
dexplan_add_test(tst_object_model SOURCES ${DEXPLAN_OBJECT_TESTS}/tst_object_model.cpp LIBS dexplan_core LABELS core)
dexplan_add_test(tst_real_objects SOURCES ${DEXPLAN_OBJECT_TESTS}/tst_real_objects.cpp LIBS dexplan_core LABELS core)
dexplan_add_test(tst_task_io SOURCES ${DEXPLAN_OBJECT_TESTS}/tst_task_io.cpp LIBS dexplan_core LABELS core)
dexplan_add_test(tst_task_errors SOURCES ${DEXPLAN_OBJECT_TESTS}/tst_task_errors.cpp LIBS dexplan_core LABELS core)

# The sample tasks and the test corpus's valid files against docs/task.schema.json, where Python's
# jsonschema is installed (skipped otherwise).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
    add_test(NAME tst_task_schema
             COMMAND ${Python3_EXECUTABLE} ${DEXPLAN_OBJECT_TESTS}/check_task_schema.py
                     ${CMAKE_SOURCE_DIR}/docs/task.schema.json
                     ${CMAKE_SOURCE_DIR}/samples/tasks ${CMAKE_SOURCE_DIR}/tests/data/tasks)
    set_tests_properties(tst_task_schema PROPERTIES SKIP_RETURN_CODE 77 LABELS core TIMEOUT 120)
endif()

# Tests of widgets/jobs, widgets/results and widgets/plots.
set(_results_tests ${CMAKE_CURRENT_LIST_DIR}/results)
dexplan_add_test(tst_result_models SOURCES ${_results_tests}/tst_result_models.cpp ${_results_tests}/sample_result.h
    LIBS dexplan_widgets LABELS widgets)
dexplan_add_test(tst_heat_map_widget SOURCES ${_results_tests}/tst_heat_map_widget.cpp ${_results_tests}/sample_result.h
    LIBS dexplan_widgets LABELS widgets)
dexplan_add_test(tst_penalty_chart_widget SOURCES ${_results_tests}/tst_penalty_chart_widget.cpp ${_results_tests}/sample_result.h
    LIBS dexplan_widgets LABELS widgets)
dexplan_add_test(tst_planning_job SOURCES ${_results_tests}/tst_planning_job.cpp
    LIBS dexplan_widgets LABELS widgets TIMEOUT 600)
dexplan_add_test(tst_results_panel SOURCES ${_results_tests}/tst_results_panel.cpp ${_results_tests}/sample_result.h
    LIBS dexplan_widgets LABELS widgets)

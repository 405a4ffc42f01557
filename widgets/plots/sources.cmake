# Plots of a plan result: the start-pose heat map and the penalty chart.
list(APPEND DEXPLAN_WIDGETS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/plot_ticks.h
    ${CMAKE_CURRENT_LIST_DIR}/plot_ticks.cpp
    ${CMAKE_CURRENT_LIST_DIR}/heat_map_widget.h
    ${CMAKE_CURRENT_LIST_DIR}/heat_map_widget.cpp
    ${CMAKE_CURRENT_LIST_DIR}/penalty_chart_widget.h
    ${CMAKE_CURRENT_LIST_DIR}/penalty_chart_widget.cpp)

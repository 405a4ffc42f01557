# dexplan_widgets: everything Qt Widgets and Coin3D. Each folder lists its sources in
# <folder>/sources.cmake, appended to DEXPLAN_WIDGETS_SOURCES.
set(DEXPLAN_WIDGETS_SOURCES)
foreach(folder viewer scene editors)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${folder}/sources.cmake)
endforeach()
foreach(folder results plots jobs)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${folder}/sources.cmake OPTIONAL)
endforeach()

add_library(dexplan_widgets STATIC ${DEXPLAN_WIDGETS_SOURCES})
add_library(dexplan::widgets ALIAS dexplan_widgets)
dexplan_target(dexplan_widgets)
target_include_directories(dexplan_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(dexplan_widgets
    PUBLIC dexplan_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Charts
           Qt6::Svg Coin::Coin)

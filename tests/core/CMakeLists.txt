# Core tests, one file of registrations per area.
foreach(area common geometry model_hand model_object kinematics collision maps grasp planning)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
endforeach()

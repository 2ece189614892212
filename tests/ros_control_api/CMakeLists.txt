# The controller_manager stand-in (tests only; used where ros_control is not
# found): controller_manager_msgs generated from msg/ and srv/ with Debian's
# gencpp and genpy, the ControllerManager class (include/, src/) and the
# spawner script, staged as the packages controller_manager_msgs and
# controller_manager on the tests' ROS_PACKAGE_PATH. A driver's node (the
# tests' sim_driver) owns a ControllerManager as a real driver does, and
# the launch files' spawner loads controllers into it.
include(${PROJECT_SOURCE_DIR}/tests/ros_messages.cmake)
find_package(roscpp REQUIRED)
find_package(pluginlib REQUIRED)
set(_stage ${FDCC_ROS_STAGE})
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(GLOB _msgs ${CMAKE_CURRENT_SOURCE_DIR}/msg/*.msg)
file(GLOB _srvs ${CMAKE_CURRENT_SOURCE_DIR}/srv/*.srv)
fdcc_ros_messages(PKG controller_manager_msgs OUT ${_gen} MSGS ${_msgs} SRVS ${_srvs} DEPENDS ${_msgs}
  PATHS controller_manager_msgs:${CMAKE_CURRENT_SOURCE_DIR}/msg)
set(FDCC_ROS_TEST_PYTHONPATH ${_gen}/python PARENT_SCOPE)

add_library(controller_manager_stand_in STATIC src/controller_manager.cpp)
add_dependencies(controller_manager_stand_in controller_manager_msgs_generated)
set_target_properties(controller_manager_stand_in PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(controller_manager_stand_in PUBLIC include ${_gen}/include ${roscpp_INCLUDE_DIRS}
  ${pluginlib_INCLUDE_DIRS})
target_link_libraries(controller_manager_stand_in PUBLIC ${roscpp_LIBRARIES} ${pluginlib_LIBRARIES})
target_compile_options(controller_manager_stand_in PRIVATE -Wall -Wextra -Werror)

foreach(_p controller_manager controller_manager_msgs)
  configure_file(${_p}.package.xml ${_stage}/${_p}/package.xml COPYONLY)
endforeach()
file(MAKE_DIRECTORY ${_stage}/controller_manager/scripts)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/scripts/spawner ${_stage}/controller_manager/scripts/spawner SYMBOLIC)

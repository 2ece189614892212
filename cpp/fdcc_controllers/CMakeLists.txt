# fdcc_controllers: the ROS 1 plugins over libfdcc.
#
# Built two ways:
#  * as part of the fdcc tree (the top-level CMakeLists.txt adds this
#    directory; libfdcc comes from cargo there). Against a real ros_control
#    when find_package finds one, else against tests/ros_control_api/.
#  * as a catkin package in a Noetic workspace (catkin_make / catkin build);
#    libfdcc from an installed fdcc (find_package) or, failing that, built
#    from this repository's sources. Without ros_control
#    (controller_interface, hardware_interface) the controllers are left
#    out and the nodelet, the target handle and sim_robot are built.
cmake_minimum_required(VERSION 3.16)
project(fdcc_controllers VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(_ros_components roscpp nodelet pluginlib tf2_ros dynamic_reconfigure diagnostic_updater geometry_msgs sensor_msgs std_msgs
    std_srvs trajectory_msgs interactive_markers visualization_msgs)

set(FDCC_ROS_CONTROLLERS ON)
if(CATKIN_TOPLEVEL)
  # Inside a catkin workspace.
  find_package(controller_interface QUIET)
  find_package(hardware_interface QUIET)
  set(_ros_control controller_interface hardware_interface)
  if(NOT (controller_interface_FOUND AND hardware_interface_FOUND))
    message(STATUS "fdcc_controllers: ros_control (controller_interface, hardware_interface) not found: the "
                   "ros_control controllers are left out; building the nodelet, the target handle and sim_robot")
    set(_ros_control)
    set(FDCC_ROS_CONTROLLERS OFF)
  endif()
  # follow_joint_trajectory needs actionlib and control_msgs (Noetic has
  # both); without them it is left out.
  find_package(actionlib QUIET)
  find_package(control_msgs QUIET)
  set(_ros_action)
  set(FDCC_TRAJECTORY_ACTION OFF)
  if(actionlib_FOUND AND control_msgs_FOUND)
    set(_ros_action actionlib control_msgs)
    set(FDCC_TRAJECTORY_ACTION ON)
  else()
    message(STATUS "fdcc_controllers: actionlib and control_msgs not both found: follow_joint_trajectory is left out")
  endif()
  find_package(catkin REQUIRED COMPONENTS ${_ros_components} ${_ros_control} ${_ros_action})
  catkin_package(CATKIN_DEPENDS ${_ros_components} ${_ros_control} ${_ros_action})
  set(FDCC_ROS_INCLUDE_DIRS ${catkin_INCLUDE_DIRS})
  set(FDCC_ROS_LIBRARIES ${catkin_LIBRARIES})
else()
  foreach(_c ${_ros_components})
    find_package(${_c} REQUIRED)
    list(APPEND FDCC_ROS_INCLUDE_DIRS ${${_c}_INCLUDE_DIRS})
    list(APPEND FDCC_ROS_LIBRARIES ${${_c}_LIBRARIES})
  endforeach()
  find_package(controller_interface QUIET)
  find_package(hardware_interface QUIET)
  if(controller_interface_FOUND AND hardware_interface_FOUND)
    message(STATUS "fdcc_controllers: building against ros_control in ${controller_interface_DIR}")
    set(FDCC_ROS_CONTROL_API "" CACHE INTERNAL "")
    list(APPEND FDCC_ROS_INCLUDE_DIRS ${controller_interface_INCLUDE_DIRS} ${hardware_interface_INCLUDE_DIRS})
  else()
    set(FDCC_ROS_CONTROL_API "${CMAKE_CURRENT_SOURCE_DIR}/../../tests/ros_control_api/include" CACHE INTERNAL "")
    message(STATUS "fdcc_controllers: no ros_control found; building against the stand-in ${FDCC_ROS_CONTROL_API}")
    list(APPEND FDCC_ROS_INCLUDE_DIRS ${FDCC_ROS_CONTROL_API})
  endif()
  # follow_joint_trajectory: actionlib (Debian has it) and control_msgs
  # (Debian has not: where ros_control is the stand-in, so is control_msgs,
  # generated from its published definitions).
  find_package(actionlib QUIET)
  find_package(control_msgs QUIET)
  set(FDCC_TRAJECTORY_ACTION OFF)
  if(actionlib_FOUND AND control_msgs_FOUND)
    set(FDCC_TRAJECTORY_ACTION ON)
    list(APPEND FDCC_ROS_INCLUDE_DIRS ${control_msgs_INCLUDE_DIRS})
  elseif(actionlib_FOUND AND FDCC_ROS_CONTROL_API)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../tests/control_msgs_api control_msgs_api)
    set(FDCC_TRAJECTORY_ACTION ON)
    set(_fdcc_action_messages control_msgs_generated)
    list(APPEND FDCC_ROS_INCLUDE_DIRS ${FDCC_CONTROL_MSGS_INCLUDE})
  else()
    message(STATUS "fdcc_controllers: actionlib and control_msgs not found: follow_joint_trajectory is left out")
  endif()
  if(FDCC_TRAJECTORY_ACTION)
    list(APPEND FDCC_ROS_INCLUDE_DIRS ${actionlib_INCLUDE_DIRS})
    list(APPEND FDCC_ROS_LIBRARIES ${actionlib_LIBRARIES})
  endif()
endif()
list(REMOVE_DUPLICATES FDCC_ROS_INCLUDE_DIRS)

if(NOT TARGET fdcc::fdcc_static)
  find_package(fdcc CONFIG QUIET)
  if(fdcc_FOUND)
    message(STATUS "fdcc_controllers: libfdcc from the installed fdcc ${fdcc_VERSION} in ${fdcc_DIR}")
    # The ABI only grows: an older installed fdcc lacks what the bridge calls.
    get_target_property(_fdcc_include fdcc::fdcc_static INTERFACE_INCLUDE_DIRECTORIES)
    set(_fdcc_resynced)
    foreach(_dir ${_fdcc_include})
      if(EXISTS "${_dir}/fdcc/fdcc.h")
        file(STRINGS "${_dir}/fdcc/fdcc.h" _fdcc_resynced REGEX "fdcc_controller_resynced")
      endif()
    endforeach()
    if(NOT _fdcc_resynced)
      message(FATAL_ERROR "fdcc_controllers: the installed fdcc in ${fdcc_DIR} is older than this package (its fdcc.h "
                          "has no fdcc_controller_resynced): install this repository's fdcc, or remove the old one "
                          "to build libfdcc from these sources")
    endif()
  else()
    # Build libfdcc from this repository (needs cargo).
    set(FDCC_BUILD_TESTS OFF CACHE BOOL "" FORCE)
    set(FDCC_BUILD_ROS OFF CACHE BOOL "" FORCE)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. fdcc EXCLUDE_FROM_ALL)
  endif()
endif()
# The framework-neutral core under these adapters (in the fdcc tree, the
# top-level CMakeLists.txt has added it already).
if(NOT TARGET fdcc_bridge)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../fdcc_bridge fdcc_bridge)
endif()

# Where pluginlib finds a package's libraries: <package dir>/lib. In the fdcc
# tree the package is staged in the build directory (see FDCC_ROS_STAGE).
# Executables: where roslaunch looks for a package's programs.
if(FDCC_ROS_STAGE)
  set(_lib_dir ${FDCC_ROS_STAGE}/fdcc_controllers/lib)
  set(_bin_dir ${FDCC_ROS_STAGE}/fdcc_controllers/bin)
elseif(CATKIN_TOPLEVEL)
  set(_lib_dir ${CATKIN_DEVEL_PREFIX}/lib)
  set(_bin_dir ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
else()
  set(_lib_dir ${CMAKE_CURRENT_BINARY_DIR}/lib)
  set(_bin_dir ${CMAKE_CURRENT_BINARY_DIR}/bin)
endif()

set(_core_sources src/config.cpp src/compliance_core.cpp src/compliance_io.cpp src/reconfigure_group.cpp
  src/tool_service.cpp)
if(FDCC_TRAJECTORY_ACTION)
  list(APPEND _core_sources src/trajectory_action.cpp)
endif()
add_library(fdcc_ros_core STATIC ${_core_sources})
if(_fdcc_action_messages)
  add_dependencies(fdcc_ros_core ${_fdcc_action_messages})
endif()
target_compile_definitions(fdcc_ros_core PUBLIC FDCC_TRAJECTORY_ACTION=$<BOOL:${FDCC_TRAJECTORY_ACTION}>)
set(FDCC_ROS_TRAJECTORY_ACTION ${FDCC_TRAJECTORY_ACTION} CACHE INTERNAL "follow_joint_trajectory is built")
set_target_properties(fdcc_ros_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(fdcc_ros_core PUBLIC include ${FDCC_ROS_INCLUDE_DIRS})
target_link_libraries(fdcc_ros_core PUBLIC fdcc_bridge fdcc::fdcc_static ${FDCC_ROS_LIBRARIES})
target_compile_options(fdcc_ros_core PRIVATE -Wall -Wextra -Werror)

set(_plugins fdcc_compliance_nodelet)
if(FDCC_ROS_CONTROLLERS)
  list(APPEND _plugins fdcc_controllers)
endif()
foreach(_lib ${_plugins})
  if(_lib STREQUAL fdcc_controllers)
    add_library(${_lib} SHARED src/controllers.cpp)
  else()
    add_library(${_lib} SHARED src/compliance_nodelet.cpp)
  endif()
  target_link_libraries(${_lib} PRIVATE fdcc_ros_core)
  # Keep the Rust library's symbols inside the plugin.
  target_link_options(${_lib} PRIVATE -Wl,--exclude-libs,ALL)
endforeach()
# The RViz target handle and the simulated robot of the demo need no engine.
add_library(fdcc_target_handle SHARED src/target_handle.cpp)
add_executable(sim_robot src/sim_robot_node.cpp)
foreach(_t fdcc_target_handle sim_robot)
  target_include_directories(${_t} PRIVATE ${FDCC_ROS_INCLUDE_DIRS})
  target_link_libraries(${_t} PRIVATE ${FDCC_ROS_LIBRARIES})
endforeach()
foreach(_t ${_plugins} fdcc_target_handle sim_robot)
  target_compile_options(${_t} PRIVATE -Wall -Wextra -Werror)
  set_target_properties(${_t} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_lib_dir} RUNTIME_OUTPUT_DIRECTORY ${_bin_dir})
endforeach()

if(FDCC_ROS_STAGE)
  set(_stage ${FDCC_ROS_STAGE}/fdcc_controllers)
  foreach(_f package.xml controller_plugins.xml nodelet_plugins.xml)
    configure_file(${_f} ${_stage}/${_f} COPYONLY)
  endforeach()
  foreach(_d config launch rviz urdf)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${_d} ${_stage}/${_d} SYMBOLIC)
  endforeach()
endif()

if(CATKIN_TOPLEVEL)
  install(TARGETS ${_plugins} fdcc_target_handle
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(TARGETS sim_robot RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(FILES controller_plugins.xml nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  install(DIRECTORY config launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  # urdf/ is a link to the repository's robots/: install the demo's robot itself.
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/../../robots/ur10.urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/urdf)
endif()

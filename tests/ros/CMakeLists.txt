# ROS integration tests (rostest, real roscore): the controller plugins loaded
# through pluginlib by a host doing what controller_manager does, and the
# nodelet in a real nodelet manager, both driving simulated robots.
set(_stage ${FDCC_ROS_STAGE})
if(FDCC_ROS_CONTROL_API)
  # The stand-in registered as packages, so that pluginlib finds the
  # controller_interface base class package.
  foreach(_p controller_interface hardware_interface)
    configure_file(${PROJECT_SOURCE_DIR}/tests/ros_control_api/${_p}.package.xml ${_stage}/${_p}/package.xml COPYONLY)
  endforeach()
endif()
configure_file(package.xml ${_stage}/fdcc_ros_tests/package.xml COPYONLY)

find_package(rostest REQUIRED)
set(_bin ${_stage}/fdcc_ros_tests/bin)
function(fdcc_ros_test_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fdcc_ros_core GTest::gtest ${rostest_LIBRARIES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${_bin})
endfunction()
fdcc_ros_test_program(controller_host_test controller_host_test.cpp)
add_dependencies(controller_host_test fdcc_controllers)
fdcc_ros_test_program(nodelet_test nodelet_test.cpp)
add_dependencies(nodelet_test fdcc_compliance_nodelet sim_robot)
fdcc_ros_test_program(identify_tool_test identify_tool_test.cpp)
add_dependencies(identify_tool_test fdcc_controllers)
fdcc_ros_test_program(presets_test presets_test.cpp)
add_dependencies(presets_test fdcc_controllers)
set(_ros_tests controllers nodelet presets)
if(FDCC_ROS_TRAJECTORY_ACTION)
  # follow_joint_trajectory (built where actionlib and control_msgs are).
  fdcc_ros_test_program(trajectory_action_test trajectory_action_test.cpp)
  add_dependencies(trajectory_action_test fdcc_controllers)
  list(APPEND _ros_tests trajectory)
endif()
if(FDCC_ROS_CONTROL_API)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/ros_control_api ros_control_api)
  set(_manager controller_manager_stand_in)
  # (Debian has no control_msgs either: its stand-in is added by
  # cpp/fdcc_controllers, which builds the action on it.)
  add_test(NAME ros_stand_in_md5sums
    COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${FDCC_ROS_TEST_PYTHONPATH}:${FDCC_CONTROL_MSGS_PYTHONPATH}"
      /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stand_in_md5sums.py)
  add_custom_target(ros_stand_in_messages ALL DEPENDS controller_manager_msgs_generated control_msgs_generated)
else()
  find_package(controller_manager REQUIRED)
  add_library(_fdcc_controller_manager INTERFACE)
  target_include_directories(_fdcc_controller_manager INTERFACE ${controller_manager_INCLUDE_DIRS})
  target_link_libraries(_fdcc_controller_manager INTERFACE ${controller_manager_LIBRARIES})
  set(_manager _fdcc_controller_manager)
endif()
# The spawner tests' driver (a controller manager over the simulated arm),
# its own joint controller (a plugin of this package), and the test.
fdcc_ros_test_program(sim_driver sim_driver.cpp)
target_link_libraries(sim_driver PRIVATE ${_manager})
fdcc_ros_test_program(spawner_test spawner_test.cpp)
target_link_libraries(spawner_test PRIVATE ${_manager})
add_dependencies(spawner_test sim_driver fdcc_test_controllers fdcc_controllers)
add_library(fdcc_test_controllers SHARED hold_position_controller.cpp)
target_link_libraries(fdcc_test_controllers PRIVATE fdcc_ros_core)
target_compile_options(fdcc_test_controllers PRIVATE -Wall -Wextra -Werror)
set_target_properties(fdcc_test_controllers PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_stage}/fdcc_ros_tests/lib)
configure_file(test_controller_plugins.xml ${_stage}/fdcc_ros_tests/test_controller_plugins.xml COPYONLY)

set(FDCC_UR10_URDF ${PROJECT_SOURCE_DIR}/robots/ur10.urdf)
set(FDCC_ROBOTS ${PROJECT_SOURCE_DIR}/robots)
set(FDCC_ROS_TEST_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/config)
set(FDCC_ARM7_URDF ${PROJECT_SOURCE_DIR}/tests/urdf/arm7.urdf)
foreach(_t ${_ros_tests})
  configure_file(${_t}.test.in ${_stage}/fdcc_ros_tests/${_t}.test @ONLY)
  # rostest starts its own roscore; ROS tools need Debian's Python.
  add_test(NAME ros_${_t}
    COMMAND ${CMAKE_COMMAND} -E env
      "PATH=/usr/bin:$ENV{PATH}" "ROS_PACKAGE_PATH=${_stage}" "ROS_HOME=${PROJECT_BINARY_DIR}/ros_home"
      "ROSCONSOLE_FORMAT=[\${severity}] [\${node}]: \${message}"
      "FDCC_MEASURED_DIR=${PROJECT_BINARY_DIR}/measured"
      sh ${CMAKE_CURRENT_SOURCE_DIR}/rostest.sh ${_stage}/fdcc_ros_tests/${_t}.test)
  set_tests_properties(ros_${_t} PROPERTIES RESOURCE_LOCK rostest TIMEOUT 600)
endforeach()
# The rostests one at a time (RESOURCE_LOCK: rostest's master port), and
# beside them the other tests, among them the two catkin builds (niced, so
# that the rostests' real-time loops wake on time). The longest first
# (COST), so that the builds run while ros_controllers' cells run in real
# time instead of after them.
set_tests_properties(ros_controllers PROPERTIES COST 1000)

# Each driver preset's launch file for real (spawner.test.in): preset, URDF,
# the driver's namespace, its own joint controller (what docs/drivers.md's
# switch stops), joints, start, rate, force-torque handle and frame.
set(_ur_joints "[shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]")
set(_ur_q0 "[0.0, -1.9, 1.9, -1.5708, -1.5708, 0.0]")
set(_spawner_presets
  "ur_e_series|ur10e.urdf|/|scaled_pos_joint_traj_controller|${_ur_joints}|${_ur_q0}|500|wrench|tool0_controller"
  "ur_cb3|ur10_cb3.urdf|/|scaled_pos_joint_traj_controller|${_ur_joints}|${_ur_q0}|125||"
  "kuka_rsi|kr6r900sixx.urdf|/|position_trajectory_controller|[joint_a1, joint_a2, joint_a3, joint_a4, joint_a5, joint_a6]|[0.0, -1.3, 1.6, 0.0, 1.0, 0.0]|250||"
  "abb_egm|irb120.urdf|/egm||[joint_1, joint_2, joint_3, joint_4, joint_5, joint_6]|[0.0, 0.3, 0.2, 0.0, 0.9, 0.0]|250||"
  "template|ur10.urdf|/|joint_trajectory_controller|${_ur_joints}|[0.3, -1.3, 1.7, -1.9, -1.57, 0.4]|125||")
set(FDCC_DOCS ${PROJECT_SOURCE_DIR}/docs)
set(_spawner_tests)
foreach(_row ${_spawner_presets})
  string(REPLACE "|" ";" _f "${_row}")
  list(GET _f 0 PRESET)
  list(GET _f 1 URDF)
  list(GET _f 2 DRIVER_NS)
  list(GET _f 3 DRIVER_CONTROLLER)
  list(GET _f 4 JOINTS)
  list(GET _f 5 Q0)
  list(GET _f 6 RATE)
  list(GET _f 7 SENSOR_HANDLE)
  list(GET _f 8 SENSOR_FRAME)
  set(DRIVER_CONTROLLER_PARAM "")
  set(DRIVER_CONTROLLER_SPAWNER "")
  if(DRIVER_CONTROLLER)
    set(DRIVER_CONTROLLER_PARAM "<rosparam param=\"${DRIVER_CONTROLLER}\">{type: fdcc_ros_tests/HoldPositionController, joints: ${JOINTS}}</rosparam>")
    set(DRIVER_CONTROLLER_SPAWNER "<node name=\"driver_spawner\" pkg=\"controller_manager\" type=\"spawner\" args=\"${DRIVER_CONTROLLER}\" output=\"screen\"/>")
  endif()
  configure_file(spawner.test.in ${_stage}/fdcc_ros_tests/spawner_${PRESET}.test @ONLY)
  list(APPEND _spawner_tests ${_stage}/fdcc_ros_tests/spawner_${PRESET}.test)
endforeach()
add_test(NAME ros_spawner
  COMMAND ${CMAKE_COMMAND} -E env
    "PATH=/usr/bin:$ENV{PATH}" "ROS_PACKAGE_PATH=${_stage}" "ROS_HOME=${PROJECT_BINARY_DIR}/ros_home"
    "PYTHONPATH=${FDCC_ROS_TEST_PYTHONPATH}"
    "ROSCONSOLE_FORMAT=[\${severity}] [\${node}]: \${message}"
    sh ${CMAKE_CURRENT_SOURCE_DIR}/rostest.sh ${_spawner_tests})
set_tests_properties(ros_spawner PROPERTIES RESOURCE_LOCK rostest TIMEOUT 600)

# The RViz demo (launch/demo.launch) headless: Xvfb, RViz on Mesa's software
# OpenGL, the test dragging the target and taking screenshots (PIL compares).
set(FDCC_DEMO_SCREENSHOTS ${PROJECT_BINARY_DIR}/demo_screenshots)
configure_file(demo.test.in ${_stage}/fdcc_ros_tests/demo.test @ONLY)
file(MAKE_DIRECTORY ${_bin})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.py ${_bin}/demo_test.py SYMBOLIC)
add_test(NAME ros_demo
  COMMAND ${CMAKE_COMMAND} -E env
    "PATH=/usr/bin:$ENV{PATH}" "ROS_PACKAGE_PATH=${_stage}" "ROS_HOME=${PROJECT_BINARY_DIR}/ros_home"
    "HOME=${PROJECT_BINARY_DIR}/ros_home" "XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/ros_home"
    xvfb-run -a -s "-screen 0 1280x720x24 -nolisten tcp" rostest ${_stage}/fdcc_ros_tests/demo.test)
set_tests_properties(ros_demo PROPERTIES RESOURCE_LOCK rostest TIMEOUT 600)

# The example launch files parse and name existing packages and files
# (controller_manager itself is not on this platform: not started).
set(_launch_check "true")
foreach(_f ur10_compliance ur10_nodelet demo ur_e_series ur_cb3 kuka_rsi abb_egm template)
  string(APPEND _launch_check " && roslaunch --nodes fdcc_controllers ${_f}.launch")
endforeach()
# (A pass expression makes ctest ignore the exit status: the last word is
# only printed when every file parsed.)
string(APPEND _launch_check " && echo every-launch-file-parsed")
add_test(NAME ros_example_launch_files
  COMMAND ${CMAKE_COMMAND} -E env "PATH=/usr/bin:$ENV{PATH}" "ROS_PACKAGE_PATH=${_stage}"
    "ROS_HOME=${PROJECT_BINARY_DIR}/ros_home"
    sh -c "${_launch_check}")
set_tests_properties(ros_example_launch_files PROPERTIES PASS_REGULAR_EXPRESSION "fdcc_controller_spawner.*fdcc_manager.*target_handle.*egm/fdcc_spawner.*every-launch-file-parsed")

# The README's catkin workspace instructions (catkin_make, then the nodelet
# from the devel space in a real nodelet manager).
add_test(NAME ros_catkin_workspace
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/catkin_workspace.sh ${PROJECT_SOURCE_DIR}
    ${PROJECT_BINARY_DIR}/catkin_ws ${FDCC_CARGO_TARGET_DIR})
set_tests_properties(ros_catkin_workspace PROPERTIES COST 900 TIMEOUT 900
  PASS_REGULAR_EXPRESSION "catkin: catkin_make ok.*catkin: nodelet loaded from the devel space.*catkin: the demo")

# A cell that only wants the nodelet: a workspace without ros_control builds
# the package without its controllers and runs launch/ur10_nodelet.launch.
add_test(NAME ros_catkin_without_ros_control
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/catkin_workspace.sh ${PROJECT_SOURCE_DIR}
    ${PROJECT_BINARY_DIR}/catkin_ws_nodelet_only ${FDCC_CARGO_TARGET_DIR} --without-ros-control)
set_tests_properties(ros_catkin_without_ros_control PROPERTIES COST 800 TIMEOUT 900
  PASS_REGULAR_EXPRESSION "catkin: catkin_make ok.*without ros_control the controllers are left out.*ur10_nodelet.launch commands sim_robot")

# The control_msgs stand-in (tests only; Debian has no control_msgs): the
# FollowJointTrajectory action (its seven messages made by actionlib_msgs'
# genaction) and JointTolerance, generated as catkin would from the
# published definitions (tests/ros_messages.cmake), and staged as the
# package control_msgs on the tests' ROS_PACKAGE_PATH. A Noetic machine has
# the real package, which is then used instead.
include(${CMAKE_CURRENT_LIST_DIR}/../ros_messages.cmake)
find_package(actionlib_msgs REQUIRED)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_action ${CMAKE_CURRENT_SOURCE_DIR}/action/FollowJointTrajectory.action)
# The action's messages: made when CMake runs (their names are fixed).
execute_process(COMMAND /usr/bin/python3 ${GENACTION_BIN} -o ${_gen}/msg ${_action}
  RESULT_VARIABLE _rc OUTPUT_QUIET)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "control_msgs stand-in: genaction failed on ${_action}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_action})
set(_msgs ${CMAKE_CURRENT_SOURCE_DIR}/msg/JointTolerance.msg)
foreach(_m Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
  list(APPEND _msgs ${_gen}/msg/FollowJointTrajectory${_m}.msg)
endforeach()
fdcc_ros_messages(PKG control_msgs OUT ${_gen} MSGS ${_msgs} DEPENDS ${_msgs}
  PATHS control_msgs:${_gen}/msg control_msgs:${CMAKE_CURRENT_SOURCE_DIR}/msg std_msgs:/usr/share/std_msgs/msg
        trajectory_msgs:/usr/share/trajectory_msgs/msg geometry_msgs:/usr/share/geometry_msgs/msg
        actionlib_msgs:/usr/share/actionlib_msgs/msg)
# (Added by cpp/fdcc_controllers, which builds the action on it; the
# tests read the Python path.)
set(FDCC_CONTROL_MSGS_INCLUDE ${_gen}/include CACHE INTERNAL "")
set(FDCC_CONTROL_MSGS_PYTHONPATH ${_gen}/python CACHE INTERNAL "")
configure_file(control_msgs.package.xml ${FDCC_ROS_STAGE}/control_msgs/package.xml COPYONLY)

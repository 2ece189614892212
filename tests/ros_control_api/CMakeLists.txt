# The controller_manager stand-in (tests only; used where ros_control is not
# found): controller_manager_msgs generated from msg/ and srv/ with Debian's
# gencpp and genpy, the ControllerManager class (include/, src/) and the
# spawner script, staged as the packages controller_manager_msgs and
# controller_manager on the tests' ROS_PACKAGE_PATH. A driver's node (the
# tests' sim_driver) owns a ControllerManager as a real driver does, and
# the launch files' spawner loads controllers into it.
find_package(gencpp REQUIRED)
find_package(genpy REQUIRED)
find_package(roscpp REQUIRED)
find_package(pluginlib REQUIRED)
set(_stage ${FDCC_ROS_STAGE})
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(FDCC_ROS_TEST_PYTHONPATH ${_gen}/python PARENT_SCOPE)
set(_pkg controller_manager_msgs)
set(_iflags -I${_pkg}:${CMAKE_CURRENT_SOURCE_DIR}/msg)
set(_outputs)
foreach(_kind msg srv)
  file(GLOB _files ${CMAKE_CURRENT_SOURCE_DIR}/${_kind}/*.${_kind})
  set(_py_modules)
  foreach(_f ${_files})
    get_filename_component(_name ${_f} NAME_WE)
    set(_h ${_gen}/include/${_pkg}/${_name}.h)
    set(_py ${_gen}/python/${_pkg}/${_kind}/_${_name}.py)
    if(_kind STREQUAL msg)
      set(_genpy ${GENMSG_PY_BIN})
    else()
      set(_genpy ${GENSRV_PY_BIN})
    endif()
    add_custom_command(OUTPUT ${_h} ${_py}
      COMMAND /usr/bin/python3 ${GENCPP_BIN} ${_f} -p ${_pkg} -o ${_gen}/include/${_pkg} -e ${GENCPP_TEMPLATE_DIR} ${_iflags}
      COMMAND /usr/bin/python3 ${_genpy} ${_f} -p ${_pkg} -o ${_gen}/python/${_pkg}/${_kind} ${_iflags}
      DEPENDS ${_f} ${CMAKE_CURRENT_SOURCE_DIR}/msg/HardwareInterfaceResources.msg
      COMMENT "controller_manager_msgs stand-in: ${_kind}/${_name}")
    list(APPEND _outputs ${_h} ${_py})
    list(APPEND _py_modules ${_py})
  endforeach()
  set(_init ${_gen}/python/${_pkg}/${_kind}/__init__.py)
  add_custom_command(OUTPUT ${_init}
    COMMAND /usr/bin/python3 ${GENMSG_PY_BIN} --initpy -p ${_pkg} -o ${_gen}/python/${_pkg}/${_kind}
    DEPENDS ${_py_modules})
  list(APPEND _outputs ${_init})
endforeach()
file(MAKE_DIRECTORY ${_gen}/python/${_pkg})
file(WRITE ${_gen}/python/${_pkg}/__init__.py "")
add_custom_target(controller_manager_msgs_stand_in DEPENDS ${_outputs})

add_library(controller_manager_stand_in STATIC src/controller_manager.cpp)
add_dependencies(controller_manager_stand_in controller_manager_msgs_stand_in)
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

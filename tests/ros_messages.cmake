# fdcc_ros_messages(PKG <name> OUT <dir> [MSGS <.msg>...] [SRVS <.srv>...]
#                   [DEPENDS <file>...] [PATHS <pkg>:<dir>...])
# What catkin's generate_messages() does, for the tests' stand-in message
# packages (Debian has no ros_control and no control_msgs): the C++ headers
# (Debian's gencpp) in <OUT>/include/<name>/ and the Python modules (genpy)
# in <OUT>/python/<name>/{msg,srv}/, from the published definitions, so
# that their md5sums are the real packages'. PATHS: where the messages
# they use are (<pkg>:<dir>, this package's own too). A target
# <name>_generated builds them all.
find_package(gencpp REQUIRED)
find_package(genpy REQUIRED)

function(fdcc_ros_messages)
  cmake_parse_arguments(A "" "PKG;OUT" "MSGS;SRVS;DEPENDS;PATHS" ${ARGN})
  set(_flags)
  foreach(_p ${A_PATHS})
    list(APPEND _flags -I${_p})
  endforeach()
  set(_outputs)
  foreach(_kind msg srv)
    if(_kind STREQUAL msg)
      set(_files ${A_MSGS})
      set(_genpy ${GENMSG_PY_BIN})
    else()
      set(_files ${A_SRVS})
      set(_genpy ${GENSRV_PY_BIN})
    endif()
    if(NOT _files)
      continue()
    endif()
    set(_py_dir ${A_OUT}/python/${A_PKG}/${_kind})
    set(_modules)
    foreach(_f ${_files})
      get_filename_component(_name ${_f} NAME_WE)
      set(_h ${A_OUT}/include/${A_PKG}/${_name}.h)
      set(_py ${_py_dir}/_${_name}.py)
      add_custom_command(OUTPUT ${_h} ${_py}
        COMMAND /usr/bin/python3 ${GENCPP_BIN} ${_f} -p ${A_PKG} -o ${A_OUT}/include/${A_PKG} -e ${GENCPP_TEMPLATE_DIR}
          ${_flags}
        COMMAND /usr/bin/python3 ${_genpy} ${_f} -p ${A_PKG} -o ${_py_dir} ${_flags}
        DEPENDS ${_f} ${A_DEPENDS}
        COMMENT "${A_PKG} stand-in: ${_kind}/${_name}")
      list(APPEND _outputs ${_h} ${_py})
      list(APPEND _modules ${_py})
    endforeach()
    add_custom_command(OUTPUT ${_py_dir}/__init__.py
      COMMAND /usr/bin/python3 ${GENMSG_PY_BIN} --initpy -p ${A_PKG} -o ${_py_dir}
      DEPENDS ${_modules})
    list(APPEND _outputs ${_py_dir}/__init__.py)
  endforeach()
  file(MAKE_DIRECTORY ${A_OUT}/python/${A_PKG})
  file(WRITE ${A_OUT}/python/${A_PKG}/__init__.py "")
  add_custom_target(${A_PKG}_generated DEPENDS ${_outputs})
endfunction()

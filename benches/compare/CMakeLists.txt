# The side-by-side benchmark (not a test; benches/compare/run.sh runs it):
# fdcc against the FZI-style KDL step and, where installed, Pinocchio. The
# C++ side is always built portable; FDCC_TARGET_CPU tunes only libfdcc.
add_executable(compare_bench compare.cpp)
set_target_properties(compare_bench PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(compare_bench PRIVATE -Wall -Wextra -Werror -O2)
target_include_directories(compare_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(compare_bench PRIVATE fdcc::fdcc_static Eigen3::Eigen ${orocos_kdl_LIBRARIES}
  "${FDCC_KDL_PARSER_LIB}" "${FDCC_URDFDOM_LIB}" "${FDCC_CONSOLE_BRIDGE_LIB}")

# Pinocchio from the PyPI wheel `pin` (CMAKE_PREFIX_PATH=<venv>/.../cmeel.prefix).
find_package(pinocchio QUIET CONFIG)
if(pinocchio_FOUND)
  message(STATUS "benchmark: Pinocchio ${pinocchio_VERSION} found")
  add_executable(pinocchio_bench pinocchio_step.cpp)
  set_target_properties(pinocchio_bench PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  # Always as the wheel was built (portable): compiling it for another CPU
  # level breaks the ABI of its precompiled parts.
  target_compile_options(pinocchio_bench PRIVATE -O2 -DNDEBUG)
  target_link_libraries(pinocchio_bench PRIVATE pinocchio::pinocchio)
  # The wheel's libraries live in the virtual environment.
  set_target_properties(pinocchio_bench PROPERTIES BUILD_RPATH "${pinocchio_DIR}/../..")
endif()

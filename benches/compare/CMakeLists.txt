# The side-by-side benchmark (not a test): fdcc against the FZI-style KDL step.
add_executable(compare_bench compare.cpp)
set_target_properties(compare_bench PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(compare_bench PRIVATE -Wall -Wextra -Werror -O2)
target_include_directories(compare_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(compare_bench PRIVATE fdcc::fdcc_static Eigen3::Eigen ${orocos_kdl_LIBRARIES}
  "${FDCC_KDL_PARSER_LIB}" "${FDCC_URDFDOM_LIB}" "${FDCC_CONSOLE_BRIDGE_LIB}")

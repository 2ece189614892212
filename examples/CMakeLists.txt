# The C and C++ examples; ctest runs both on the embedded robots.
add_executable(compliance_demo_c compliance_demo.c)
set_target_properties(compliance_demo_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(compliance_demo_c PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(compliance_demo_c PRIVATE fdcc::fdcc_static m)

add_executable(compliance_demo_cpp compliance_demo.cpp)
set_target_properties(compliance_demo_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(compliance_demo_cpp PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(compliance_demo_cpp PRIVATE fdcc::fdcc)

add_test(NAME example_c COMMAND compliance_demo_c "${PROJECT_SOURCE_DIR}/robots/ur10.urdf")
add_test(NAME example_cpp COMMAND compliance_demo_cpp "${PROJECT_SOURCE_DIR}/robots/kr16.urdf")
set_tests_properties(example_c example_cpp PROPERTIES PASS_REGULAR_EXPRESSION "target reached: yes")
fdcc_sanitize(compliance_demo_c)
fdcc_sanitize(compliance_demo_cpp)
if(FDCC_SANITIZE)
  set_tests_properties(example_c example_cpp PROPERTIES ENVIRONMENT "${FDCC_TEST_ENV}")
endif()

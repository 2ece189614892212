# C/C++ tests of the C ABI: the gtest contract suite, a C99 header check,
# the install + find_package consumer check, and (FDCC_SANITIZE) canaries
# proving ASan/UBSan are linked, (FDCC_VALGRIND) memcheck runs.

add_executable(capi_contract_test capi/contract_test.cpp)
set_target_properties(capi_contract_test PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(capi_contract_test PRIVATE -Wall -Wextra -Werror)
target_compile_definitions(capi_contract_test PRIVATE FDCC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
target_link_libraries(capi_contract_test PRIVATE fdcc::fdcc_static GTest::gtest_main Threads::Threads)
fdcc_sanitize(capi_contract_test)
add_test(NAME capi_contract COMMAND capi_contract_test)

# Tool identification against the closed form.
add_executable(capi_tool_identification_test capi/tool_identification_test.cpp)
set_target_properties(capi_tool_identification_test PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(capi_tool_identification_test PRIVATE -Wall -Wextra -Werror)
target_link_libraries(capi_tool_identification_test PRIVATE fdcc::fdcc_static GTest::gtest_main)
fdcc_sanitize(capi_tool_identification_test)
add_test(NAME capi_tool_identification COMMAND capi_tool_identification_test)

# The no-jump rule over random C ABI call sequences (200,000 calls).
add_executable(capi_no_jump_test capi/no_jump_test.cpp)
set_target_properties(capi_no_jump_test PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(capi_no_jump_test PRIVATE -Wall -Wextra -Werror)
target_compile_definitions(capi_no_jump_test PRIVATE FDCC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
  FDCC_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(capi_no_jump_test PRIVATE fdcc::fdcc_static GTest::gtest_main Threads::Threads)
fdcc_sanitize(capi_no_jump_test)
add_test(NAME capi_no_jump COMMAND capi_no_jump_test)

add_executable(capi_c99_header capi/c99_header.c)
set_target_properties(capi_c99_header PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_c99_header PRIVATE -std=c99 -Wall -Wextra -Werror -pedantic)
target_link_libraries(capi_c99_header PRIVATE fdcc::fdcc_static)
fdcc_sanitize(capi_c99_header)
add_test(NAME capi_c99_header COMMAND capi_c99_header)
set_tests_properties(capi_c99_header PROPERTIES PASS_REGULAR_EXPRESSION "c99 ok")

if(NOT FDCC_SANITIZE)
  # SONAME, exported symbols and their version node; the static library's
  # needs in a C program.
  add_test(NAME abi_exports COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/abi/exports.sh" "${PROJECT_BINARY_DIR}"
    "${PROJECT_SOURCE_DIR}" "${CMAKE_C_COMPILER}" "${FDCC_STATIC_LIB}")
endif()

if(FDCC_SANITIZE)
  add_executable(asan_canary capi/asan_canary.c)
  fdcc_sanitize(asan_canary)
  # UBSan's object-size check would stop the canary before ASan reports it.
  target_compile_options(asan_canary PRIVATE -fno-sanitize=object-size)
  add_test(NAME sanitizer_asan_is_linked COMMAND asan_canary)
  set_tests_properties(sanitizer_asan_is_linked PROPERTIES PASS_REGULAR_EXPRESSION "AddressSanitizer: heap-buffer-overflow")
  add_executable(ubsan_canary capi/ubsan_canary.c)
  fdcc_sanitize(ubsan_canary)
  add_test(NAME sanitizer_ubsan_is_linked COMMAND ubsan_canary)
  set_tests_properties(sanitizer_ubsan_is_linked PROPERTIES PASS_REGULAR_EXPRESSION "runtime error: signed integer overflow")
  # The real tests fail on any sanitizer report.
  set_tests_properties(capi_contract capi_c99_header capi_no_jump PROPERTIES ENVIRONMENT "${FDCC_TEST_ENV}")
endif()

if(FDCC_VALGRIND)
  find_program(VALGRIND valgrind REQUIRED)
  set(FDCC_MEMCHECK "${VALGRIND}" --tool=memcheck --error-exitcode=97 --leak-check=full
      --show-leak-kinds=definite,indirect,possible --errors-for-leak-kinds=definite,indirect,possible)
  add_test(NAME valgrind_capi_contract COMMAND ${FDCC_MEMCHECK} $<TARGET_FILE:capi_contract_test>)
  add_test(NAME valgrind_capi_c99_header COMMAND ${FDCC_MEMCHECK} $<TARGET_FILE:capi_c99_header>)
  add_test(NAME valgrind_example_c COMMAND ${FDCC_MEMCHECK} $<TARGET_FILE:compliance_demo_c> "${PROJECT_SOURCE_DIR}/robots/ur10.urdf")
  add_test(NAME valgrind_example_cpp COMMAND ${FDCC_MEMCHECK} $<TARGET_FILE:compliance_demo_cpp> "${PROJECT_SOURCE_DIR}/robots/kr16.urdf")
  set_tests_properties(valgrind_capi_contract valgrind_capi_c99_header valgrind_example_c valgrind_example_cpp
    PROPERTIES PASS_REGULAR_EXPRESSION "ERROR SUMMARY: 0 errors" FAIL_REGULAR_EXPRESSION "definitely lost: [1-9]|indirectly lost: [1-9]|possibly lost: [1-9]")
endif()

if(NOT FDCC_SANITIZE)
  # An outside project finds the installed library with find_package and pkg-config.
  add_test(NAME install_and_find_package
    COMMAND "${CMAKE_COMMAND}" -E env "CMAKE_GENERATOR=${CMAKE_GENERATOR}"
            bash "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(install_and_find_package PROPERTIES PASS_REGULAR_EXPRESSION "consumer: cmake ok.*consumer: pkg-config ok")
endif()

# The KDL oracle (docs/architecture.md, Tests): Debian's Orocos KDL and kdl_parser against the
# engine, on our URDFs and on example-robot-data's, fetched into a cache
# outside the repository by a fixture test.
set(FDCC_CACHE_DIR "$ENV{HOME}/.cache/fdcc" CACHE PATH "Cache for test data fetched from PyPI")
set(FDCC_ROBOT_DATA "${FDCC_CACHE_DIR}/example-robot-data-6.0.0/cmeel.prefix/share/example-robot-data/robots")

add_executable(kdl_oracle_test kdl/kdl_oracle_test.cpp)
set_target_properties(kdl_oracle_test PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(kdl_oracle_test PRIVATE -Wall -Wextra -Werror)
target_compile_definitions(kdl_oracle_test PRIVATE FDCC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(kdl_oracle_test PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kdl_oracle_test PRIVATE fdcc::fdcc_static GTest::gtest_main Eigen3::Eigen
  ${orocos_kdl_LIBRARIES} "${FDCC_KDL_PARSER_LIB}" "${FDCC_URDFDOM_LIB}" "${FDCC_CONSOLE_BRIDGE_LIB}")
fdcc_sanitize(kdl_oracle_test)
# Eigen switches to its own aligned allocator under ASan; Debian's KDL was
# built without it and frees what the test allocates (and back), so keep the
# library's choice in the test.
target_compile_definitions(kdl_oracle_test PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)

add_test(NAME fetch_robot_data COMMAND "${CMAKE_COMMAND}" -E env "FDCC_CACHE_DIR=${FDCC_CACHE_DIR}"
  bash "${CMAKE_CURRENT_SOURCE_DIR}/kdl/fetch_robot_data.sh")
set_tests_properties(fetch_robot_data PROPERTIES FIXTURES_SETUP robot_data)
add_test(NAME kdl_oracle COMMAND kdl_oracle_test)
set_tests_properties(kdl_oracle PROPERTIES FIXTURES_REQUIRED robot_data
  ENVIRONMENT "FDCC_ROBOT_DATA=${FDCC_ROBOT_DATA};${FDCC_TEST_ENV}")
if(FDCC_VALGRIND)
  add_test(NAME valgrind_kdl_oracle COMMAND ${FDCC_MEMCHECK} $<TARGET_FILE:kdl_oracle_test>)
  set_tests_properties(valgrind_kdl_oracle PROPERTIES FIXTURES_REQUIRED robot_data
    ENVIRONMENT "FDCC_ROBOT_DATA=${FDCC_ROBOT_DATA}"
    PASS_REGULAR_EXPRESSION "ERROR SUMMARY: 0 errors" FAIL_REGULAR_EXPRESSION "definitely lost: [1-9]|indirectly lost: [1-9]|possibly lost: [1-9]")
endif()

# The framework-neutral core under the ROS adapters, without ROS
# (cpp/fdcc_bridge; its sources compiled in, so the sanitizer build
# instruments them too).
add_executable(bridge_test bridge/bridge_test.cpp bridge/tool_identification_test.cpp bridge/joint_trajectory_test.cpp bridge/trajectory_follower_test.cpp
  ${FDCC_BRIDGE_SOURCES})
set_target_properties(bridge_test PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(bridge_test PRIVATE -Wall -Wextra -Werror)
target_include_directories(bridge_test PRIVATE ${PROJECT_SOURCE_DIR}/cpp/fdcc_bridge/include ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(bridge_test PRIVATE FDCC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
target_link_libraries(bridge_test PRIVATE fdcc::fdcc_static GTest::gtest_main Threads::Threads)
fdcc_sanitize(bridge_test)
add_test(NAME bridge COMMAND bridge_test)
if(FDCC_SANITIZE)
  set_tests_properties(bridge PROPERTIES ENVIRONMENT "${FDCC_TEST_ENV}")
endif()

# Builds libfdcc (static and shared) through cargo, installs it with a CMake
# package (find_package(fdcc)) and a pkg-config file, and builds the C/C++
# examples and tests.
#
#   cmake -S . -B build -G Ninja && cmake --build build && ctest --test-dir build
#
# Options: FDCC_BUILD_TESTS (ON), FDCC_SANITIZE (OFF: build the C/C++ tests
# with AddressSanitizer + UndefinedBehaviorSanitizer), FDCC_VALGRIND (OFF: also
# run the C/C++ tests under valgrind memcheck), FDCC_TARGET_CPU (empty: tune
# libfdcc for a CPU level, e.g. x86-64-v3 (AVX2 + FMA) or native, through
# rustc's -C target-cpu; the library then runs only on CPUs that have those
# instructions).
cmake_minimum_required(VERSION 3.16)
project(fdcc VERSION 0.1.0 LANGUAGES C CXX)

option(FDCC_BUILD_TESTS "Build the C/C++ examples and tests" ON)
option(FDCC_SANITIZE "Build the C/C++ tests with ASan + UBSan" OFF)
option(FDCC_VALGRIND "Run the C/C++ tests under valgrind memcheck too" OFF)
set(FDCC_TARGET_CPU "" CACHE STRING "CPU to tune libfdcc for (rustc -C target-cpu), empty: portable")

include(GNUInstallDirs)
find_package(Threads REQUIRED)
find_program(CARGO cargo REQUIRED)

# One cargo target directory for every CMake build tree of this checkout (a
# second one for the CPU-tuned build, so the two never overwrite each other).
if(FDCC_TARGET_CPU)
  set(FDCC_CARGO_TARGET_DIR "${PROJECT_SOURCE_DIR}/target/${FDCC_TARGET_CPU}" CACHE PATH "cargo --target-dir")
  set(FDCC_CARGO_ENV RUSTFLAGS=-Ctarget-cpu=${FDCC_TARGET_CPU})
else()
  set(FDCC_CARGO_TARGET_DIR "${PROJECT_SOURCE_DIR}/target" CACHE PATH "cargo --target-dir")
  set(FDCC_CARGO_ENV)
endif()
set(FDCC_RUST_OUT "${FDCC_CARGO_TARGET_DIR}/release")
set(FDCC_STATIC_LIB "${FDCC_RUST_OUT}/libfdcc.a")
file(GLOB_RECURSE FDCC_RUST_SOURCES CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/rust/*.rs" "${PROJECT_SOURCE_DIR}/rust/*/Cargo.toml")

add_custom_command(
  OUTPUT "${FDCC_STATIC_LIB}"
  COMMAND ${CMAKE_COMMAND} -E env ${FDCC_CARGO_ENV}
          "${CARGO}" build --release --locked -p fdcc-capi --target-dir "${FDCC_CARGO_TARGET_DIR}"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  DEPENDS ${FDCC_RUST_SOURCES} "${PROJECT_SOURCE_DIR}/Cargo.toml" "${PROJECT_SOURCE_DIR}/Cargo.lock"
  COMMENT "cargo build -p fdcc-capi (libfdcc.a)"
  VERBATIM)
add_custom_target(fdcc_cargo ALL DEPENDS "${FDCC_STATIC_LIB}")

# Libraries the Rust standard library needs when linked statically.
set(FDCC_STATIC_DEPS Threads::Threads ${CMAKE_DL_LIBS} m)

add_library(fdcc_static STATIC IMPORTED GLOBAL)
set_target_properties(fdcc_static PROPERTIES
  IMPORTED_LOCATION "${FDCC_STATIC_LIB}"
  INTERFACE_INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/include"
  INTERFACE_LINK_LIBRARIES "${FDCC_STATIC_DEPS}")
add_dependencies(fdcc_static fdcc_cargo)

# The shared library, linked here from the static one so that it carries
# the ABI's SONAME, libfdcc.so.<FDCC_ABI_VERSION>, and exports nothing but
# the fdcc_* functions, versioned FDCC_<FDCC_ABI_VERSION> (a linker version
# script; rustc's cdylib would export every #[no_mangle] symbol of its
# dependencies too, unversioned). The ABI version is the one of
# rust/fdcc-capi/src/lib.rs, which the header carries as FDCC_ABI_VERSION.
file(STRINGS "${PROJECT_SOURCE_DIR}/rust/fdcc-capi/src/lib.rs" _fdcc_abi_line
  REGEX "^pub const FDCC_ABI_VERSION: u32 = [0-9]+;")
string(REGEX REPLACE ".* = ([0-9]+).*" "\\1" FDCC_ABI_VERSION "${_fdcc_abi_line}")
if(NOT FDCC_ABI_VERSION MATCHES "^[0-9]+$")
  message(FATAL_ERROR "FDCC_ABI_VERSION not found in rust/fdcc-capi/src/lib.rs")
endif()
set(FDCC_VERSION_SCRIPT "${PROJECT_BINARY_DIR}/libfdcc.map")
file(WRITE "${FDCC_VERSION_SCRIPT}" "FDCC_${FDCC_ABI_VERSION} {\n  global: fdcc_*;\n  local: *;\n};\n")
add_library(fdcc_shared SHARED cmake/libfdcc.c)
set_target_properties(fdcc_shared PROPERTIES
  OUTPUT_NAME fdcc
  SOVERSION ${FDCC_ABI_VERSION}
  VERSION ${FDCC_ABI_VERSION}.${PROJECT_VERSION_MINOR}.${PROJECT_VERSION_PATCH}
  LINK_DEPENDS "${FDCC_VERSION_SCRIPT};${FDCC_STATIC_LIB}")
target_link_options(fdcc_shared PRIVATE
  "SHELL:-Wl,--whole-archive ${FDCC_STATIC_LIB} -Wl,--no-whole-archive"
  "LINKER:--version-script=${FDCC_VERSION_SCRIPT}" "LINKER:--gc-sections" "LINKER:--no-undefined"
  "LINKER:-z,relro" "LINKER:-z,now")
# Libraries the shared library links beyond those (packaging/build-debs.sh:
# Zig's unwinder, which the GNU toolchain's libgcc_s provides otherwise).
set(FDCC_SHARED_EXTRA_LIBS "" CACHE STRING "Further libraries libfdcc.so links (e.g. unwind with zig cc)")
target_link_libraries(fdcc_shared PRIVATE ${FDCC_STATIC_DEPS} ${FDCC_SHARED_EXTRA_LIBS})
target_include_directories(fdcc_shared INTERFACE
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
add_dependencies(fdcc_shared fdcc_cargo)
add_library(fdcc::fdcc ALIAS fdcc_shared)
add_library(fdcc::fdcc_static ALIAS fdcc_static)

# Installation, in two components that become the Debian packages
# libfdcc<ABI> (runtime: the shared library) and libfdcc-dev (dev: the
# SONAME-less link, the static library, headers, CMake package, pkg-config).
install(TARGETS fdcc_shared
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime NAMELINK_COMPONENT dev)
# (Installed without its debug information: see the Debian packages below.)
install(FILES "${PROJECT_BINARY_DIR}/deb/libfdcc.a" DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT dev)
install(FILES include/fdcc/fdcc.h include/fdcc/fdcc.hpp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/fdcc" COMPONENT dev)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/fdccConfig.cmake.in "${PROJECT_BINARY_DIR}/fdccConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/fdcc"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/fdccConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/fdccConfig.cmake" "${PROJECT_BINARY_DIR}/fdccConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/fdcc" COMPONENT dev)
file(RELATIVE_PATH FDCC_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(cmake/fdcc.pc.in "${PROJECT_BINARY_DIR}/fdcc.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/fdcc.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig" COMPONENT dev)

# FDCC_SANITIZE: instrument a C/C++ target with ASan + UBSan; tests then
# fail on any report.
set(FDCC_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(FDCC_TEST_ENV "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
function(fdcc_sanitize target)
  if(FDCC_SANITIZE)
    target_compile_options(${target} PRIVATE ${FDCC_SANITIZER_FLAGS})
    target_link_options(${target} PRIVATE ${FDCC_SANITIZER_FLAGS})
  endif()
endfunction()

# The framework-neutral C++ core the ROS adapters stand on.
add_subdirectory(cpp/fdcc_bridge)

# The ROS 1 plugins (cpp/fdcc_controllers) and their rostests. With Debian's
# ROS packages pass -DPYTHON_EXECUTABLE=/usr/bin/python3 (catkin's CMake
# needs Debian's Python modules, not a pyenv interpreter).
set(FDCC_BUILD_ROS AUTO CACHE STRING "Build the ROS 1 plugins: ON, OFF or AUTO (when roscpp is found)")
set(FDCC_WITH_ROS OFF)
if(FDCC_BUILD_ROS STREQUAL "AUTO")
  find_package(roscpp QUIET)
  set(FDCC_WITH_ROS ${roscpp_FOUND})
elseif(FDCC_BUILD_ROS)
  set(FDCC_WITH_ROS ON)
endif()
if(FDCC_WITH_ROS)
  # Packages are staged here as rospack/pluginlib expect them (package.xml,
  # plugin XML, lib/), so tests load the plugins from the build tree.
  set(FDCC_ROS_STAGE "${PROJECT_BINARY_DIR}/ros_packages")
  add_subdirectory(cpp/fdcc_controllers)
endif()

if(FDCC_BUILD_TESTS)
  enable_testing()
  # The KDL oracle and the comparison benchmark use Debian's Orocos KDL,
  # kdl_parser, urdfdom and Eigen.
  find_package(GTest REQUIRED)
  find_package(orocos_kdl REQUIRED)
  find_package(Eigen3 REQUIRED NO_MODULE)
  find_library(FDCC_KDL_PARSER_LIB kdl_parser REQUIRED)
  find_library(FDCC_URDFDOM_LIB urdfdom_model REQUIRED)
  find_library(FDCC_CONSOLE_BRIDGE_LIB console_bridge REQUIRED)
  add_subdirectory(examples)
  add_subdirectory(tests)
  # (A benchmark, not a test: the sanitizer build has no use for it.)
  if(NOT FDCC_SANITIZE)
    add_subdirectory(benches/compare)
  endif()
  if(FDCC_WITH_ROS)
    add_subdirectory(tests/ros)
  endif()
endif()

# Debian packages (CPack): libfdcc<ABI> and libfdcc-dev, from one command,
#   bash packaging/build-debs.sh
# (configured with CMAKE_INSTALL_PREFIX=/usr; see docs/library.md).
set(FDCC_DEB_RUNTIME "libfdcc${FDCC_ABI_VERSION}")
set(FDCC_DEB_RELEASE 1)
set(FDCC_DEB_VERSION "${PROJECT_VERSION}-${FDCC_DEB_RELEASE}")
# Debian wants the static library without debug information, and a
# changelog and copyright in each package's doc directory.
set(FDCC_STATIC_STRIPPED "${PROJECT_BINARY_DIR}/deb/libfdcc.a")
set(FDCC_DEB_CHANGELOG "${PROJECT_BINARY_DIR}/deb/changelog.Debian.gz")
set(FDCC_DEB_MANPAGE "${PROJECT_BINARY_DIR}/deb/fdcc.1.gz")
add_custom_command(OUTPUT "${FDCC_STATIC_STRIPPED}" "${FDCC_DEB_CHANGELOG}" "${FDCC_DEB_MANPAGE}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/deb"
  COMMAND ${CMAKE_OBJCOPY} --strip-debug "${FDCC_STATIC_LIB}" "${FDCC_STATIC_STRIPPED}"
  COMMAND sh -c "gzip -9n < '${PROJECT_SOURCE_DIR}/packaging/changelog.Debian' > '${FDCC_DEB_CHANGELOG}'"
  COMMAND sh -c "gzip -9n < '${PROJECT_SOURCE_DIR}/packaging/fdcc.1' > '${FDCC_DEB_MANPAGE}'"
  DEPENDS "${FDCC_STATIC_LIB}" "${PROJECT_SOURCE_DIR}/packaging/changelog.Debian" "${PROJECT_SOURCE_DIR}/packaging/fdcc.1"
  VERBATIM)
add_custom_target(fdcc_deb_files DEPENDS "${FDCC_STATIC_STRIPPED}" "${FDCC_DEB_CHANGELOG}" "${FDCC_DEB_MANPAGE}")
add_dependencies(fdcc_shared fdcc_deb_files)
# The fdcc program as a third package, fdcc (packaging/build-debs.sh builds
# it for the oldest glibc and names it here); empty: no such package.
set(FDCC_PROGRAM "" CACHE FILEPATH "The fdcc program to package as fdcc (empty: none)")
set(_deb_components runtime dev)
if(FDCC_PROGRAM)
  list(APPEND _deb_components tools)
  install(PROGRAMS "${FDCC_PROGRAM}" DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT tools EXCLUDE_FROM_ALL)
  install(FILES "${FDCC_DEB_MANPAGE}" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1" COMPONENT tools EXCLUDE_FROM_ALL)
endif()
foreach(_component ${_deb_components})
  if(_component STREQUAL runtime)
    set(_doc "${CMAKE_INSTALL_DATADIR}/doc/${FDCC_DEB_RUNTIME}")
  elseif(_component STREQUAL tools)
    set(_doc "${CMAKE_INSTALL_DATADIR}/doc/fdcc")
  else()
    set(_doc "${CMAKE_INSTALL_DATADIR}/doc/libfdcc-dev")
  endif()
  install(FILES packaging/copyright "${FDCC_DEB_CHANGELOG}" DESTINATION "${_doc}" COMPONENT ${_component}
    EXCLUDE_FROM_ALL)
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fdcc)
set(CPACK_PACKAGE_VENDOR "fdcc maintainers")
set(CPACK_PACKAGE_CONTACT "fdcc maintainers <fdcc-maintainers@users.noreply.github.com>")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL ${_deb_components})
set(CPACK_DEBIAN_PACKAGE_RELEASE ${FDCC_DEB_RELEASE})
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://github.com/fdcc-maintainers/fdcc")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME "${FDCC_DEB_RUNTIME}")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# The shlibs file (packages linking libfdcc.so.N depend on this version or
# later: the ABI stays within one SONAME) and an ldconfig trigger, written
# here: CPack's own GENERATE_SHLIBS adds maintainer scripts calling ldconfig,
# which lintian rejects in favour of the trigger.
file(WRITE "${PROJECT_BINARY_DIR}/deb/shlibs"
  "libfdcc ${FDCC_ABI_VERSION} ${FDCC_DEB_RUNTIME} (>= ${FDCC_DEB_VERSION})\n")
file(WRITE "${PROJECT_BINARY_DIR}/deb/triggers" "activate-noawait ldconfig\n")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA "${PROJECT_BINARY_DIR}/deb/shlibs;${PROJECT_BINARY_DIR}/deb/triggers")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "Forward Dynamics Compliance Control (shared library)
libfdcc is a Cartesian compliance controller for position-controlled
robot arms (Scherzinger et al., IROS 2017) behind a stable C ABI. This
package holds the shared library, ABI version ${FDCC_ABI_VERSION}.")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME libfdcc-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${FDCC_DEB_RUNTIME} (= ${FDCC_DEB_VERSION})")
set(CPACK_COMPONENT_DEV_DESCRIPTION "Forward Dynamics Compliance Control (development files)
libfdcc is a Cartesian compliance controller for position-controlled
robot arms (Scherzinger et al., IROS 2017) behind a stable C ABI. This
package holds the C and C++ headers, the static library, the CMake
package (find_package(fdcc)) and the pkg-config file.")
set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME fdcc)
set(CPACK_DEBIAN_TOOLS_PACKAGE_SECTION science)
set(CPACK_DEBIAN_TOOLS_PACKAGE_SHLIBDEPS ON)
set(CPACK_COMPONENT_TOOLS_DESCRIPTION "Forward Dynamics Compliance Control (the fdcc program)
The fdcc program runs the Cartesian compliance controller of Scherzinger
et al. (IROS 2017) in a simulated cell (the paper's experiments, the
contact stability maps), checks what the controller reads from a URDF
(check-urdf) and converts FZI cartesian_controllers configurations to FDCC
parameters (migrate-fzi).")
include(CPack)

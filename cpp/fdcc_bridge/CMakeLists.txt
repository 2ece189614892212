# fdcc_bridge: the framework-neutral C++ core under the ROS adapters
# (docs/architecture.md, "The layers above the engine"): C++17 over
# fdcc.hpp and the standard library only, no ROS header. Added by the
# top-level CMakeLists.txt and by cpp/fdcc_controllers (catkin); its tests
# are tests/bridge/ (gtest, no roscore).
# Its sources, also for tests that compile them in (the sanitizer build
# instruments them so).
file(GLOB FDCC_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(FDCC_BRIDGE_SOURCES ${FDCC_BRIDGE_SOURCES} PARENT_SCOPE)
add_library(fdcc_bridge STATIC ${FDCC_BRIDGE_SOURCES})
set_target_properties(fdcc_bridge PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(fdcc_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fdcc_bridge PUBLIC fdcc::fdcc_static)
target_compile_options(fdcc_bridge PRIVATE -Wall -Wextra -Werror)

# The ros room: Airet over ROS 1 from Debian (docs/ros.md). Optional: built only when ROS and its
# generators are installed (scripts/install-deps.sh installs them), else skipped with a note.
# It is an adapter beside the core: the `airet` command line and the installed package do not
# link it; its node is its own program, build/bin/airet_ros.
option(AIRET_ROS "Build the ROS 1 bridge (room ros) when ROS is installed" ON)
# The sanitizer build (make sanitize) builds it too: the ROS libraries it links (roscpp,
# log4cxx, boost) are not instrumented, which ASan allows (their code is just not checked); the
# node, the simulated robot and their tests ran clean under ASan+UBSan with leak detection
# (docs/ros.md, "Sanitizers"). -DAIRET_ROS_SANITIZE=OFF leaves the room out of it.
option(AIRET_ROS_SANITIZE "Build the ros room in the sanitizer build too" ON)
if(NOT AIRET_ROS OR (AIRET_SANITIZE AND NOT AIRET_ROS_SANITIZE))
  return()
endif()
pkg_check_modules(AIRET_ROS_DEPS QUIET IMPORTED_TARGET roscpp actionlib std_msgs actionlib_msgs
                  move_base_msgs)
include(${PROJECT_SOURCE_DIR}/ros/cmake/AiretRosMessages.cmake)
airet_ros_find_python(AIRET_ROS_PYTHON)
if(NOT AIRET_ROS_DEPS_FOUND OR NOT AIRET_ROS_PYTHON OR NOT EXISTS /usr/lib/gencpp/gen_cpp.py)
  message(STATUS "airet: ROS 1 not found (roscpp, actionlib, genmsg/gencpp/genpy): room ros skipped")
  return()
endif()
if(NOT TARGET airet_reasoner OR NOT TARGET airet_agent OR NOT TARGET airet_sim)
  message(STATUS "airet: room ros needs the reasoner, agent and sim rooms: skipped")
  return()
endif()
find_program(AIRET_ROSMASTER rosmaster)

# build/ros: the generated interfaces, the packages' share folders and setup.bash.
set(AIRET_ROS_PREFIX ${CMAKE_BINARY_DIR}/ros)
set(AIRET_ROS_BIN_DIR ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
airet_ros_generate_messages(PACKAGE airet_msgs SOURCE_DIR ${PROJECT_SOURCE_DIR}/ros/airet_msgs
                            DEPENDS std_msgs actionlib_msgs PYTHON ${AIRET_ROS_PYTHON})
configure_file(${PROJECT_SOURCE_DIR}/ros/setup.bash.in ${AIRET_ROS_PREFIX}/setup.bash @ONLY)
# airet_ros as a ROS package: package.xml, the launch files, and the node where rosrun finds it.
set(_pkg ${AIRET_ROS_PREFIX}/share/airet_ros)
configure_file(${PROJECT_SOURCE_DIR}/ros/airet_ros/package.xml ${_pkg}/package.xml COPYONLY)
file(GLOB _launch CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ros/airet_ros/launch/*.launch)
foreach(f IN LISTS _launch)
  get_filename_component(_name ${f} NAME)
  configure_file(${f} ${_pkg}/launch/${_name} COPYONLY)
endforeach()
file(CREATE_LINK ${AIRET_ROS_BIN_DIR}/airet_ros ${_pkg}/airet_ros SYMBOLIC)

# Two libraries, because ROS 1's message headers and roscpp's serialization use
# std::allocator<T>::rebind, which C++20 removed: the core (C++20, no ROS headers) holds the
# knowledge, journal and reasoner; the bridge (C++17, ROS) reaches it only through core.hpp.
# Neither is exported with the package.
add_library(airet_ros_core STATIC core.cpp)
target_include_directories(airet_ros_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airet_ros_core PUBLIC airet::reasoner nlohmann_json::nlohmann_json
                                     PRIVATE airet::agent airet_build_flags)

add_library(airet_rosbridge STATIC backend.cpp conversions.cpp node.cpp parameters.cpp)
set_target_properties(airet_rosbridge PROPERTIES CXX_STANDARD 17)
target_include_directories(airet_rosbridge PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airet_rosbridge PUBLIC airet_ros_core airet::skills airet_msgs_cpp
                                             PkgConfig::AIRET_ROS_DEPS
                                      PRIVATE airet_build_flags)

add_executable(airet_ros main.cpp time_slice.cpp)
set_target_properties(airet_ros PROPERTIES CXX_STANDARD 17)
target_link_libraries(airet_ros PRIVATE airet_rosbridge CLI11::CLI11 airet_build_flags)

# The simulated ROS robot: the sim room's simulator behind the interfaces RosBackend drives. The
# simulator's header is C++17-clean, so no core split is needed here.
add_library(airet_rossim STATIC sim_robot.cpp)
set_target_properties(airet_rossim PROPERTIES CXX_STANDARD 17)
target_link_libraries(airet_rossim PUBLIC airet::sim airet_msgs_cpp PkgConfig::AIRET_ROS_DEPS
                                   PRIVATE airet_build_flags)
add_executable(airet_ros_sim sim_main.cpp)
set_target_properties(airet_ros_sim PROPERTIES CXX_STANDARD 17)
target_link_libraries(airet_ros_sim PRIVATE airet_rossim CLI11::CLI11 airet_build_flags)
file(CREATE_LINK ${AIRET_ROS_BIN_DIR}/airet_ros_sim ${_pkg}/airet_ros_sim SYMBOLIC)


# Reason round trip and start-up to ready, measured from a client (docs/ros.md).
if(AIRET_BUILD_BENCH)
  add_executable(airet_ros_bench bench_main.cpp)
  set_target_properties(airet_ros_bench PROPERTIES CXX_STANDARD 17)
  target_link_libraries(airet_ros_bench PRIVATE airet_msgs_cpp PkgConfig::AIRET_ROS_DEPS
                                                CLI11::CLI11 nlohmann_json::nlohmann_json
                                                airet_build_flags)
  add_dependencies(airet_ros_bench airet_ros airet_ros_echo)
  # The control: a bare roscpp service of the same type, timed by the same client.
  add_executable(airet_ros_echo echo_main.cpp time_slice.cpp)
  set_target_properties(airet_ros_echo PROPERTIES CXX_STANDARD 17)
  target_include_directories(airet_ros_echo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(airet_ros_echo PRIVATE airet_rosbridge CLI11::CLI11 airet_build_flags)
endif()

if(AIRET_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/ros ${CMAKE_BINARY_DIR}/tests/ros)
endif()

# The ros room's tests: each test process starts its own rosmaster on a free loopback port
# (ros_fixture.hpp). C++17, as ROS headers need (src/ros/CMakeLists.txt). Not airet_add_tests:
# these need the node, not the `airet` command line.
if(NOT AIRET_ROSMASTER)
  message(STATUS "airet: rosmaster not found (python3-rosmaster): the ros tests are skipped")
  return()
endif()
function(airet_ros_test name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
                                           CXX_STANDARD 17)
  target_link_libraries(${name} PRIVATE airet_rosbridge airet_build_flags GTest::gtest
                                        GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AIRET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             AIRET_ROSMASTER="${AIRET_ROSMASTER}"
                                             AIRET_ROS_NODE="$<TARGET_FILE:airet_ros>"
                                             AIRET_ROS_SIM="$<TARGET_FILE:airet_ros_sim>"
                                             AIRET_ROS_SETUP="${AIRET_ROS_PREFIX}/setup.bash")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests
                                             ${PROJECT_SOURCE_DIR}/src/ros)
  add_dependencies(${name} airet_ros airet_ros_sim)
endfunction()

# One CTest case per binary: its tests share one rosmaster and its nodes, started once (a few
# seconds on a loaded machine) rather than once per test.
airet_ros_test(test_ros test_node.cpp test_backend.cpp)
add_test(NAME RosNode COMMAND test_ros)
set_tests_properties(RosNode PROPERTIES ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1" TIMEOUT 120
                                         ENVIRONMENT_MODIFICATION "${AIRET_TEST_IMAGE_CACHE}")

# Thesis case 4-B over ROS against the simulated ROS robot, compared with `airet run` (the
# harness room's command; src/app defines the target after the rooms).
if("harness" IN_LIST AIRET_ROOMS)
  airet_ros_test(test_ros_mission test_mission.cpp)
  target_compile_definitions(test_ros_mission PRIVATE AIRET_CLI="$<TARGET_FILE:airet>")
  add_dependencies(test_ros_mission airet)
  add_test(NAME RosMission COMMAND test_ros_mission)
  set_tests_properties(RosMission PROPERTIES ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1"
                                             TIMEOUT 300
                                             ENVIRONMENT_MODIFICATION "${AIRET_TEST_IMAGE_CACHE}")
endif()

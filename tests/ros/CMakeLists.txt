# The ros room's tests: each test process starts its own rosmaster on a free loopback port
# (ros_fixture.hpp). C++17, as ROS headers need (src/ros/CMakeLists.txt). Not airet_add_tests:
# these need the node, not the `airet` command line.
if(NOT AIRET_ROSMASTER)
  message(STATUS "airet: rosmaster not found (python3-rosmaster): the ros tests are skipped")
  return()
endif()
add_executable(test_ros test_node.cpp test_backend.cpp)
set_target_properties(test_ros PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
                                          CXX_STANDARD 17)
target_link_libraries(test_ros PRIVATE airet_rosbridge airet_build_flags GTest::gtest
                                       GTest::gtest_main)
target_compile_definitions(test_ros PRIVATE AIRET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            AIRET_ROSMASTER="${AIRET_ROSMASTER}"
                                            AIRET_ROS_NODE="$<TARGET_FILE:airet_ros>"
                                            AIRET_ROS_SETUP="${AIRET_ROS_PREFIX}/setup.bash")
target_include_directories(test_ros PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(test_ros airet_ros)
# One CTest case for the whole binary: its tests share one rosmaster and one node, started once
# (a few seconds on a loaded machine) rather than once per test.
add_test(NAME RosNode COMMAND test_ros)
set_tests_properties(RosNode PROPERTIES ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1" TIMEOUT 120)

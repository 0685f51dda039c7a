# The tutorial programs (docs/library.md): built with the project and run by `make test`.
foreach(example 01_ask_the_reasoner 02_run_the_engine 03_custom_bt_node 04_custom_robot_backend
                05_react_to_a_fault)
  add_executable(example_${example} ${example}.cpp)
  set_target_properties(example_${example} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                      ${CMAKE_BINARY_DIR}/examples)
  target_link_libraries(example_${example} PRIVATE airet::airet airet_build_flags)
  if(AIRET_BUILD_TESTS)
    add_test(NAME example.${example} COMMAND example_${example} ${PROJECT_SOURCE_DIR})
  endif()
endforeach()

# The service tests start airetd itself (not the `airet` command line), so they are built without
# waiting for it: airet_add_tests' settings, minus the dependency on the CLI.
add_executable(test_service test_request.cpp test_airetd.cpp)
set_target_properties(test_service PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_link_libraries(test_service PRIVATE airet::service nlohmann_json::nlohmann_json
                                           airet_build_flags GTest::gtest GTest::gtest_main)
target_compile_definitions(test_service PRIVATE AIRET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                AIRETD="$<TARGET_FILE:airetd>")
target_include_directories(test_service PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(test_service airetd)
# One test checks that airetd reads the journal `airet kb set` wrote (issue 17's one knowledge
# state); it is skipped in a build without the command line.
if(TARGET airet)
  target_compile_definitions(test_service PRIVATE AIRET_CLI="$<TARGET_FILE:airet>")
endif()
gtest_discover_tests(test_service DISCOVERY_MODE PRE_TEST
                     PROPERTIES ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1"
                                ENVIRONMENT_MODIFICATION "${AIRET_TEST_IMAGE_CACHE}")

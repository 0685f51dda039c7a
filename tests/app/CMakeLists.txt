airet_add_tests(app SOURCES test_cli.cpp test_json_errors.cpp)
# Cli.LoadsOnlyWhatEveryRunNeeds: the libraries opened on first use (cmake/AiretDeferred.cmake).
target_compile_definitions(test_app PRIVATE AIRET_DEFER_LIBRARIES=$<BOOL:${AIRET_DEFER_LIBRARIES}>)
# Issue 17's checks and the worked example store call the knowledge, reasoner, agent, sim and
# harness rooms through the CLI.
set(_newcomer_rooms knowledge reasoner agent sim harness)
set(_all_built TRUE)
foreach(room IN LISTS _newcomer_rooms)
  if(NOT room IN_LIST AIRET_BUILT_ROOMS)
    set(_all_built FALSE)
  endif()
endforeach()
if(_all_built)
  target_sources(test_app PRIVATE test_newcomer_checks.cpp test_worked_example.cpp)
  target_link_libraries(test_app PRIVATE nlohmann_json::nlohmann_json)
  # The commands the README and docs/ show (tests/docs/check_docs.py).
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/docs ${CMAKE_BINARY_DIR}/tests/docs)
endif()

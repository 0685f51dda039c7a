# The test kit: what benchmarks, scale tests and the `airet bench` subcommands share, kept out of
# the rooms' libraries and not installed: one timer (wall, thread CPU, process CPU), latency
# percentiles with the machine's name, and the generated stores.
add_library(airet_testkit STATIC timer.cpp latency.cpp synthetic_triples.cpp synthetic_store.cpp)
add_library(airet::testkit ALIAS airet_testkit)
target_include_directories(airet_testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(airet_testkit PUBLIC nlohmann_json::nlohmann_json
                                    PRIVATE fmt::fmt airet_build_flags)

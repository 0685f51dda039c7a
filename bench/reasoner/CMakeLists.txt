add_executable(bench_reasoner bench_reasoner.cpp)
target_link_libraries(bench_reasoner PRIVATE airet::reasoner airet::knowledge airet::testkit benchmark::benchmark
                                             airet_build_flags)
target_compile_definitions(bench_reasoner PRIVATE AIRET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

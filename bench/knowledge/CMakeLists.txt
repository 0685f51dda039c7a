add_executable(bench_knowledge bench_knowledge.cpp)
target_link_libraries(bench_knowledge PRIVATE airet::knowledge airet::testkit benchmark::benchmark airet_build_flags)
target_compile_definitions(bench_knowledge PRIVATE AIRET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

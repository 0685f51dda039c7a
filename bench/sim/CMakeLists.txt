add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE airet::sim benchmark::benchmark airet_build_flags)
target_compile_definitions(bench_sim PRIVATE AIRET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

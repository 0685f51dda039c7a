add_executable(bench_inference bench_inference.cpp)
target_link_libraries(bench_inference PRIVATE airet::inference benchmark::benchmark airet_build_flags)

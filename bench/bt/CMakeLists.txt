add_executable(bench_bt bench_bt.cpp)
target_link_libraries(bench_bt PRIVATE airet::bt benchmark::benchmark airet_build_flags)

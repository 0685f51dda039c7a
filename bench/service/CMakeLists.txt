# bench_airetd: a bounded loopback load on airetd (docs/service.md, "Measured").
add_executable(bench_airetd bench_airetd.cpp)
target_link_libraries(bench_airetd PRIVATE airet::service nlohmann_json::nlohmann_json fmt::fmt
                                           airet_build_flags)
target_compile_definitions(bench_airetd PRIVATE AIRETD="$<TARGET_FILE:airetd>"
                                                AIRET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_airetd airetd)
# GCC 12's false positive on Asio's coroutine frame allocator (see src/service/CMakeLists.txt).
set_source_files_properties(bench_airetd.cpp PROPERTIES COMPILE_OPTIONS -Wno-mismatched-new-delete)

# The request decoder needs no room: its one source is compiled in, so `make fuzz` stays small.
airet_add_fuzzer(service_request fuzz_service_request.cpp DEPS nlohmann_json::nlohmann_json)
target_sources(fuzz_service_request PRIVATE ${PROJECT_SOURCE_DIR}/src/service/request.cpp)
target_include_directories(fuzz_service_request PRIVATE ${PROJECT_SOURCE_DIR}/include)

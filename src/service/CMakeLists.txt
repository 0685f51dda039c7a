# The service room: airetd's API over the knowledge base and the reasoner (service.cpp), its HTTP
# front on Boost.Beast (server.cpp), the request decoder, events, metrics, tokens, configuration
# and a client. Boost.Asio/Beast are header-only; OpenSSL's libcrypto hashes and compares tokens.
find_package(Boost 1.74 REQUIRED)
airet_add_room(service
  SOURCES request.cpp events.cpp metrics.cpp service.cpp tokens.cpp server.cpp config.cpp
          client.cpp missions.cpp
  DEPS airet::knowledge airet::reasoner airet::inference airet::harness nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt yaml-cpp ssl crypto)

add_executable(airetd airetd/main.cpp ${PROJECT_SOURCE_DIR}/src/app/json_error.cpp
                      ${PROJECT_SOURCE_DIR}/src/app/data_dir.cpp)
target_include_directories(airetd PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
target_link_libraries(airetd PRIVATE airet::service CLI11::CLI11 airet_build_flags)
install(TARGETS airetd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# GCC 12 sees Asio's coroutine frame allocator (operator new/delete of awaitable_frame_base,
# inlined into our coroutines) as mismatched: a known false positive of -Wmismatched-new-delete.
set_source_files_properties(server.cpp PROPERTIES COMPILE_OPTIONS -Wno-mismatched-new-delete)

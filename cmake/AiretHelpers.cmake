# Shared build settings and the two helpers every room uses.

add_library(airet_build_flags INTERFACE)
target_compile_options(airet_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wnon-virtual-dtor -Wold-style-cast)
if(AIRET_WERROR)
  target_compile_options(airet_build_flags INTERFACE -Werror)
endif()
if(AIRET_SANITIZE)
  set(_airet_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_compile_options(airet_build_flags INTERFACE ${_airet_san})
  target_link_options(airet_build_flags INTERFACE ${_airet_san})
endif()

# airet_add_room(NAME SOURCES a.cpp ... [DEPS target ...] [PRIVATE_DEPS target ...])
# Builds the library airet_<NAME> (alias airet::<NAME>, exported as airet::<NAME>; static or
# shared by BUILD_SHARED_LIBS) with public headers in include/. Warning flags stay private.
function(airet_add_room name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(airet_${name} ${ARG_SOURCES})
  add_library(airet::${name} ALIAS airet_${name})
  set_target_properties(airet_${name} PROPERTIES EXPORT_NAME ${name}
                                                 VERSION ${PROJECT_VERSION}
                                                 SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(airet_${name}
                             PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(airet_${name} PUBLIC ${ARG_DEPS}
                                      PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:airet_build_flags>)
  install(TARGETS airet_${name} EXPORT airetTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# airet_add_tests(ROOM SOURCES test_a.cpp ... [DEPS target ...])
# One GoogleTest executable per room (test_<ROOM>); every TEST is its own CTest case.
# Tests find repository data through AIRET_SOURCE_DIR and the CLI through AIRET_CLI.
function(airet_add_tests room)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(test_${room} ${ARG_SOURCES})
  set_target_properties(test_${room} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(test_${room} PRIVATE ${ARG_DEPS} airet_build_flags GTest::gtest GTest::gmock
                                             GTest::gtest_main)
  target_compile_definitions(test_${room} PRIVATE AIRET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  AIRET_CLI="$<TARGET_FILE:airet>")
  target_include_directories(test_${room} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_dependencies(test_${room} airet)
  gtest_discover_tests(test_${room} DISCOVERY_MODE PRE_TEST
                       PROPERTIES ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1"
                                  ENVIRONMENT_MODIFICATION "${AIRET_TEST_IMAGE_CACHE}")
endfunction()

# Fuzz builds (clang): every library is instrumented for coverage; the fuzz binaries add the driver.
if(AIRET_FUZZ)
  target_compile_options(airet_build_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(airet_build_flags INTERFACE -fsanitize=address,undefined)
endif()

# airet_add_fuzzer(NAME SOURCE [DEPS target ...]) — a libFuzzer binary build/.../fuzz/fuzz_<NAME>.
function(airet_add_fuzzer name source)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(fuzz_${name} ${source})
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS} airet_build_flags)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

cmake_minimum_required(VERSION 3.25)
project(airet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(GNUInstallDirs)
# Every build goes through ccache when it is installed (scripts/install-deps.sh installs it).
find_program(AIRET_CCACHE ccache)
if(AIRET_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${AIRET_CCACHE})
endif()

option(AIRET_WERROR "Treat compiler warnings as errors" OFF)
option(AIRET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AIRET_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
option(AIRET_BUILD_TESTS "Build the unit tests" ON)
option(AIRET_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(AIRET_BUILD_EXAMPLES "Build the tutorial programs in examples/ (run by make test)" ON)
option(BUILD_SHARED_LIBS "Build the rooms as shared libraries (versioned, with a SONAME)" OFF)
# An installed airet (and anything installed beside it) finds shared rooms relative to itself.
# Only when the rooms are shared: with static rooms there is nothing to find there, and CMake pads
# the build-tree RUNPATH with one empty entry (= the working directory) per character of the
# install RPATH, so that every start-up searched the working directory for each library.
if(NOT CMAKE_INSTALL_RPATH AND BUILD_SHARED_LIBS)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
# Rooms in dependency order. A developer may build a subset (-DAIRET_ROOMS="bt") while other
# rooms are being written; the default is all of them.
set(AIRET_ALL_ROOMS knowledge bayes reasoner inference bt skills sim agent harness service ros)
set(AIRET_ROOMS "${AIRET_ALL_ROOMS}" CACHE STRING "Rooms to build (subset of ${AIRET_ALL_ROOMS})")
# A build configured with every room before service and ros existed gets them too (ros is built
# only when ROS is found).
string(REPLACE ";" "," _airet_rooms_text "${AIRET_ROOMS}")
if(_airet_rooms_text MATCHES
   "^knowledge,bayes,reasoner,inference,bt,skills,sim,agent,harness(,ros|,service)?$")
  set(AIRET_ROOMS "${AIRET_ALL_ROOMS}" CACHE STRING "Rooms to build" FORCE)
endif()
# The harness room was split out of agent: a build configured before the split still gets it.
if("agent" IN_LIST AIRET_ROOMS AND "sim" IN_LIST AIRET_ROOMS AND NOT "harness" IN_LIST AIRET_ROOMS)
  list(APPEND AIRET_ROOMS harness)
endif()

include(cmake/AiretHelpers.cmake)
include(cmake/AiretDependencies.cmake)

if(AIRET_BUILD_TESTS)
  enable_testing()
  # Tests keep their store images in the build tree, not in the user's ~/.cache/airet
  # (docs/knowledge.md, "Image cache"): a CTest ENVIRONMENT_MODIFICATION entry.
  set(AIRET_TEST_IMAGE_CACHE "AIRET_CACHE_DIR=set:${CMAKE_BINARY_DIR}/test-image-cache")
  include(GoogleTest)
endif()

foreach(room IN LISTS AIRET_ALL_ROOMS)
  if(room IN_LIST AIRET_ROOMS AND EXISTS ${CMAKE_SOURCE_DIR}/src/${room}/CMakeLists.txt)
    add_subdirectory(src/${room})
    # ros is an adapter with its own node and tests (src/ros): the command line, the package
    # and the benchmarks stay free of ROS.
    if(NOT room STREQUAL "ros")
      list(APPEND AIRET_BUILT_ROOMS ${room})
    endif()
  endif()
endforeach()
# The test kit (one timer, latency percentiles, generated stores): benchmarks, scale tests and the
# `airet bench` subcommands share it; the rooms' libraries and the installed package do not.
add_subdirectory(tests/testkit)
add_subdirectory(src/app)
include(cmake/AiretInstall.cmake)
if(AIRET_BUILD_EXAMPLES AND "agent" IN_LIST AIRET_BUILT_ROOMS)
  add_subdirectory(examples)
endif()

if(AIRET_BUILD_TESTS)
  foreach(room IN LISTS AIRET_BUILT_ROOMS ITEMS app)
    if(EXISTS ${CMAKE_SOURCE_DIR}/tests/${room}/CMakeLists.txt)
      add_subdirectory(tests/${room})
    endif()
  endforeach()
  # The installed package is checked when the rooms the consumer links are built.
  if("reasoner" IN_LIST AIRET_BUILT_ROOMS AND "harness" IN_LIST AIRET_BUILT_ROOMS)
    add_subdirectory(tests/package)
  endif()
endif()
# The `airet` Python module (option AIRET_PYTHON, docs/python.md) and its pytest suite.
if(EXISTS ${CMAKE_SOURCE_DIR}/src/python/CMakeLists.txt)
  add_subdirectory(src/python)
endif()
if(AIRET_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(AIRET_FUZZ AND EXISTS ${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

# Libraries loaded on first use (src/deferred/deferred.hpp): raptor2 with libxml2 for RDF/XML,
# libzmq for the Groot2 monitor. A room links airet_deferred_<name> instead of the library: it
# gets the headers and a definition of each function it calls, which opens the library with
# dlopen when first called. `airet` then starts without loading some 50 shared libraries.
# -DAIRET_DEFER_LIBRARIES=OFF links them directly, as before.
option(AIRET_DEFER_LIBRARIES "Load raptor2 and libzmq on first use instead of at start-up" ON)
# A shared library none of whose symbols is used is not recorded as needed (Debian's linker
# records every -l by default).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  add_link_options(LINKER:--as-needed)
endif()

# airet_deferred_library(NAME SOURCE HEADERS_OF target... ) → airet_deferred_NAME
function(airet_deferred_library name source)
  cmake_parse_arguments(ARG "" "" "HEADERS_OF" ${ARGN})
  add_library(airet_deferred_${name} STATIC)
  if(AIRET_DEFER_LIBRARIES)
    target_sources(airet_deferred_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/deferred/${source})
    set_target_properties(airet_deferred_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
                                                            EXPORT_NAME deferred_${name})
    foreach(t IN LISTS ARG_HEADERS_OF)
      target_include_directories(airet_deferred_${name} SYSTEM PUBLIC
                                 $<BUILD_INTERFACE:$<TARGET_PROPERTY:${t},INTERFACE_INCLUDE_DIRECTORIES>>)
      target_compile_definitions(airet_deferred_${name} PUBLIC
                                 $<BUILD_INTERFACE:$<TARGET_PROPERTY:${t},INTERFACE_COMPILE_DEFINITIONS>>)
    endforeach()
    target_include_directories(airet_deferred_${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(airet_deferred_${name} PUBLIC ${CMAKE_DL_LIBS}
                                                 PRIVATE $<BUILD_INTERFACE:airet_build_flags>)
  else()
    # Nothing deferred: an empty archive that links the real libraries.
    target_sources(airet_deferred_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/deferred/none.cpp)
    set_target_properties(airet_deferred_${name} PROPERTIES EXPORT_NAME deferred_${name})
    target_link_libraries(airet_deferred_${name} PUBLIC ${ARG_HEADERS_OF})
  endif()
  install(TARGETS airet_deferred_${name} EXPORT airetTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

airet_deferred_library(rdfxml raptor2.cpp HEADERS_OF PkgConfig::RAPTOR2 PkgConfig::LIBXML2)
if(cppzmq_FOUND)
  airet_deferred_library(zmq zmq.cpp HEADERS_OF cppzmq)
endif()

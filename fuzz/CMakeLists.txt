# Fuzz targets live in fuzz/<room>/ (one CMakeLists each, using airet_add_fuzzer); seed corpora
# in fuzz/corpus/fuzz_<name>/. Run them with `make fuzz`.
foreach(room IN LISTS AIRET_BUILT_ROOMS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
# airetd's request decoder needs no room (fuzz/service compiles it in): always fuzzed.
if(NOT "service" IN_LIST AIRET_BUILT_ROOMS)
  add_subdirectory(service)
endif()

# Google Benchmark programs, one folder per room (bench/<room>/CMakeLists.txt); built into build/bench/.
# Speed goals live here and in `airet bench …`, never in timed unit tests.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
foreach(room IN LISTS AIRET_BUILT_ROOMS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()

# Docs that cannot rot: every command the pages in pages.txt show runs, and what the page says
# about it (exit status, quoted output, the options of a synopsis) is checked (check_docs.py).
# Pages that need a running airetd or rosmaster are tests of their own, so each fails alone and
# runs only when its room is built.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  set(_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py
             --airet $<TARGET_FILE:airet> --root ${PROJECT_SOURCE_DIR})
  add_test(NAME docs.commands COMMAND ${_check} --needs none)
  if(TARGET airetd)
    add_test(NAME docs.service COMMAND ${_check} --needs airetd --airetd $<TARGET_FILE:airetd>)
    set_tests_properties(docs.service PROPERTIES TIMEOUT 300)
  endif()
  # build/ros is the ros room's AIRET_ROS_PREFIX (src/ros/CMakeLists.txt).
  if(TARGET airet_ros AND AIRET_ROSMASTER)
    add_test(NAME docs.ros
             COMMAND ${_check} --needs rosmaster --airet-ros $<TARGET_FILE:airet_ros>
                     --rosmaster ${AIRET_ROSMASTER} --ros-prefix ${CMAKE_BINARY_DIR}/ros)
    set_tests_properties(docs.ros PROPERTIES TIMEOUT 300)
  endif()
endif()
foreach(_docs_test docs.commands docs.service docs.ros)
  if(TEST ${_docs_test})
    set_tests_properties(${_docs_test} PROPERTIES ENVIRONMENT_MODIFICATION "${AIRET_TEST_IMAGE_CACHE}")
  endif()
endforeach()

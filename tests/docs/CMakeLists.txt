# Docs that cannot rot: every command the pages in pages.txt show runs, and what the page says
# about it (exit status, quoted output, the options of a synopsis) is checked (check_docs.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME docs.commands
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py
                   --airet $<TARGET_FILE:airet> --root ${PROJECT_SOURCE_DIR})
endif()

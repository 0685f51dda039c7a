# The `airet` Python package (docs/python.md): a pybind11 extension `airet._core` built from the
# rooms' libraries (static ones by default) plus the pure-Python layer in python/airet (pymdp-compatible Agent,
# stubs). Importable from the build tree with PYTHONPATH=<build>/python.
#
# AIRET_PYTHON is ON by default when pybind11 and the Python headers are found, and OFF in
# sanitizer and fuzz builds: a Python host process needs libasan preloaded, CPython itself reports
# leaks to LeakSanitizer, and the code the module binds is already run under ASan by the C++ tests.
# The Debian interpreter (python3-numpy, python3-pytest are installed for it), not one earlier on
# PATH such as pyenv's; -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the airet module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
set(_airet_python_rooms knowledge bayes reasoner inference bt)
set(_airet_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND AND NOT AIRET_SANITIZE AND NOT AIRET_FUZZ)
  set(_airet_python_default ON)
endif()
foreach(room IN LISTS _airet_python_rooms)
  if(NOT room IN_LIST AIRET_BUILT_ROOMS)
    set(_airet_python_default OFF)
  endif()
endforeach()
option(AIRET_PYTHON "Build the airet Python module (needs pybind11-dev, python3-dev)"
       ${_airet_python_default})
if(NOT AIRET_PYTHON)
  message(STATUS "airet: Python module off (AIRET_PYTHON=OFF)")
  return()
endif()
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(FATAL_ERROR "AIRET_PYTHON=ON needs pybind11-dev and python3-dev (scripts/install-deps.sh)")
endif()

# The static room libraries end up inside a shared object.
foreach(room IN LISTS _airet_python_rooms)
  set_target_properties(airet_${room} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

pybind11_add_module(airet_python MODULE
  module.cpp errors.cpp arrays.cpp bind_knowledge.cpp bind_reasoner.cpp bind_inference.cpp
  bind_bt.cpp)
set(AIRET_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set_target_properties(airet_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${AIRET_PYTHON_DIR}/airet)
target_include_directories(airet_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airet_python PRIVATE airet::reasoner airet::knowledge airet::bayes
                                           airet::inference airet::bt airet_build_flags)

# The pure-Python files are copied beside the extension (re-copied when they change).
file(GLOB _airet_python_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/airet/*.py
     ${PROJECT_SOURCE_DIR}/python/airet/*.pyi ${PROJECT_SOURCE_DIR}/python/airet/py.typed)
foreach(file IN LISTS _airet_python_files)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${AIRET_PYTHON_DIR}/airet/${name} COPYONLY)
endforeach()

# cmake --install: a site-packages-style folder under the prefix.
set(AIRET_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the airet package (relative to the prefix)")
install(TARGETS airet_python LIBRARY DESTINATION ${AIRET_PYTHON_INSTALL_DIR}/airet COMPONENT python)
install(FILES ${_airet_python_files} DESTINATION ${AIRET_PYTHON_INSTALL_DIR}/airet COMPONENT python)
# With BUILD_SHARED_LIBS the extension needs the rooms' shared libraries: the python component
# installs them too (into the library folder, where the full install puts them) and the
# extension finds them there, relative to itself.
if(BUILD_SHARED_LIBS)
  foreach(room IN LISTS _airet_python_rooms)
    install(TARGETS airet_${room} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT python)
  endforeach()
  file(RELATIVE_PATH _airet_python_to_lib /${AIRET_PYTHON_INSTALL_DIR}/airet /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(airet_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_airet_python_to_lib}")
endif()

if(AIRET_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${CMAKE_BINARY_DIR}/tests/python)
endif()

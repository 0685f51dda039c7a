# pytest files, one CTest case each. Without pytest the case fails ("No module named pytest"):
# it never skips silently. The module and the airet CLI are built first.
set(_airet_pytests test_knowledge.py test_reasoner.py test_agent_tmaze.py test_agent_errors.py
                   test_agent_learning.py test_agent_threads.py test_agent_rng.py test_agent_mmp.py test_golden.py test_bt.py test_install.py)
foreach(file IN LISTS _airet_pytests)
  get_filename_component(name ${file} NAME_WE)
  string(REPLACE "test_" "" name ${name})
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  set_tests_properties(python.${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${AIRET_PYTHON_DIR};AIRET_SOURCE_DIR=${PROJECT_SOURCE_DIR};AIRET_CLI=$<TARGET_FILE:airet>;AIRET_BUILD_DIR=${CMAKE_BINARY_DIR};AIRET_PYTHON_INSTALL_DIR=${AIRET_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1"
    ENVIRONMENT_MODIFICATION "${AIRET_TEST_IMAGE_CACHE}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE _airet_pytest_missing
                OUTPUT_QUIET ERROR_QUIET)
if(_airet_pytest_missing)
  message(WARNING "python3-pytest or python3-numpy is missing: the python.* tests will fail "
                  "(scripts/install-deps.sh installs them)")
endif()

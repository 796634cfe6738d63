# The Python module's tests (pytest), run by ctest with the build tree's module on PYTHONPATH.
# Included from the top-level CMakeLists.txt inside the test section (AUVTUNE_BUILD_PYTHON).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE AUVTUNE_HAS_PYTEST OUTPUT_QUIET ERROR_QUIET)
if(NOT AUVTUNE_HAS_PYTEST EQUAL 0)
  message(WARNING "${Python3_EXECUTABLE} lacks pytest (apt-get install python3-pytest): the Python module's tests are not registered")
  return()
endif()
set(AUVTUNE_PYTHON_TEST_ENV
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "AUVTUNE_BINARY=$<TARGET_FILE:auvtune>"
  "AUVTUNE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME python_module
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
set_tests_properties(python_module PROPERTIES ENVIRONMENT "${AUVTUNE_PYTHON_TEST_ENV}" TIMEOUT 600)

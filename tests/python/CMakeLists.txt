# The pytest suite: each tests/python/test_<name>.py is the ctest case python.<name>, run by the
# interpreter the module is built for (Python3_EXECUTABLE) with the module on PYTHONPATH and
# the greenpack binary in GREENPACK_BINARY. Needs numpy, h5py and pytest in that interpreter
# (scripts/install-deps.sh); the cases that import the module run only when it is built.
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "greenpack: no Python interpreter, the pytest suite is skipped")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy, h5py"
                RESULT_VARIABLE greenpack_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(greenpack_pytest_missing)
  message(STATUS "greenpack: ${Python3_EXECUTABLE} lacks pytest, numpy or h5py, the pytest suite is skipped")
  return()
endif()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/scratch)  # pytest makes --basetemp, not its parent
file(GLOB cases ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(case ${cases})
  get_filename_component(stem ${case} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${stem})
  file(STRINGS ${case} needs_module REGEX "^import greenpack|^from greenpack")
  if(needs_module AND NOT GREENPACK_BUILD_PYTHON)
    continue()
  endif()
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/scratch/${name} ${case})
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "GREENPACK_BINARY=$<TARGET_FILE:greenpack>;PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endforeach()

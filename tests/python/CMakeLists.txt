# The Python module's tests (docs/python.md), unittest files run by /usr/bin/python3 against
# build/python and build/privmap: each compares the module with the command line on the same
# files. One ctest per file: `ctest -R python.` runs them all.
file(GLOB PRIVMAP_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test IN LISTS PRIVMAP_PYTHON_TESTS)
  get_filename_component(name ${test} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m unittest -v test_${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES
    LABELS python
    TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;PRIVMAP_CLI=$<TARGET_FILE:privmap>;PRIVMAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()

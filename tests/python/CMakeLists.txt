# pytest suites of the Python module, one ctest entry per file, run from the project root with
# the build tree's package on PYTHONPATH and the evoball executable in EVOBALL_BIN.
if(NOT EVOBALL_PYTHON_BUILT)
  return()
endif()
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(t ${python_tests})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;EVOBALL_BIN=$<TARGET_FILE:evoball>;EVOBALL_SOURCE_DIR=${PROJECT_SOURCE_DIR};LP_NUM_THREADS=0;PYTHONDONTWRITEBYTECODE=1;EVOBALL_BINARY_DIR=${PROJECT_BINARY_DIR};EVOBALL_PYTHON_SITE=${CMAKE_INSTALL_PREFIX}/${EVOBALL_PYTHON_INSTALL_DIR}")
endforeach()

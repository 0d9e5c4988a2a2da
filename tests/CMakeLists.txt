# evoball_test(NAME SOURCES files... LIBS targets...): one gtest binary, discovered by ctest.
# tests run from the project root so that configs/, data/, assets/ and ../shared resolve.
function(evoball_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  evoball_target_options(${name})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/*.h
  target_compile_definitions(${name} PRIVATE EVOBALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             EVOBALL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "EVOBALL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# the interpreter of the script tests (layering, install, docs), before the layers' folders use it
find_package(Python3 COMPONENTS Interpreter REQUIRED)
foreach(layer core gp world sim/lut sim/bullet sim render vision tasks config io app report dist cli
              python bench/support)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# the include graph of src/ against src/layers.txt (docs/architecture.md), and the checker itself
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py
                               --root ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py --self-test)

# the docs as a user types them: every shell block of README.md and docs/**/*.md runs, in order
# per doc, in a scratch copy of the tree with the built evoball first on PATH and GP runs capped
# at EVOBALL_MAX_GENERATIONS=2 (tests/docs/docs_commands_test.py says how). One test per doc
# with shell blocks; docs.code_blocks fails on a code block without a language.
set(docs_test ${PROJECT_SOURCE_DIR}/tests/docs/docs_commands_test.py)
file(GLOB_RECURSE doc_files CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(doc README.md ${doc_files})
  file(STRINGS ${PROJECT_SOURCE_DIR}/${doc} shell_fences REGEX "^[ ]*```(sh|bash|shell|console)[ ]*$")
  if(NOT shell_fences)
    continue()
  endif()
  string(REGEX REPLACE "\\.md$" "" name ${doc})
  string(REGEX REPLACE "^docs/" "" name ${name})
  string(REPLACE "/" "." name ${name})
  add_test(NAME docs.${name}
           COMMAND ${Python3_EXECUTABLE} ${docs_test} --root ${PROJECT_SOURCE_DIR}
                   --bin $<TARGET_FILE_DIR:evoball> --build ${PROJECT_BINARY_DIR} --doc ${doc})
  set_tests_properties(docs.${name} PROPERTIES LABELS docs)
  if(EVOBALL_SANITIZE OR EVOBALL_TSAN)
    # a doc's studies run 5 to 20 times slower under a sanitizer (chapter7-sensors' miniature
    # study: 20 s in the release build, 394 s under TSan at a load average of 5 to 7, and past
    # tools/test's 1,500 s default when the suite ran beside other builds)
    set_tests_properties(docs.${name} PROPERTIES TIMEOUT 5400)
  endif()
  if(doc STREQUAL "docs/python.md" AND NOT EVOBALL_PYTHON_BUILT)
    # its blocks import the module, which this build does not make (a sanitizer build cannot be
    # loaded by python3, or pybind11 is missing): ctest lists the test as not run, not passed
    set_tests_properties(docs.${name} PROPERTIES DISABLED TRUE)
  endif()
endforeach()
add_test(NAME docs.code_blocks COMMAND ${Python3_EXECUTABLE} ${docs_test}
                                       --root ${PROJECT_SOURCE_DIR} --list)
add_test(NAME docs.self_test COMMAND ${Python3_EXECUTABLE} ${docs_test} --self-test)
set_tests_properties(docs.code_blocks docs.self_test PROPERTIES LABELS docs)

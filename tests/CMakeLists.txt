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

foreach(layer core gp world sim/lut sim/bullet sim render vision tasks config io app report dist cli
              python bench/support)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# the include graph of src/ against src/layers.txt (docs/architecture.md), and the checker itself
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py
                               --root ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py --self-test)

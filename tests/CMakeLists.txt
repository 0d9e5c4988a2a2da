# evoball_test(NAME SOURCES files... LIBS targets...): one gtest binary, discovered by ctest.
# tests run from the project root so that configs/, data/, assets/ and ../shared resolve.
function(evoball_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  evoball_target_options(${name})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE EVOBALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             EVOBALL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "EVOBALL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

foreach(layer core gp world sim/lut sim/bullet sim render vision tasks io dist cli python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

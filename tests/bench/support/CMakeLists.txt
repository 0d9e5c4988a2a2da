# the benchmark scaffolding (bench/support): the plain scene and its reactive controller.
file(GLOB bench_support_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(bench_support_tests)
  evoball_test(bench_support_test SOURCES ${bench_support_tests}
               LIBS evoball_bench_support evoball_tasks evoball_sim_bullet evoball_world evoball_core)
endif()

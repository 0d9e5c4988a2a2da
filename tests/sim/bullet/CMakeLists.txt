file(GLOB sim_bullet_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(sim_bullet_tests)
  # PkgConfig::BULLET for bullet_alloc_test.cc, which counts Bullet's own allocations.
  evoball_test(sim_bullet_test SOURCES ${sim_bullet_tests}
               LIBS evoball_bench_support evoball_sim_bullet evoball_sim_lut evoball_world evoball_core PkgConfig::BULLET)
endif()

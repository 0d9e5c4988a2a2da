# the MPI tests launch `mpirun ... evoball`, so they need the binary built first.
file(GLOB dist_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
evoball_test(dist_test SOURCES ${dist_tests}
             LIBS evoball_dist evoball_report evoball_app evoball_io evoball_config evoball_tasks evoball_gp evoball_core)
add_dependencies(dist_test evoball)
if(EVOBALL_WITH_MPI)
  target_compile_definitions(dist_test PRIVATE EVOBALL_HAVE_MPI=1)
endif()

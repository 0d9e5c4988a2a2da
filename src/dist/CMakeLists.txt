# dist: MPI island evolution and sweeps (docs/mpi.md). Optional: without MPI the session throws a
# clear InputError and everything else builds and passes as before.
evoball_glob_layer(dist ${CMAKE_CURRENT_SOURCE_DIR}
                   LIBS evoball_app evoball_io evoball_config evoball_tasks evoball_gp evoball_core fmt::fmt)
if(EVOBALL_WITH_MPI)
  target_compile_definitions(evoball_dist PRIVATE EVOBALL_HAVE_MPI=1)
  target_link_libraries(evoball_dist PRIVATE MPI::MPI_CXX)
endif()
if(EVOBALL_SANITIZE)
  # the sanitizer build's dlclose (mpi_session.cc) must be the one shared libraries call
  target_link_options(evoball_dist INTERFACE "LINKER:--export-dynamic-symbol=dlclose")
endif()

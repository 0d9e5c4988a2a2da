file(GLOB tasks_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(tasks_tests)
  evoball_test(tasks_test SOURCES ${tasks_tests} LIBS evoball_report evoball_app evoball_io evoball_config evoball_tasks evoball_vision evoball_render evoball_sim_bullet evoball_sim_lut evoball_gp evoball_world evoball_core)
endif()

file(GLOB app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
evoball_test(app_test SOURCES ${app_tests}
             LIBS evoball_app evoball_io evoball_config evoball_tasks evoball_vision evoball_render
                  evoball_sim_bullet evoball_sim_lut evoball_world evoball_gp evoball_core)

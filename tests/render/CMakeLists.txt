file(GLOB render_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# the ray caster's agreement test also runs the trained sensors (vision, read by io)
list(REMOVE_ITEM render_tests ${CMAKE_CURRENT_SOURCE_DIR}/raycast_agreement_test.cc)
if(render_tests)
  evoball_test(render_test SOURCES ${render_tests} LIBS evoball_render evoball_world evoball_core)
endif()
evoball_test(raycast_agreement_test SOURCES raycast_agreement_test.cc
             LIBS evoball_io evoball_vision evoball_render evoball_gp evoball_world evoball_core)

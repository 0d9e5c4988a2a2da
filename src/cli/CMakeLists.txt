# the evoball executable: main.cc plus every cmd_*.cc (each registers its own sub-command).
set(build_info ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc)
add_custom_target(evoball_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${build_info}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info} COMMENT "" VERBATIM)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/cli_*.cc)
set(cli_libs evoball_bench_support evoball_dist evoball_report evoball_app evoball_io evoball_config
             evoball_tasks evoball_vision evoball_render evoball_sim_bullet evoball_sim_lut
             evoball_world evoball_gp evoball_core CLI11::CLI11 fmt::fmt spdlog::spdlog
             nlohmann_json::nlohmann_json)
# the commands as objects (not a static library: they register themselves from static
# initialisers, which a linker would drop), linked into evoball and the argv fuzz target.
add_library(evoball_cli_commands OBJECT ${cli_sources} ${build_info})
add_dependencies(evoball_cli_commands evoball_build_info)
evoball_target_options(evoball_cli_commands)
target_link_libraries(evoball_cli_commands PUBLIC ${cli_libs})
add_executable(evoball main.cc)
evoball_target_options(evoball)
target_link_libraries(evoball PRIVATE evoball_cli_commands ${cli_libs})
# `cmake --install build/ci`: the executable to <prefix>/bin (/usr/local/bin by default)
install(TARGETS evoball RUNTIME DESTINATION bin COMPONENT evoball)

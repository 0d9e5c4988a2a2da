# libFuzzer targets (docs/fuzzing.md): one executable fuzz_NAME per NAME_fuzz.cc,
# linked with the libraries up to io (fuzz_cli: with the evoball commands of src/cli too);
# fuzz_make_seeds writes the seeds no shipped file provides.
# tools/fuzz builds them with the `fuzz` preset (target fuzz_all) and runs each.
set(fuzz_libs evoball_io evoball_config evoball_tasks evoball_vision evoball_render
              evoball_sim_bullet evoball_sim_lut evoball_world evoball_gp evoball_core yaml-cpp
              fmt::fmt)
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cc)
set(fuzz_targets fuzz_make_seeds)
add_executable(fuzz_make_seeds make_seeds.cc)
foreach(source ${fuzz_sources})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${stem})
  add_executable(fuzz_${name} ${source})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND fuzz_targets fuzz_${name})
endforeach()
foreach(target ${fuzz_targets})
  evoball_target_options(${target})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})  # "fuzz/..." headers
  target_link_libraries(${target} PRIVATE ${fuzz_libs})
endforeach()
target_link_libraries(fuzz_cli PRIVATE evoball_cli_commands)
add_custom_target(fuzz_all DEPENDS ${fuzz_targets})

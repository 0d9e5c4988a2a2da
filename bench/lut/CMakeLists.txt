# lut backend speed: control steps per second, one core (docs/lut.md, "Speed").
evoball_bench(bench_lut SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_lut.cc
              LIBS evoball_bench_support evoball_report evoball_app evoball_io evoball_config
                   evoball_sim_lut evoball_world evoball_core)

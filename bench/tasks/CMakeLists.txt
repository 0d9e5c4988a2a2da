# Robot-task speed on one core (docs/experiments.md, "Speed").
evoball_bench(bench_tasks SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_tasks.cc
              LIBS evoball_bench_support evoball_report evoball_app evoball_io evoball_config
                   evoball_tasks evoball_sim_lut evoball_world evoball_gp evoball_core)

# evoball_bench_support: the fixed, seeded workloads and scenes that the benchmarks (bench/), the
# `evoball bench ...` commands (src/cli) and the tests share. Not a product layer: nothing under
# src/ links it except the cli executable. Built whatever EVOBALL_BUILD_BENCH/TESTS say, because
# the cli needs it; headers are included as "bench/support/<file>.h".
evoball_glob_layer(bench_support ${CMAKE_CURRENT_SOURCE_DIR}
                   LIBS evoball_core evoball_gp evoball_world evoball_sim_bullet evoball_tasks)
target_include_directories(evoball_bench_support PUBLIC ${PROJECT_SOURCE_DIR})

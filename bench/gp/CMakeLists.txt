evoball_bench(gp_bench SOURCES gp_bench.cc LIBS evoball_bench_support evoball_gp evoball_core)

# Virtual-sensor costs: dataset images/s, seconds per trained sensor, sensor
# evaluations/s (docs/vision.md, "Speed").
evoball_bench(vision_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/vision_bench.cc
              LIBS evoball_report evoball_app evoball_io evoball_config evoball_vision evoball_render evoball_gp evoball_world evoball_core)

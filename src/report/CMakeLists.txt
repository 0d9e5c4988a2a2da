# report: self-contained HTML pages (replay viewer, run and study reports) and transfer summaries.
evoball_glob_layer(report ${CMAKE_CURRENT_SOURCE_DIR}
                   LIBS evoball_io evoball_config evoball_core evoball_gp evoball_world
                        evoball_render evoball_tasks fmt::fmt nlohmann_json::nlohmann_json)

evoball_glob_layer(io ${CMAKE_CURRENT_SOURCE_DIR}
                   LIBS evoball_core evoball_gp evoball_world evoball_sim_lut evoball_sim_bullet
                        evoball_render evoball_vision evoball_tasks
                        yaml-cpp fmt::fmt nlohmann_json::nlohmann_json opencv::core opencv::imgcodecs)
# shipped tables, sensors and assets are found from any working directory (io::ResolveProjectPath)
set_source_files_properties(files.cc PROPERTIES
                            COMPILE_DEFINITIONS "EVOBALL_PROJECT_DIR=\"${PROJECT_SOURCE_DIR}\"")

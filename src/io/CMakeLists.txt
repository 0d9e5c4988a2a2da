# io: file formats (tables, sensor files, sensor tables, trajectories, datasets, checkpoints, the
# run folder, images). YAML file formats are read with config's strict reader.
evoball_glob_layer(io ${CMAKE_CURRENT_SOURCE_DIR}
                   LIBS evoball_config evoball_core evoball_gp evoball_world evoball_render
                        evoball_vision evoball_tasks
                        yaml-cpp fmt::fmt nlohmann_json::nlohmann_json opencv::core
                        opencv::imgcodecs)

# app: the composition root: experiments built from configs (backends, models, sensors, tasks).
evoball_glob_layer(app ${CMAKE_CURRENT_SOURCE_DIR}
                   LIBS evoball_io evoball_config evoball_core evoball_gp evoball_world
                        evoball_sim_lut evoball_sim_bullet evoball_render evoball_vision
                        evoball_tasks fmt::fmt)

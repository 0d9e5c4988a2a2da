# GL headers stay inside this folder. libOSMesa and libEGL are loaded at run time (dlopen) and
# every GL entry point is resolved from them, so nothing links -lGL (which would make every GL call
# a no-op with OSMesa) or -lEGL, and a machine without them gets a clear message instead of a
# loader error. Headers from osmesa.pc (GL/osmesa.h, GL/gl.h); EGL needs no header.
evoball_glob_layer(render ${CMAKE_CURRENT_SOURCE_DIR} LIBS evoball_core evoball_world ${CMAKE_DL_LIBS})
target_include_directories(evoball_render PRIVATE ${OSMESA_INCLUDE_DIRS})

# The Python module `evoball` (docs/python.md): the compiled core evoball._core (pybind11) plus
# the pure-Python package files, assembled in ${PROJECT_BINARY_DIR}/python/evoball so that
# PYTHONPATH=build/<preset>/python imports it from the build tree; `cmake --install` puts the
# package into the interpreter's site-packages (EVOBALL_PYTHON_INSTALL_DIR).
set(EVOBALL_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/evoball)
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
pybind11_add_module(evoball_python MODULE NO_EXTRAS ${python_sources})  # no LTO: links in seconds
evoball_target_options(evoball_python)
target_compile_definitions(evoball_python PRIVATE EVOBALL_VERSION="${PROJECT_VERSION}")
target_link_libraries(evoball_python PRIVATE evoball_report evoball_app evoball_io evoball_config evoball_tasks evoball_vision evoball_render
                      evoball_sim_bullet evoball_sim_lut evoball_world evoball_gp evoball_core)
set_target_properties(evoball_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${EVOBALL_PYTHON_PACKAGE_DIR})
# the pure-Python files, copied beside the extension at build time.
file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/evoball/*.py)
set(copied)
foreach(f ${python_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${EVOBALL_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${EVOBALL_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND copied ${EVOBALL_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(evoball_python_files ALL DEPENDS ${copied})
add_dependencies(evoball_python evoball_python_files)

install(TARGETS evoball_python LIBRARY DESTINATION ${EVOBALL_PYTHON_INSTALL_DIR}/evoball)
install(FILES ${python_files} DESTINATION ${EVOBALL_PYTHON_INSTALL_DIR}/evoball)

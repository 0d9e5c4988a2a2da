# report: self-contained HTML pages (replay viewer, run and study reports), transfer summaries and
# dataset cards. It never renders: camera frames come as data (vision/replay_frames.h).
evoball_glob_layer(report ${CMAKE_CURRENT_SOURCE_DIR}
                   LIBS evoball_io evoball_config evoball_core evoball_gp evoball_world
                        evoball_vision evoball_tasks fmt::fmt nlohmann_json::nlohmann_json)

# The pages' CSS and JavaScript are real files under assets/web/, embedded at build time: each is
# read into a raw string literal of a generated source (web_assets.h declares them). Editing an
# asset re-runs the configure step, which rewrites the generated source and rebuilds it.
set(web_dir ${PROJECT_SOURCE_DIR}/assets/web)
set(web_assets page.css replay_viewer.css replay_viewer.js)
foreach(asset IN LISTS web_assets)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${web_dir}/${asset})
  file(READ ${web_dir}/${asset} content)
  string(FIND "${content}" ")evoball_asset\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${web_dir}/${asset} contains the raw-string delimiter )evoball_asset\"")
  endif()
  string(MAKE_C_IDENTIFIER ${asset} id)
  set(EVOBALL_ASSET_${id} "${content}")
endforeach()
configure_file(web_assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc @ONLY)
target_sources(evoball_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc)

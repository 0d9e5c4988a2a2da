#pragma once
/// @file The CSS and JavaScript of the HTML pages: the files under assets/web/, embedded at build
/// time (src/report/CMakeLists.txt generates their definitions).

#include <string_view>

namespace evoball::report {

/// assets/web/page.css: the base style of every page (body, headings, tables, code).
extern const std::string_view kPageCss;
/// assets/web/replay_viewer.css: the replay viewer's controls, panels and readouts.
extern const std::string_view kReplayViewerCss;
/// assets/web/replay_viewer.js: the viewer's script; reads the JSON data element and draws.
extern const std::string_view kReplayViewerJs;

}  // namespace evoball::report

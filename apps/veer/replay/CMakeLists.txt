# veer_replay_html: writes replays (docs/replay-format.md): veer shapes and hulls as replay JSON
# (replay_json.hpp) and a replay as one self-contained HTML page (replay_html.hpp). The
# viewer (viewer/dist/viewer.js, committed, and viewer/page.html) is compiled in, so the veer
# binary writes replays offline and building it never needs npm.
find_package(nlohmann_json REQUIRED)

set(viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_viewer.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_cpp}
          "-DFILES=viewer_js=${viewer_dir}/dist/viewer.js|page_template=${viewer_dir}/page.html"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  DEPENDS ${viewer_dir}/dist/viewer.js ${viewer_dir}/page.html ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  COMMENT "Embedding the replay viewer"
  VERBATIM)

add_library(veer_replay_html STATIC replay_html.cpp replay_json.cpp ${embedded_cpp})
target_include_directories(veer_replay_html PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(veer_replay_html PUBLIC veer::geometry nlohmann_json::nlohmann_json)
veer_target_defaults(veer_replay_html)
target_link_libraries(veer PRIVATE veer_replay_html)

# The HTML replay: rendering into a page (unit tests) and the page itself in headless Chromium.
if(NOT TARGET veer_replay_html)
  return()
endif()
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)

add_library(veer_sample_replay_lib STATIC sample_replay.cpp)
target_link_libraries(veer_sample_replay_lib PUBLIC nlohmann_json::nlohmann_json veer::perception veer_replay_html)
veer_target_defaults(veer_sample_replay_lib)

veer_add_test(replay_html_test SOURCES replay_html_test.cpp replay_json_test.cpp DEPS veer_replay_html veer_sample_replay_lib)

veer_add_executable(veer_sample_replay SOURCES make_sample_html.cpp DEPS veer_replay_html veer_sample_replay_lib)
veer_add_executable(veer_png_stats SOURCES png_stats.cpp DEPS PNG::PNG)

# The page in a real browser (headless Chromium, software WebGL); the screenshot stays in
# build/<preset>/tests/viewer/chromium/replay.png for a person to look at.
add_test(NAME viewer.chromium
         COMMAND ${CMAKE_COMMAND} -DSAMPLE=$<TARGET_FILE:veer_sample_replay> -DPNG_STATS=$<TARGET_FILE:veer_png_stats>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/chromium -P ${CMAKE_CURRENT_SOURCE_DIR}/run_chromium.cmake)
set_tests_properties(viewer.chromium PROPERTIES SKIP_REGULAR_EXPRESSION "VEER_TEST_SKIPPED" TIMEOUT 300)

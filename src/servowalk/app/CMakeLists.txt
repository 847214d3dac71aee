find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The replay viewer's script (viewer/: three.js and the viewer, from npm's packages that
# scripts/setup.sh installs) bundled by esbuild at build time and linked into the binary.
set(SERVOWALK_VIEWER_BUNDLE "${CMAKE_BINARY_DIR}/viewer/replay.js")
set(viewer_dir "${PROJECT_SOURCE_DIR}/viewer")
if(SERVOWALK_BUILD_VIEWER)
  find_program(SERVOWALK_NODE node)
  if(NOT SERVOWALK_NODE OR NOT EXISTS "${viewer_dir}/node_modules/esbuild")
    message(FATAL_ERROR "the replay viewer needs Node.js and viewer/'s npm packages: run "
                        "`npm ci --prefix viewer` (scripts/setup.sh does), or configure with "
                        "-DSERVOWALK_BUILD_VIEWER=OFF")
  endif()
  file(GLOB viewer_sources CONFIGURE_DEPENDS "${viewer_dir}/src/*.js")
  add_custom_command(
    OUTPUT "${SERVOWALK_VIEWER_BUNDLE}"
    COMMAND "${SERVOWALK_NODE}" "${viewer_dir}/build.mjs" "${SERVOWALK_VIEWER_BUNDLE}"
    DEPENDS "${viewer_dir}/build.mjs" "${viewer_dir}/package-lock.json" ${viewer_sources}
    WORKING_DIRECTORY "${viewer_dir}"
    COMMENT "Bundling the replay viewer"
    VERBATIM)
else()
  # Without the viewer the bundle is empty and `servowalk view` says so.
  file(WRITE "${SERVOWALK_VIEWER_BUNDLE}" "")
endif()
configure_file(replay_script.S.in "${CMAKE_CURRENT_BINARY_DIR}/replay_script.S" @ONLY)
set_source_files_properties("${CMAKE_CURRENT_BINARY_DIR}/replay_script.S" PROPERTIES
                            OBJECT_DEPENDS "${SERVOWALK_VIEWER_BUNDLE}")
set_source_files_properties("${SERVOWALK_VIEWER_BUNDLE}" PROPERTIES HEADER_FILE_ONLY ON)

add_library(servowalk_app STATIC
  scenario.cpp
  run_metrics.cpp
  run_log.cpp
  summary.cpp
  json_file.cpp
  reference_plan.cpp
  walk_script.cpp
  model_error.cpp
  log_columns.cpp
  run_grader.cpp
  visual_world.cpp
  visual_grader.cpp
  control_loop.cpp
  scenario_runner.cpp
  walk_metrics.cpp
  yaml_pose.cpp
  visual_scenario.cpp
  campaign.cpp
  campaign_runner.cpp
  run_recorder.cpp
  command_line.cpp
  log_table.cpp
  replay_scene.cpp
  replay_footsteps.cpp
  replay_page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/replay_script.S
  ${SERVOWALK_VIEWER_BUNDLE}
)
target_link_libraries(servowalk_app PUBLIC servowalk_perception servowalk_sim servowalk_control
                                           servowalk_config Threads::Threads
                                           nlohmann_json::nlohmann_json
                                    PRIVATE CLI11::CLI11)

add_executable(servowalk main.cpp)
target_link_libraries(servowalk PRIVATE servowalk_app)

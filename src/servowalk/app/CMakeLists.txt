find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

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
)
target_link_libraries(servowalk_app PUBLIC servowalk_perception servowalk_sim servowalk_control
                                           servowalk_config Threads::Threads
                                           nlohmann_json::nlohmann_json
                                    PRIVATE CLI11::CLI11)

add_executable(servowalk main.cpp)
target_link_libraries(servowalk PRIVATE servowalk_app)

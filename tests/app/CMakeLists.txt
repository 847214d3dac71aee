find_package(nlohmann_json 3 REQUIRED)

servowalk_add_test(app_cli_test SOURCES cli_test.cpp
  LIBS servowalk_app servowalk_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(app_cli_test PRIVATE SERVOWALK_BINARY="$<TARGET_FILE:servowalk>")
add_dependencies(app_cli_test servowalk)

servowalk_add_test(app_test SOURCES scenario_test.cpp run_metrics_test.cpp reference_plan_test.cpp
  log_columns_test.cpp model_error_test.cpp replay_test.cpp
  LIBS servowalk_app servowalk_test_files)

servowalk_add_test(app_visual_test SOURCES visual_scenario_test.cpp estimation_test.cpp
  LIBS servowalk_app servowalk_test_files)

servowalk_add_test(app_campaign_test SOURCES campaign_test.cpp
  LIBS servowalk_app servowalk_test_files)
target_compile_definitions(app_campaign_test PRIVATE SERVOWALK_BINARY="$<TARGET_FILE:servowalk>")
add_dependencies(app_campaign_test servowalk)

servowalk_add_test(app_loop_allocation_test SOURCES loop_allocation_test.cpp
  LIBS servowalk_app servowalk_test_support servowalk_test_files)

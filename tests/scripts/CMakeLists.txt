# scripts/plot_run.py on a short stand run of the servowalk binary and on a synthetic
# visual-servoing log (plot_run_test.sh).
add_test(NAME plot_run
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/plot_run_test.sh" "$<TARGET_FILE:servowalk>"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(plot_run PROPERTIES TIMEOUT 300)

# scripts/compare_bench.py on two fake benchmark binaries whose times drift together
# (compare_bench_test.sh).
add_test(NAME compare_bench
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/compare_bench_test.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(compare_bench PROPERTIES TIMEOUT 120)

# Each robot's generate.py reproduces its committed URDF, meshes and module
# (robot_generators_test.sh).
add_test(NAME robot_generators
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/robot_generators_test.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(robot_generators PROPERTIES TIMEOUT 120)

# scripts/slurm_campaign.sh on a one-machine Slurm the test starts and stops itself: a 4-run
# campaign in 2 shards, merged, equals a local run (slurm_campaign_test.sh). It runs two shards
# at once, then the local run with --jobs 2.
add_test(NAME slurm_campaign
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign_test.sh" "$<TARGET_FILE:servowalk>"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(slurm_campaign PROPERTIES TIMEOUT 300 PROCESSORS 2)

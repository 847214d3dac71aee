servowalk_add_test(control_test
  SOURCES closed_loop.cpp walking_bridge_test.cpp coupling_supervisor_test.cpp
          visual_walking_controller_test.cpp floating_base_estimator_test.cpp
          wrench_distribution_test.cpp stabilizer_test.cpp gait_average_test.cpp head_scan_test.cpp
  LIBS servowalk_control servowalk_test_files)
servowalk_add_test(control_allocation_test SOURCES closed_loop.cpp allocation_test.cpp
  LIBS servowalk_control servowalk_test_support)

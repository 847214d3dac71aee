servowalk_add_test(perception_ground_truth_test
  SOURCES ground_truth_test.cpp observation_schedule_test.cpp tagged_target_test.cpp
  LIBS servowalk_perception)
servowalk_add_test(perception_image_test
  SOURCES image_perception_test.cpp offscreen_renderer_test.cpp
  LIBS servowalk_perception)
servowalk_add_test(perception_worker_test
  SOURCES detection_worker_test.cpp
  LIBS servowalk_perception servowalk_test_support)

servowalk_add_test(vision_interaction_test SOURCES interaction_matrix_test.cpp
                   LIBS servowalk_vision servowalk_test_support)
servowalk_add_test(vision_task_test SOURCES tasks_test.cpp LIBS servowalk_vision servowalk_test_support)
servowalk_add_test(vision_tracker_test SOURCES target_tracker_test.cpp LIBS servowalk_vision)

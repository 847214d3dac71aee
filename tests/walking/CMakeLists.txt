servowalk_add_test(walking_mpc_test SOURCES walking_mpc_test.cpp
                   LIBS servowalk_walking servowalk_test_support)
servowalk_add_test(walking_quintic_test SOURCES quintic_test.cpp swing_height_test.cpp
                   LIBS servowalk_walking)
servowalk_add_test(walking_pattern_test SOURCES pattern_generator_test.cpp LIBS servowalk_walking)

servowalk_add_test(walking_mpc_test SOURCES walking_mpc_test.cpp
                   LIBS servowalk_walking servowalk_test_support)

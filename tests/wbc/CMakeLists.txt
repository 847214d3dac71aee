servowalk_add_test(wbc_controller_test SOURCES controller_test.cpp
                   LIBS servowalk_wbc servowalk_test_support)
servowalk_add_test(wbc_fallback_test SOURCES fallback_test.cpp LIBS servowalk_wbc)

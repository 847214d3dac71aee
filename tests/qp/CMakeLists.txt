servowalk_add_test(servowalk_qp_tests
  SOURCES
    random_problems.cpp
    shaped_problems.cpp
    kkt_random_test.cpp
    structure_test.cpp
    warm_start_test.cpp
    allocation_test.cpp
  LIBS servowalk_qp servowalk_test_support)

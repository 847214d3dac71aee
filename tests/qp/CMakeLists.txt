servowalk_add_test(servowalk_qp_tests
  SOURCES
    random_problems.cpp
    shaped_problems.cpp
    kkt_random_test.cpp
    structure_test.cpp
    cholesky_test.cpp
    aligned_products_test.cpp
    hessian_product_test.cpp
    triangular_inverse_test.cpp
    triangular_solve_test.cpp
    warm_start_test.cpp
    range_space_solver_test.cpp
    allocation_test.cpp
  LIBS servowalk_qp servowalk_test_support)

# Agreement with an independent solver from Debian's packages (libalglib-dev).
find_package(ALGLIB REQUIRED CONFIG)
servowalk_add_test(servowalk_qp_alglib_test
  SOURCES
    random_problems.cpp
    shaped_problems.cpp
    alglib_reference.cpp
    alglib_agreement_test.cpp
  LIBS servowalk_qp ${ALGLIB_LIB})
target_include_directories(servowalk_qp_alglib_test PRIVATE ${ALGLIB_INCLUDE_DIRS})

add_test(NAME qp_portable_build
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/portable_build_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(qp_portable_build PROPERTIES TIMEOUT 900)

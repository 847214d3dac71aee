find_package(ALGLIB REQUIRED CONFIG)
servowalk_add_bench(servowalk_qp_bench
  SOURCES
    qp_bench.cpp
    ${PROJECT_SOURCE_DIR}/tests/qp/shaped_problems.cpp
    ${PROJECT_SOURCE_DIR}/tests/qp/alglib_reference.cpp
  LIBS servowalk_qp ${ALGLIB_LIB})
target_include_directories(servowalk_qp_bench PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/qp ${ALGLIB_INCLUDE_DIRS})

# The real whole-body controller's QP (needs the wbc layer to build it; times the qp layer).
servowalk_add_bench(servowalk_qp_controller_bench
  SOURCES controller_qp_bench.cpp
  LIBS servowalk_qp servowalk_wbc)

# The dense kernels against the Eigen routines they replace.
servowalk_add_bench(servowalk_qp_kernel_bench
  SOURCES
    kernel_bench.cpp
    ${PROJECT_SOURCE_DIR}/tests/qp/random_problems.cpp
  LIBS servowalk_qp)
target_include_directories(servowalk_qp_kernel_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/qp)

find_package(ALGLIB REQUIRED CONFIG)
servowalk_add_bench(servowalk_qp_bench
  SOURCES
    qp_bench.cpp
    ${PROJECT_SOURCE_DIR}/tests/qp/shaped_problems.cpp
    ${PROJECT_SOURCE_DIR}/tests/qp/alglib_reference.cpp
  LIBS servowalk_qp ${ALGLIB_LIB})
target_include_directories(servowalk_qp_bench PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/qp ${ALGLIB_INCLUDE_DIRS})

add_library(servowalk_qp
  active_set_factor.cpp
  aligned_products.cpp
  cholesky.cpp
  dual_active_set_solver.cpp
  problem.cpp
  range_space_solver.cpp
  status.cpp
  triangular_inverse.cpp
  triangular_solve.cpp)
target_link_libraries(servowalk_qp PUBLIC Eigen3::Eigen)

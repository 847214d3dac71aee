add_library(servowalk_walking STATIC
  lipm_prediction.cpp
  walking_mpc.cpp
  step_yaw_planner.cpp
  quintic.cpp
  pattern_generator.cpp
)
target_include_directories(servowalk_walking PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(servowalk_walking PUBLIC servowalk_wbc)

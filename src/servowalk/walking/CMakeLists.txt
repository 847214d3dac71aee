add_library(servowalk_walking STATIC
  lipm_prediction.cpp
  walking_mpc.cpp
  step_yaw_planner.cpp
  quintic.cpp
  swing_height.cpp
  pattern_generator.cpp
)
target_link_libraries(servowalk_walking PUBLIC servowalk_wbc)

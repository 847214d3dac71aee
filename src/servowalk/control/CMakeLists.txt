add_library(servowalk_control STATIC
  walking_bridge.cpp
  walking_timing.cpp
  visual_servo.cpp
  gait_average.cpp
  head_scan.cpp
  coupling_supervisor.cpp
  foot_force_sensors.cpp
  floating_base_estimator.cpp
  wrench_distribution.cpp
  stabilizer.cpp
  visual_walking_controller.cpp
)
target_link_libraries(servowalk_control PUBLIC servowalk_coupling servowalk_walking servowalk_vision servowalk_qp
                                               servowalk_wbc servowalk_model)

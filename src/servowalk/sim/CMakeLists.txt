add_library(servowalk_sim STATIC
  mjcf_writer.cpp
  mesh_files.cpp
  state_bridge.cpp
  simulation.cpp
  foot_contacts.cpp
  floor_clearance.cpp
  position_servo.cpp
  position_control.cpp
  torque_control.cpp
  support_polygon.cpp
  sensor_reader.cpp
)
# MuJoCo stays PRIVATE in spirit: public headers only forward-declare mjModel_ and mjData_, but
# the tests and the benchmark of this layer include mujoco.h, so it is propagated.
target_link_libraries(servowalk_sim PUBLIC servowalk_model servowalk_wbc mujoco::mujoco PRIVATE
  servowalk_config assimp::assimp)

add_library(servowalk_model STATIC
  spatial.cpp
  so3.cpp
  model.cpp
  data.cpp
  configuration.cpp
  forward_kinematics.cpp
  frames.cpp
  crba.cpp
  rnea.cpp
  center_of_mass.cpp
  mesh_path.cpp
  mesh_import.cpp
  mesh_vertices.cpp
  urdf_loader.cpp
  robot_module.cpp
  standing_pose.cpp
  rpy.cpp
  yaw.cpp
)
target_link_libraries(servowalk_model PUBLIC servowalk_config Eigen3::Eigen PRIVATE PkgConfig::URDFDOM assimp::assimp)

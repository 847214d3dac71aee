add_library(servowalk_wbc STATIC
  task.cpp
  posture_task.cpp
  com_task.cpp
  frame_pose_task.cpp
  contact_surface.cpp
  joint_limit_damper.cpp
  whole_body_qp.cpp
  contact_zmp.cpp
  controller.cpp
)
target_link_libraries(servowalk_wbc PUBLIC servowalk_model servowalk_qp)

add_library(servowalk_vision STATIC
  pinhole_camera.cpp
  interaction_matrix.cpp
  image_point_task.cpp
  pbvs_task.cpp
  target_tracker.cpp
)
target_link_libraries(servowalk_vision PUBLIC servowalk_wbc)

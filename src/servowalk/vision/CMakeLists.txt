add_library(servowalk_vision STATIC
  pinhole_camera.cpp
  interaction_matrix.cpp
  image_point_task.cpp
  pbvs_task.cpp
  target_tracker.cpp
)
target_include_directories(servowalk_vision PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(servowalk_vision PUBLIC servowalk_wbc)

# Perception backends: ground truth from the simulator, and the head camera rendered headless
# (OSMesa) with an AprilTag detector. OSMesa only: never link libGL (glvnd) into the same binary,
# MuJoCo would then resolve its GL functions through GLX, which needs a display. OSMesa is
# opened at run time by the first renderer (offscreen_renderer.cpp): only its header is needed
# here.
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_path(APRILTAG_INCLUDE_DIR apriltag/apriltag.h REQUIRED)
find_library(APRILTAG_LIBRARY apriltag REQUIRED)

add_library(servowalk_perception STATIC
  png_writer.cpp
  tag_image.cpp
  tagged_target.cpp
  observation_schedule.cpp
  ground_truth_perception.cpp
  offscreen_renderer.cpp
  tag_detector.cpp
  detection_worker.cpp
  image_perception.cpp
)
target_include_directories(servowalk_perception SYSTEM PRIVATE ${APRILTAG_INCLUDE_DIR}
                                                                ${OSMESA_INCLUDE_DIRS})
target_link_libraries(servowalk_perception
  PUBLIC servowalk_sim servowalk_vision mujoco::mujoco
  PRIVATE PkgConfig::LIBPNG ${APRILTAG_LIBRARY} ${CMAKE_DL_LIBS} Threads::Threads)

# servowalk's examples, a standalone project: against an installed servowalk
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-examples
# or inside servowalk's own build, where the tree's targets stand in for the package's.
cmake_minimum_required(VERSION 3.25)
project(servowalk_examples LANGUAGES CXX)

if(NOT TARGET servowalk::control)
  find_package(servowalk CONFIG REQUIRED)
endif()

add_executable(embed_controller embed_controller.cpp)
target_compile_features(embed_controller PRIVATE cxx_std_20)
target_link_libraries(embed_controller PRIVATE servowalk::control)
target_compile_definitions(embed_controller PRIVATE
  SERVOWALK_ROBOTS_DIR="${servowalk_ROBOTS_DIR}")

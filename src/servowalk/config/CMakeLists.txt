add_library(servowalk_config STATIC load_error.cpp yaml_reader.cpp)
target_include_directories(servowalk_config PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(servowalk_config PUBLIC yaml-cpp Eigen3::Eigen)

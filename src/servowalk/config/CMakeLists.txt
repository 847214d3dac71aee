add_library(servowalk_config STATIC load_error.cpp text_file.cpp yaml_reader.cpp)
target_link_libraries(servowalk_config PUBLIC yaml-cpp Eigen3::Eigen)

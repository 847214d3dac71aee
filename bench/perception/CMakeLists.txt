servowalk_add_bench(servowalk_perception_bench
  SOURCES perception_bench.cpp
  LIBS servowalk_perception)
target_include_directories(servowalk_perception_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/perception)

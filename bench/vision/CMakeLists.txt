servowalk_add_bench(servowalk_vision_bench
  SOURCES vision_tasks_bench.cpp
  LIBS servowalk_vision)

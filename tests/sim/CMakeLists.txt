servowalk_add_test(sim_mujoco_oracle_test SOURCES mujoco_oracle_test.cpp LIBS servowalk_sim)
servowalk_add_test(sim_test
  SOURCES state_bridge_test.cpp scene_test.cpp support_polygon_test.cpp standing_contact_test.cpp
    floor_clearance_test.cpp sensor_reader_test.cpp
  LIBS servowalk_sim servowalk_test_support)
servowalk_add_test(sim_mesh_test SOURCES mesh_scene_test.cpp LIBS servowalk_sim servowalk_test_files)

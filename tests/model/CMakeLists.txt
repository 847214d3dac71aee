set(model_test_libs servowalk_model servowalk_test_support)
servowalk_add_test(model_kinematics_test SOURCES kinematics_test.cpp yaw_test.cpp
                   LIBS ${model_test_libs})
servowalk_add_test(model_dynamics_test SOURCES dynamics_test.cpp LIBS ${model_test_libs})
servowalk_add_test(model_loading_test SOURCES urdf_loader_test.cpp robot_module_test.cpp
                   mesh_test.cpp LIBS ${model_test_libs} servowalk_test_files)
servowalk_add_test(model_allocation_test SOURCES allocation_test.cpp LIBS ${model_test_libs})
servowalk_add_test(model_robots_test SOURCES robots_test.cpp LIBS ${model_test_libs})

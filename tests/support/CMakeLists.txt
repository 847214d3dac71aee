add_library(servowalk_test_support STATIC allocation_counter.cpp random_urdf.cpp)
target_include_directories(servowalk_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Apart from servowalk_test_support: linking that one replaces malloc (AllocationCounter).
add_library(servowalk_test_files STATIC scratch_directory.cpp strict_json.cpp mesh_fixtures.cpp)
target_include_directories(servowalk_test_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(servowalk_test_files PUBLIC Eigen3::Eigen)
target_compile_definitions(servowalk_test_files PRIVATE SERVOWALK_SOURCE_DIR="${SERVOWALK_SOURCE_DIR}")

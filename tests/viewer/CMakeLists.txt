# The replay viewer's tests (Node.js, the viewer's npm packages, Debian's Chromium): its
# kinematics against MuJoCo's (kinematics_test.mjs) and `servowalk view`'s pages opened in the
# browser (replay_test.mjs).
if(NOT SERVOWALK_BUILD_VIEWER)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
add_executable(viewer_kinematics_reference kinematics_reference.cpp)
target_link_libraries(viewer_kinematics_reference PRIVATE servowalk_app nlohmann_json::nlohmann_json)

add_test(NAME viewer.kinematics
         COMMAND "${SERVOWALK_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/kinematics_test.mjs"
                 "$<TARGET_FILE:viewer_kinematics_reference>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(viewer.kinematics PROPERTIES TIMEOUT 120)

add_test(NAME viewer.replay
         COMMAND "${SERVOWALK_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/replay_test.mjs"
                 "$<TARGET_FILE:servowalk>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(viewer.replay PROPERTIES TIMEOUT 600 PROCESSORS 2)

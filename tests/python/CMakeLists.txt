# The Python package's tests (pytest, Debian's python3), as one CTest test: the bindings against
# model_reference and controller_reference (the same algorithms and loop called from C++), finite
# differences and the command line.
if(NOT SERVOWALK_BUILD_PYTHON)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
add_executable(python_model_reference model_reference.cpp)
target_link_libraries(python_model_reference PRIVATE servowalk_model nlohmann_json::nlohmann_json)
add_executable(python_controller_reference controller_reference.cpp)
target_link_libraries(python_controller_reference PRIVATE servowalk_app nlohmann_json::nlohmann_json)

add_test(NAME python.pytest
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES
  TIMEOUT 900
  ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SERVOWALK_SOURCE_DIR=${SERVOWALK_SOURCE_DIR};SERVOWALK_BINARY=$<TARGET_FILE:servowalk>;SERVOWALK_MODEL_REFERENCE=$<TARGET_FILE:python_model_reference>;SERVOWALK_CONTROLLER_REFERENCE=$<TARGET_FILE:python_controller_reference>;SERVOWALK_PYTHON_INSTALL_DIR=${SERVOWALK_PYTHON_INSTALL_DIR}")

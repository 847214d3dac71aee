# The Python package `servowalk` (docs/python.md): the extension module _servowalk and the pure
# Python files, assembled in the build tree's python/servowalk/ (PYTHONPATH=build/python finds
# it) and installed, as the component `python`, into SERVOWALK_PYTHON_INSTALL_DIR.
pybind11_add_module(_servowalk NO_EXTRAS module.cpp bind_model.cpp bind_control.cpp bind_app.cpp)
target_link_libraries(_servowalk PRIVATE servowalk_app)
target_include_directories(_servowalk PRIVATE ${PROJECT_SOURCE_DIR}/src)
set(SERVOWALK_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/servowalk)
set_target_properties(_servowalk PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SERVOWALK_PYTHON_PACKAGE_DIR})

set(package_sources servowalk/__init__.py servowalk/__main__.py)
foreach(source ${package_sources})
  configure_file(${source} ${PROJECT_BINARY_DIR}/python/${source} COPYONLY)
endforeach()

install(TARGETS _servowalk LIBRARY DESTINATION ${SERVOWALK_PYTHON_INSTALL_DIR}/servowalk
        COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${package_sources} DESTINATION ${SERVOWALK_PYTHON_INSTALL_DIR}/servowalk
        COMPONENT python EXCLUDE_FROM_ALL)

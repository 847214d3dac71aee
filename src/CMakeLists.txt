# One library target per layer; each layer uses only the layers listed before it
# (docs/architecture.md). A layer folder that does not exist yet is skipped.
foreach(layer config model qp wbc vision walking coupling control sim perception app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/servowalk/${layer}/CMakeLists.txt")
    add_subdirectory(servowalk/${layer})
  endif()
endforeach()

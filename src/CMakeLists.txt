# One library target per layer, servowalk_<layer> (alias servowalk::<layer>); each layer uses
# only the layers listed before it (docs/architecture.md). Headers are included as
# "servowalk/<layer>/<file>.hpp", from the source tree here and from include/ once installed.
foreach(layer config model qp wbc vision walking coupling control sim perception app)
  add_subdirectory(servowalk/${layer})
  target_include_directories(servowalk_${layer} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(servowalk_${layer} PROPERTIES EXPORT_NAME ${layer})
  add_library(servowalk::${layer} ALIAS servowalk_${layer})
endforeach()

if(SERVOWALK_BUILD_PYTHON)
  add_subdirectory(servowalk/python)
endif()

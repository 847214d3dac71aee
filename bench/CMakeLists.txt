# servowalk_add_bench(NAME SOURCES src... LIBS lib...): one Google Benchmark binary.
function(servowalk_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE SERVOWALK_SOURCE_DIR="${SERVOWALK_SOURCE_DIR}")
endfunction()

foreach(layer model qp wbc vision walking coupling sim perception app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()

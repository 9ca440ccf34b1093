# Benchmarks share the tool's loading and its runners for CGAL's VSA and SDF.
file(GLOB MSSEG_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${MSSEG_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE msseg_tool_common)
endforeach()
add_subdirectory(quality)

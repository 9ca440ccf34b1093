# Benchmarks share the tool's loading and its runners for CGAL's VSA and SDF.
file(GLOB MSSEG_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${MSSEG_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE msseg_tool_common)
endforeach()
add_subdirectory(quality)
# Phase 1 on one and two threads (doc/performance.md), built only when asked for.
if(MSSEG_LINKED_WITH_TBB)
  add_executable(phase1_threads EXCLUDE_FROM_ALL phase1_threads.cpp)
  target_link_libraries(phase1_threads PRIVATE MSSeg::msseg)
endif()

# The quality benchmark of issues 10 and 27 (bench/quality/run.sh runs it). It reuses the tool's
# loading, its VSA and SDF runners and its metric report.
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
file(GLOB MSSEG_QUALITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bench_quality ${MSSEG_QUALITY_SOURCES})
target_link_libraries(bench_quality PRIVATE msseg_tool_common Boost::program_options)
target_compile_definitions(bench_quality PRIVATE
  MSSEG_BENCH_CGAL_MESHES="${MSSEG_CGAL_DATA_DIR}/meshes"
  MSSEG_BENCH_SHARED_DATA="${MSSEG_SHARED_DATA_DIR}")
# The measures and part generators checked on cases with known answers (bench_quality
# --self-test; --quick builds two parts of each kind, about 10 s).
if(MSSEG_BUILD_TESTS AND BUILD_TESTING)
  add_test(NAME bench_quality_self_test COMMAND bench_quality --self-test --quick)
endif()

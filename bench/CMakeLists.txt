# Benchmarks share the tool's loading and its runners for CGAL's VSA and SDF.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB MSSEG_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${MSSEG_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} ${PROJECT_SOURCE_DIR}/src/mesh_io.cpp
                 ${PROJECT_SOURCE_DIR}/src/segmentation_methods.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE MSSeg::msseg nlohmann_json::nlohmann_json)
endforeach()
add_subdirectory(quality)

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED) # JSON of --stats and --json (Debian: nlohmann-json3-dev)
# Offscreen OpenGL for `msseg render` (Debian: libosmesa6-dev); libOSMesa carries the GL entry points.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
# One file per subcommand; main.cpp dispatches.
file(GLOB MSSEG_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(msseg_tool ${MSSEG_TOOL_SOURCES})
set_target_properties(msseg_tool PROPERTIES OUTPUT_NAME msseg RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(msseg_tool PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${OSMESA_INCLUDE_DIR})
target_link_libraries(msseg_tool PRIVATE MSSeg::msseg Boost::program_options PNG::PNG
                      nlohmann_json::nlohmann_json ${OSMESA_LIBRARY})
install(TARGETS msseg_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

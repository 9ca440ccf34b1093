find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(PNG REQUIRED)
# Offscreen OpenGL for `msseg render` (Debian: libosmesa6-dev); libOSMesa carries the GL entry
# points. The tool loads it only to render (osmesa_library.h), so it is found here, not linked.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
# One file per subcommand; main.cpp dispatches.
file(GLOB MSSEG_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
get_target_property(MSSEG_TOOL_COMMON_SOURCES msseg_tool_common SOURCES)
foreach(common ${MSSEG_TOOL_COMMON_SOURCES})
  list(REMOVE_ITEM MSSEG_TOOL_SOURCES ${PROJECT_SOURCE_DIR}/${common})
endforeach()
add_executable(msseg_tool ${MSSEG_TOOL_SOURCES})
set_target_properties(msseg_tool PROPERTIES OUTPUT_NAME msseg RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(msseg_tool PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${OSMESA_INCLUDE_DIR})
target_link_libraries(msseg_tool PRIVATE msseg_tool_common Boost::program_options PNG::PNG
                      ${CMAKE_DL_LIBS})
install(TARGETS msseg_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(PNG REQUIRED)

# One Boost.Test module per file test_<name>.cpp. Files named test_shared_*.cpp read
# ../shared/data, carry the CTest label "shared-data", and skip (exit 77) where it is absent.
if(TARGET msseg_tool)
  find_package(nlohmann_json 3 REQUIRED) # the tool tests parse the JSON the tool writes
endif()

# A build whose suite leaves the shared-data tests out (the sanitizer pass) need not compile them.
option(MSSEG_BUILD_SHARED_DATA_TESTS "Build the tests that read ../shared/data" ON)
file(GLOB MSSEG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${MSSEG_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^test_tool_" AND NOT TARGET msseg_tool)
    continue()
  endif()
  if(name MATCHES "^test_shared_" AND NOT MSSEG_BUILD_SHARED_DATA_TESTS)
    continue()
  endif()
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE MSSeg::msseg MSSeg::io Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
    MSSEG_CGAL_DATA_DIR="${MSSEG_CGAL_DATA_DIR}"
    MSSEG_SHARED_DATA_DIR="${MSSEG_SHARED_DATA_DIR}")
  # The atlas sweep, the suite's longest test, runs as one CTest entry per folder, side by side.
  set(entries ${name})
  if(name STREQUAL "test_shared_parameterize_all_meshes")
    add_test(NAME ${name} COMMAND ${name} --run_test=every_shared_mesh)
    add_test(NAME ${name}_psb COMMAND ${name} --run_test=every_psb_mesh)
    list(APPEND entries ${name}_psb)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${entries} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  if(name MATCHES "^test_shared_")
    set_tests_properties(${entries} PROPERTIES LABELS "shared-data")
  endif()
  if(name MATCHES "^test_tool_")
    target_compile_definitions(${name} PRIVATE MSSEG_TOOL_PATH="$<TARGET_FILE:msseg_tool>")
    add_dependencies(${name} msseg_tool)
    target_link_libraries(${name} PRIVATE PNG::PNG nlohmann_json::nlohmann_json)
    set_tests_properties(${name} PROPERTIES LABELS "tool")
  endif()
endforeach()

# The genericity test runs on OpenMesh's TriMesh_ArrayKernelT too where OpenMesh is found
# (Debian: libopenmesh-dev, which scripts/setup.sh installs).
if(TARGET test_genericity)
  find_package(OpenMesh CONFIG QUIET) # its own config: CGAL's FindOpenMesh sets other names
  if(TARGET OpenMeshCore)
    target_link_libraries(test_genericity PRIVATE OpenMeshCore)
    target_compile_definitions(test_genericity PRIVATE MSSEG_TEST_WITH_OPENMESH)
    # OpenMesh's VectorT leaves its coordinates uninitialized by design, and GCC 12 warns
    # about the copies of such defaults that its property arrays make (in OpenMesh's code).
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(test_genericity PRIVATE -Wno-maybe-uninitialized)
    endif()
  else()
    message(STATUS "OpenMesh not found: test_genericity leaves out TriMesh_ArrayKernelT")
  endif()
endif()

# The segmentation headers never include include/msseg/io (a text check, nothing to compile).
add_test(NAME segmentation_headers_exclude_io
         COMMAND ${CMAKE_COMMAND} -DHEADERS=${PROJECT_SOURCE_DIR}/include/msseg
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_io_boundary.cmake)

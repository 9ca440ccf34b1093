cmake_minimum_required(VERSION 3.21)
project(MSSeg VERSION 0.1.0 LANGUAGES CXX)

# The tool, tests, examples and benchmarks are built when msseg is the top-level project;
# a consumer's add_subdirectory() gets just the library.
option(MSSEG_BUILD_TOOL "Build the msseg command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(MSSEG_BUILD_TESTS "Build the Boost.Test suite" ${PROJECT_IS_TOP_LEVEL})
option(MSSEG_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(MSSEG_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
# The Python module needs Debian's interpreter (python3-dev, python3-numpy) and pybind11-dev;
# another python3 first on PATH (pyenv, a venv) would lack them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
set(MSSEG_PYTHON_DEFAULT OFF)
if(Python3_FOUND AND pybind11_FOUND AND PROJECT_IS_TOP_LEVEL)
  set(MSSEG_PYTHON_DEFAULT ON)
endif()
option(MSSEG_BUILD_PYTHON "Build the Python module msseg (pybind11)" ${MSSEG_PYTHON_DEFAULT})

# C++17, or a later standard given as -DCMAKE_CXX_STANDARD (CI also builds C++20).
if(NOT DEFINED CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Release by default, for our own build only: a consumer's build type is theirs.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# CGAL 5.5 sets BUILD_TESTING OFF; CTest must be included first or ctest finds no tests.
include(CTest)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
# TBB is optional, as in CGAL: with it, the default `CGAL::Parallel_if_available_tag` runs on
# all cores; without it (not found, or MSSEG_USE_TBB=OFF) everything runs on one thread, with
# the same output.
option(MSSEG_USE_TBB "Run in parallel with TBB, where it is found" ON)
if(MSSEG_USE_TBB)
  find_package(TBB QUIET)
endif()
set(MSSEG_LINKED_WITH_TBB OFF)
if(TBB_FOUND)
  set(MSSEG_LINKED_WITH_TBB ON)
  message(STATUS "msseg: parallel with TBB ${TBB_VERSION}")
else()
  message(STATUS "msseg: without TBB (CGAL::Parallel_if_available_tag runs sequentially)")
endif()

# The header-only library.
add_library(msseg INTERFACE)
add_library(MSSeg::msseg ALIAS msseg)
target_include_directories(msseg INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(msseg INTERFACE cxx_std_17)
target_link_libraries(msseg INTERFACE CGAL::CGAL Eigen3::Eigen Boost::boost)
target_compile_definitions(msseg INTERFACE CGAL_EIGEN3_ENABLED)
if(MSSEG_LINKED_WITH_TBB)
  # What CGAL::TBB_support gives, without exporting a target of CGAL's.
  target_link_libraries(msseg INTERFACE TBB::tbb)
  target_compile_definitions(msseg INTERFACE CGAL_LINKED_WITH_TBB)
endif()

# Our own code builds without warnings; CI makes them errors (MSSEG_WARNINGS_AS_ERRORS). The
# headers of CGAL, Boost, Eigen and TBB are system headers (their imported targets), so only
# msseg's own code is checked.
option(MSSEG_WARNINGS_AS_ERRORS "Build with -Werror" OFF)
if(PROJECT_IS_TOP_LEVEL AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic)
  if(MSSEG_WARNINGS_AS_ERRORS)
    add_compile_options(-Werror)
  endif()
endif()

# The reference manual (Debian: doxygen): `cmake --build build --target doc` writes
# build/doc/html/index.html, and fails on any Doxygen warning.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E env MSSEG_DOC_OUTPUT=${PROJECT_BINARY_DIR}/doc
            MSSEG_VERSION=${PROJECT_VERSION} ${DOXYGEN_EXECUTABLE} doc/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Reference manual: ${PROJECT_BINARY_DIR}/doc/html/index.html"
    VERBATIM)
endif()

# The reading and repair of mesh and label files (include/msseg/io), a component of its own:
# the segmentation headers take a FaceGraph and never include it.
add_library(msseg_io INTERFACE)
add_library(MSSeg::io ALIAS msseg_io)
set_target_properties(msseg_io PROPERTIES EXPORT_NAME io)
target_include_directories(msseg_io INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(msseg_io INTERFACE cxx_std_17)
target_link_libraries(msseg_io INTERFACE CGAL::CGAL Boost::boost)

# CGAL's data folder, shipped by Debian's libcgal-demo, gives the default real meshes.
set(MSSEG_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data archive (Debian package libcgal-demo)")
set(MSSEG_CGAL_DATA_DIR "${PROJECT_BINARY_DIR}/cgal-data/data")
if(EXISTS "${MSSEG_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${MSSEG_CGAL_DATA_DIR}/meshes/fandisk.off")
  message(STATUS "Extracting CGAL's data folder to ${PROJECT_BINARY_DIR}/cgal-data")
  file(ARCHIVE_EXTRACT INPUT "${MSSEG_CGAL_DATA_ARCHIVE}"
       DESTINATION "${PROJECT_BINARY_DIR}/cgal-data" PATTERNS "data/meshes/*")
endif()
# The project's extra meshes, present on the team's machines and in CI only.
set(MSSEG_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the extra meshes and the PSB subset (optional)")

# The tool's loading, its runners for CGAL's segmenters and its metric report, compiled once
# for the tool and the benchmarks (the Python module binds the library alone).
if(MSSEG_BUILD_TOOL OR MSSEG_BUILD_BENCH)
  find_package(nlohmann_json 3 REQUIRED) # JSON of --stats and --json (Debian: nlohmann-json3-dev)
  add_library(msseg_tool_common STATIC src/mesh_io.cpp src/segmentation_methods.cpp
              src/evaluation_report.cpp src/allocator_setup.cpp)
  set_target_properties(msseg_tool_common PROPERTIES POSITION_INDEPENDENT_CODE ON
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(msseg_tool_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(msseg_tool_common PUBLIC MSSeg::msseg MSSeg::io
                        nlohmann_json::nlohmann_json)
endif()
if(MSSEG_BUILD_TOOL)
  add_subdirectory(src)
endif()
if(MSSEG_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test)
endif()
if(MSSEG_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MSSEG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MSSEG_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Installation and the exported package MSSeg.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/msseg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS msseg msseg_io EXPORT MSSegTargets)
install(EXPORT MSSegTargets NAMESPACE MSSeg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/MSSeg)
configure_package_config_file(cmake/MSSegConfig.cmake.in
  "${PROJECT_BINARY_DIR}/MSSegConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/MSSeg)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/MSSegConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/MSSegConfig.cmake" "${PROJECT_BINARY_DIR}/MSSegConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/MSSeg)

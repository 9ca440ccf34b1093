# The Python module msseg: NumPy arrays in, the library's results out (see doc/manual.md).
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy REQUIRED)
find_package(pybind11 2.6 CONFIG REQUIRED)
find_package(Boost 1.74 REQUIRED)

# NO_EXTRAS: no link-time optimisation, whose serial link takes minutes for no measured gain.
pybind11_add_module(msseg_python NO_EXTRAS
  msseg_module.cpp array_conversion.cpp mesh_from_arrays.cpp bind_segmentation.cpp
  bind_evaluation.cpp bind_atlas.cpp)
set_target_properties(msseg_python PROPERTIES OUTPUT_NAME msseg
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_include_directories(msseg_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/src)
# The tool's loading and scoring code, so that the module loads, repairs and scores exactly
# as `msseg segment` and `msseg evaluate` do.
target_link_libraries(msseg_python PRIVATE msseg_tool_common)
target_compile_definitions(msseg_python PRIVATE MSSEG_VERSION="${PROJECT_VERSION}")

if(BUILD_TESTING)
  set(python_test_environment "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
      "MSSEG_CGAL_DATA_DIR=${MSSEG_CGAL_DATA_DIR}")
  if(TARGET msseg_tool)
    list(APPEND python_test_environment "MSSEG_TOOL=$<TARGET_FILE:msseg_tool>")
  endif()
  add_test(NAME python_msseg
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_msseg PROPERTIES LABELS python
                       ENVIRONMENT "${python_test_environment}")
  add_test(NAME python_example_compare_with_vsa
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/compare_with_vsa.py
                   ${MSSEG_CGAL_DATA_DIR}/meshes/fandisk.off
                   ${CMAKE_CURRENT_BINARY_DIR}/compare_with_vsa.png)
  set_tests_properties(python_example_compare_with_vsa PROPERTIES LABELS python
                       ENVIRONMENT "${python_test_environment}")
endif()

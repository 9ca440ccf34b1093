# The Python package msseg: NumPy arrays in, the library's results out (see doc/manual.md).
# The extension msseg._msseg binds the library (MSSeg::msseg, MSSeg::io and the metrics
# headers) and none of the tool's code. It is built, with the package's Python files, into
# build/python/msseg/, which works from PYTHONPATH=build/python; `pip install .` (setup.py)
# builds this same target and installs the package.
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy REQUIRED)
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation, whose serial link takes minutes for no measured gain.
pybind11_add_module(msseg_python NO_EXTRAS
  msseg_module.cpp array_conversion.cpp mesh_from_arrays.cpp bind_segmentation.cpp
  bind_evaluation.cpp bind_atlas.cpp)
set(msseg_package_dir ${PROJECT_BINARY_DIR}/python/msseg)
set_target_properties(msseg_python PROPERTIES OUTPUT_NAME _msseg
                      LIBRARY_OUTPUT_DIRECTORY ${msseg_package_dir})
target_link_libraries(msseg_python PRIVATE MSSeg::msseg MSSeg::io)
target_compile_definitions(msseg_python PRIVATE MSSEG_VERSION="${PROJECT_VERSION}")
# The package's Python files beside the extension (copied again whenever they change).
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(msseg/${file} ${msseg_package_dir}/${file} COPYONLY)
endforeach()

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

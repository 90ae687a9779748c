# The pytest suites of the Python module, one CTest case per file. They import the package from
# build/python and compare with the arcid program (ARCID_CLI).
foreach(suite fits arrays batch fit3d studies)
  add_test(NAME python.${suite}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python.${suite} PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ARCID_CLI=$<TARGET_FILE:arcid>;OMP_NUM_THREADS=2")
endforeach()

# The example runs end to end at a small size (the plot only when matplotlib is installed).
add_test(NAME python.example_compare_my_fitter
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/compare_my_fitter.py
          --trials 20 --plot ${CMAKE_CURRENT_BINARY_DIR}/compare_my_fitter.png)
set_tests_properties(python.example_compare_my_fitter PROPERTIES TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMP_NUM_THREADS=2"
  PASS_REGULAR_EXPRESSION "three_point_fit.*(plot: |no plot)")

# The installed package imports from the install test's scratch prefix, not from build/python.
cmake_path(IS_ABSOLUTE ARCID_PYTHON_INSTALL_DIR absolute_install_dir)
if(NOT absolute_install_dir)
  set(installed ${PROJECT_BINARY_DIR}/tests/install/prefix/${ARCID_PYTHON_INSTALL_DIR})
  add_test(NAME install.python_import
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${installed} ${Python3_EXECUTABLE} -c
            "import arcid; assert arcid.__file__.startswith('${installed}'), arcid.__file__; assert arcid.fit_circle([[0, 1], [1, 0], [0, -1]]).ok; print('python install: ok')")
  set_tests_properties(install.python_import PROPERTIES FIXTURES_REQUIRED arcid_installed
    PASS_REGULAR_EXPRESSION "python install: ok")
endif()

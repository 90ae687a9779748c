# The pytest suites of the Python module, one CTest case per file. They import the package from
# build/python and compare with the arcid program (ARCID_CLI).
foreach(suite fits arrays batch fit3d studies)
  add_test(NAME python.${suite}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python.${suite} PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ARCID_CLI=$<TARGET_FILE:arcid>;OMP_NUM_THREADS=2")
endforeach()

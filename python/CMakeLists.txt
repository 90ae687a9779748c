# The Python package arcid: the compiled _arcid next to the pure-Python layer, both in
# build/python/arcid/, so PYTHONPATH=build/python finds it without installing.
find_package(OpenMP REQUIRED COMPONENTS CXX)
set(ARCID_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/arcid)

# NO_EXTRAS: no LTO (the arcid libraries are not LTO objects, and it only slows the link).
pybind11_add_module(arcid_python MODULE NO_EXTRAS
  src/module.cpp src/arrays.cpp src/method_options.cpp src/results.cpp src/fits.cpp
  src/python_method.cpp src/studies.cpp)
set_target_properties(arcid_python PROPERTIES OUTPUT_NAME _arcid
  LIBRARY_OUTPUT_DIRECTORY ${ARCID_PYTHON_PACKAGE})
target_link_libraries(arcid_python PRIVATE arcid::experiments OpenMP::OpenMP_CXX)
arcid_set_warnings(arcid_python)

# The pure-Python layer is copied next to _arcid whenever it changes (no reconfigure needed).
set(ARCID_PYTHON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/arcid/__init__.py)
add_custom_command(OUTPUT ${ARCID_PYTHON_PACKAGE}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${ARCID_PYTHON_SOURCES} ${ARCID_PYTHON_PACKAGE}
  DEPENDS ${ARCID_PYTHON_SOURCES} VERBATIM)
add_custom_target(arcid_python_package ALL DEPENDS ${ARCID_PYTHON_PACKAGE}/__init__.py)

install(TARGETS arcid_python LIBRARY DESTINATION ${ARCID_PYTHON_INSTALL_DIR}/arcid)
install(FILES ${ARCID_PYTHON_SOURCES} DESTINATION ${ARCID_PYTHON_INSTALL_DIR}/arcid)

# The installed package works for a consumer: install into a scratch prefix, then configure,
# build and run examples/consumer against it with find_package(arcid).
set(PREFIX ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(CONSUMER_BUILD ${CMAKE_CURRENT_BINARY_DIR}/consumer-build)
add_test(NAME install.package
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${PREFIX})
add_test(NAME install.consumer_configure
  COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR}/examples/consumer -B ${CONSUMER_BUILD}
          -G ${CMAKE_GENERATOR} -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
          "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}")
add_test(NAME install.consumer_build COMMAND ${CMAKE_COMMAND} --build ${CONSUMER_BUILD})
add_test(NAME install.consumer_run COMMAND ${CONSUMER_BUILD}/arcid_consumer)
set_tests_properties(install.package PROPERTIES FIXTURES_SETUP arcid_installed)
set_tests_properties(install.consumer_configure PROPERTIES
  FIXTURES_REQUIRED arcid_installed FIXTURES_SETUP consumer_configured)
set_tests_properties(install.consumer_build PROPERTIES
  FIXTURES_REQUIRED consumer_configured FIXTURES_SETUP consumer_built)
set_tests_properties(install.consumer_run PROPERTIES FIXTURES_REQUIRED consumer_built
  PASS_REGULAR_EXPRESSION "consumer: ok")

find_package(benchmark REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The suites as a library (arcid::bench), so a consumer can benchmark its own MethodSet.
arcid_add_module(bench
  SOURCES arcid_bench.cpp axis_bench.cpp
  PUBLIC_DEPS arcid::fitters
  PRIVATE_DEPS arcid::generators arcid::experiments benchmark::benchmark
               nlohmann_json::nlohmann_json)
add_executable(arcid-bench main.cpp)
target_link_libraries(arcid-bench PRIVATE arcid::bench)
arcid_set_warnings(arcid-bench)
# The summary states the flags it ran with (the portable release build or the native preset).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _arcid_build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_arcid_build_type}}" _arcid_bench_flags)
target_compile_definitions(arcid_bench PRIVATE ARCID_BENCH_CXX_FLAGS="${_arcid_bench_flags}")

find_package(benchmark REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The suites as a library (arcid::bench), so a consumer can benchmark its own MethodSet.
arcid_add_module(bench
  SOURCES arcid_bench.cpp
  PUBLIC_DEPS arcid::fitters
  PRIVATE_DEPS arcid::generators arcid::experiments benchmark::benchmark
               nlohmann_json::nlohmann_json)
add_executable(arcid-bench main.cpp)
target_link_libraries(arcid-bench PRIVATE arcid::bench)
arcid_set_warnings(arcid-bench)

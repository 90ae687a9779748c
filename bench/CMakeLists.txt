find_package(benchmark REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(arcid-bench arcid_bench.cpp)
target_link_libraries(arcid-bench PRIVATE arcid::fitters arcid::generators arcid::experiments
                      benchmark::benchmark nlohmann_json::nlohmann_json)
arcid_set_warnings(arcid-bench)

find_package(benchmark REQUIRED)
add_executable(arcid-bench arcid_bench.cpp)
target_link_libraries(arcid-bench PRIVATE arcid::fitters arcid::generators arcid::experiments
                      benchmark::benchmark)
arcid_set_warnings(arcid-bench)

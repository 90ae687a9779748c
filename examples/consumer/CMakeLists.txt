# A project that uses the installed arcid package, adds its own fitter to the registry's list and
# runs an experiment and its benchmarks on it.
cmake_minimum_required(VERSION 3.22)
project(arcid_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(arcid REQUIRED)
add_executable(arcid_consumer main.cpp)
target_link_libraries(arcid_consumer PRIVATE arcid::fitters arcid::experiments arcid::bench)

cmake_minimum_required(VERSION 3.22)
project(arcid VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Identification of circles, planes and rotation axes from measured points")

option(ARCID_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ARCID_BUILD_APPS "Build the arcid command-line program" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ArcidOptions)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)

add_subdirectory(core)
add_subdirectory(fitters)
add_subdirectory(kinematics)
add_subdirectory(generators)
if(ARCID_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(ARCID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(ArcidInstall)

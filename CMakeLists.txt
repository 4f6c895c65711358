# Fine-particle packing: the packsim DEM engine, the packstat analysis tool, their tests.
cmake_minimum_required(VERSION 3.20)
# C is enabled only because FindHDF5 (COMPONENTS C) test-compiles a C file.
project(finepack VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  # Release by default: the engine is useless at -O0. No -ffast-math anywhere: the
  # 1 µm force balance (vdW ~ 2e5 m g cancelling contact forces) needs IEEE sums.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

# Provenance baked into the binaries: version, git revision, compiler, flags; the revision
# read at every build (cmake/build_info.cmake), so an edit after configuring is seen.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(FINEPACK_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")
set(_build_info_args -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DBINARY_DIR=${CMAKE_BINARY_DIR}
  -DPROJECT_VERSION=${PROJECT_VERSION} -DCMAKE_CXX_COMPILER_ID=${CMAKE_CXX_COMPILER_ID}
  -DCMAKE_CXX_COMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION} "-DFINEPACK_CXX_FLAGS=${FINEPACK_CXX_FLAGS}"
  -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE})
# Once now, so that the header exists for every target (tests include it too), then at every build.
execute_process(COMMAND ${CMAKE_COMMAND} ${_build_info_args} -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake)
add_custom_target(build_info ALL
  COMMAND ${CMAKE_COMMAND} ${_build_info_args} -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_info.hpp
  COMMENT "build_info.hpp: the sources' revision")

# Parts can be built alone while another is being worked on: -DFINEPACK_PARTS=engine
set(FINEPACK_PARTS "engine;analysis" CACHE STRING "Which parts to build")
foreach(part IN LISTS FINEPACK_PARTS)
  add_subdirectory(${part})
endforeach()

option(FINEPACK_TESTS "Build the GoogleTest suites" ON)
if(FINEPACK_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

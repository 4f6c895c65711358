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

# Provenance baked into the binaries: version, git revision, compiler, flags.
# The revision is the last commit that changed what is compiled into the tools, and "-dirty"
# means uncommitted changes there: a commit or an edit elsewhere (docs and READMEs, studies,
# the SLURM profile) leaves the build identity as it is, so it neither rebuilds the tools nor
# makes their checkpoints "written by another build of packsim".
set(FINEPACK_BUILD_PATHS engine analysis cmake CMakeLists.txt ":(exclude,glob)**/*.md")
execute_process(COMMAND git log -1 --format=%h --abbrev=12 -- ${FINEPACK_BUILD_PATHS}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE FINEPACK_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no -- ${FINEPACK_BUILD_PATHS}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE FINEPACK_GIT_DIRTY
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FINEPACK_GIT_REVISION)
  set(FINEPACK_GIT_REVISION "unknown")
elseif(FINEPACK_GIT_DIRTY)
  set(FINEPACK_GIT_REVISION "${FINEPACK_GIT_REVISION}-dirty")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(FINEPACK_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")
configure_file(${CMAKE_SOURCE_DIR}/cmake/build_info.hpp.in
  ${CMAKE_BINARY_DIR}/generated/build_info.hpp @ONLY)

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

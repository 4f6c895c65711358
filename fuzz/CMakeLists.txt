# Fuzz targets (libFuzzer) for the hostile-input guarantees (bad input is refused, named, exit 2: docs/interfaces.md): packstat's packing
# readers and packsim's scene parser. A separate project, so the main build is unaffected:
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
#   ninja -C build-fuzz
# (fuzz/run.sh does this and runs each target for a bounded time; see fuzz/README.md.)
# The sources under test are compiled here directly, instrumented; libhdf5 and yaml-cpp are the
# system (uninstrumented) libraries, so a fault inside them shows as a crash without coverage.
cmake_minimum_required(VERSION 3.20)
project(finepack_fuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
# -fno-sanitize-recover: an undefined-behaviour report is a crash, not a warning.
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
  -fno-omit-frame-pointer)
add_compile_options(-Wall -Wextra)

add_executable(fuzz_packing_reader fuzz_packing_reader.cpp
  ${ROOT}/analysis/src/packing.cpp
  ${ROOT}/analysis/src/io_text.cpp
  ${ROOT}/analysis/src/io_hdf5.cpp
  ${ROOT}/engine/io/file_integrity.cpp)
target_include_directories(fuzz_packing_reader PRIVATE ${ROOT}/analysis/include ${ROOT}/engine ${HDF5_INCLUDE_DIRS})
target_compile_options(fuzz_packing_reader PRIVATE ${FUZZ_FLAGS})
target_link_options(fuzz_packing_reader PRIVATE ${FUZZ_FLAGS})
target_link_libraries(fuzz_packing_reader PRIVATE Eigen3::Eigen ${HDF5_C_LIBRARIES})

add_executable(fuzz_scene_parser fuzz_scene_parser.cpp
  ${ROOT}/engine/scene/scene.cpp
  ${ROOT}/engine/scene/resolve.cpp
  ${ROOT}/engine/scene/time_step.cpp
  ${ROOT}/engine/scene/initial_state.cpp
  ${ROOT}/engine/scene/size_distribution.cpp)
target_include_directories(fuzz_scene_parser PRIVATE ${ROOT}/engine)
target_compile_options(fuzz_scene_parser PRIVATE ${FUZZ_FLAGS})
target_link_options(fuzz_scene_parser PRIVATE ${FUZZ_FLAGS})
target_link_libraries(fuzz_scene_parser PRIVATE Eigen3::Eigen yaml-cpp)

# The checkpoint reader's flip driver (fuzz_checkpoint_reader.cpp) needs the whole engine,
# which compiles with GCC only (vector builtins, target_clones): the main build makes it, as
# a random driver (tests/fuzz/CMakeLists.txt); fuzz/run.sh runs that one.

# Seed writer for the corpus (not instrumented; fuzz/make_corpus.sh runs it).
add_executable(make_seed_h5 make_seed_h5.cpp)
target_include_directories(make_seed_h5 PRIVATE ${ROOT}/analysis/include ${HDF5_INCLUDE_DIRS})
target_link_libraries(make_seed_h5 PRIVATE Eigen3::Eigen ${HDF5_C_LIBRARIES})

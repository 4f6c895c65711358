# packsim: the DEM engine library (packsim_core) and its command line (packsim).
add_library(packsim_core STATIC
  scene.cpp
  resolve.cpp
  given_step.cpp
  time_step.cpp
  initial_state.cpp
  size_distribution.cpp
  neighbour_list.cpp
  far_kernel.cpp
  interactions.cpp
  pair_kernel.cpp
  integrator.cpp
  dashpot_implicit.cpp
  dashpot_cg.cpp
  simulation.cpp
  checkpoint.cpp
  simulation_state.cpp
  particles_state.cpp
  neighbour_list_state.cpp
  dashpot_state.cpp
  restored_state.cpp
  file_integrity.cpp
  pending_file.cpp
  output_lock.cpp
  hdf5_write.cpp
  resources.cpp
  output_hdf5.cpp
  input_hdf5.cpp
  output_vtp.cpp)
target_include_directories(packsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(packsim_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE yaml-cpp ${HDF5_C_LIBRARIES})
target_include_directories(packsim_core PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(packsim_core PRIVATE ${HDF5_C_DEFINITIONS})

add_executable(packsim main.cpp)
target_link_libraries(packsim PRIVATE packsim_core)
# sqrt without the errno check (a NaN test and a branch after every square root in the
# contact loop), and no floating-point traps assumed, without which GCC will not vectorise a
# loop holding sqrt and a division (the far van der Waals kernel). IEEE results are unchanged
# (no reassociation); this is not -ffast-math. -ffp-contract=off: the AVX-512 clone of that
# kernel (target_clones) would otherwise fuse multiply-adds and differ in the last bits from
# the SSE2 and AVX2 ones; without it, a run gives the same numbers on any x86-64.
# PUBLIC: code in headers compiled elsewhere (bench_state.hpp, in main.cpp) follows the same
# rules; with CXXFLAGS=-mfma the tiled bench state had differed in its last bits.
target_compile_options(packsim_core PUBLIC -fno-math-errno -fno-trapping-math -ffp-contract=off)
# generated/build_info.hpp is rewritten at build time (cmake/build_info.cmake).
add_dependencies(packsim_core build_info)
add_dependencies(packsim build_info)

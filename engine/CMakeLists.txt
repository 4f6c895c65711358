# packsim: the DEM engine library (packsim_core) and its command line (packsim).
add_library(packsim_core STATIC
  scene/scene.cpp
  scene/resolve.cpp
  scene/given_step.cpp
  scene/time_step.cpp
  scene/initial_state.cpp
  scene/size_distribution.cpp
  neighbour/neighbour_list.cpp
  kernels/far_kernel.cpp
  kernels/interactions.cpp
  kernels/pair_kernel.cpp
  integrate/integrator.cpp
  integrate/dashpot_implicit.cpp
  integrate/dashpot_cg.cpp
  run/simulation.cpp
  scene/stability.cpp
  io/checkpoint.cpp
  io/simulation_state.cpp
  io/particles_state.cpp
  io/neighbour_list_state.cpp
  io/dashpot_state.cpp
  io/restored_state.cpp
  io/file_integrity.cpp
  io/pending_file.cpp
  io/output_lock.cpp
  io/output_set.cpp
  io/hdf5_write.cpp
  scene/resources.cpp
  io/output_hdf5.cpp
  io/input_hdf5.cpp
  io/output_vtp.cpp)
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

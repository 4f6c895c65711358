# packstat: the structural and force analysis of a packing (docs/model.md, "Measures", docs/interfaces.md §4).
# packstat_core holds every measure (one file each) and the CLI; `packstat` is a thin main.
add_library(packstat_core
  src/packing.cpp
  src/io_text.cpp
  src/io_hdf5.cpp
  src/cell_list.cpp
  src/profile.cpp
  src/sample.cpp
  src/porosity.cpp
  src/rdf.cpp
  src/angles.cpp
  src/coordination.cpp
  src/size_classes.cpp
  src/force_ratios.cpp
  src/contact_network.cpp
  src/analyse.cpp
  src/output.cpp
  src/generate.cpp
  src/plausibility.cpp
  src/cli.cpp
  # The seal of packsim's files (shared with the engine; it needs only HDF5).
  ${CMAKE_SOURCE_DIR}/engine/io/file_integrity.cpp)
target_include_directories(packstat_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_BINARY_DIR}/generated ${CMAKE_SOURCE_DIR}/engine)
target_link_libraries(packstat_core PUBLIC Eigen3::Eigen)
if(TARGET hdf5::hdf5)
  target_link_libraries(packstat_core PUBLIC hdf5::hdf5)
else()
  # Older FindHDF5 without imported targets.
  target_include_directories(packstat_core PUBLIC ${HDF5_INCLUDE_DIRS})
  target_link_libraries(packstat_core PUBLIC ${HDF5_C_LIBRARIES})
endif()

add_executable(packstat main.cpp)
target_link_libraries(packstat PRIVATE packstat_core)
# generated/build_info.hpp is rewritten at build time (cmake/build_info.cmake).
add_dependencies(packstat_core build_info)
add_dependencies(packstat build_info)

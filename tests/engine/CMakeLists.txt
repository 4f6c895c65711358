# Engine tests: one GoogleTest executable (packsim_engine_tests) from the list below.
# To add a test file: add its name (without .cpp) to PACKSIM_ENGINE_TESTS, or call
# packsim_test(name) before the add_executable at the bottom.
set(PACKSIM_ENGINE_TESTS "")
function(packsim_test name)
  set(PACKSIM_ENGINE_TESTS ${PACKSIM_ENGINE_TESTS} ${name} PARENT_SCOPE)
endfunction()

# Engine helper (engine/**): scene, integrator, history, physics and end-to-end tests.
packsim_test(test_scene)
packsim_test(test_collision)
packsim_test(test_history)
packsim_test(test_rolling)
packsim_test(test_vdw_pair)
packsim_test(test_rest)
packsim_test(test_rest_window)
packsim_test(test_guards)
packsim_test(test_determinism)
packsim_test(test_bed)
# Checkpoint/resume, hostile input, resource guard.
packsim_test(test_checkpoint)
packsim_test(test_checkpoint_kill)
packsim_test(test_scene_hostile)
packsim_test(test_reliability)  # damaged checkpoints, causes of a stop
packsim_test(test_implicit_dashpot)
packsim_test(test_dashpot_network)
packsim_test(test_dashpot_cg)
packsim_test(test_pair_kernel)
packsim_test(test_sum_kernel)
packsim_test(test_neighbour_list)
packsim_test(test_far_interval)  # van_der_waals.far_update_interval_steps
packsim_test(test_step_wave)  # one thread's step as one pass: the bits of the stages
# Force-law helper: add test_force_* here.
packsim_test(test_force_hertz)
packsim_test(test_force_linear)  # forces.normal_law: linear
packsim_test(test_force_dmt)  # forces.normal_law: dmt
packsim_test(test_force_tangential)
packsim_test(test_force_vdw)
packsim_test(test_force_rolling)
packsim_test(test_force_friction_load)  # forces.friction_load, the |F_n| of Eqs. 6–7
# Size distributions: unequal spheres through the engine, the scene keys and the initial column.
packsim_test(test_unequal_spheres)
packsim_test(test_scene_sizes)
packsim_test(test_bench_state)  # bench --from a bed of a size distribution

list(TRANSFORM PACKSIM_ENGINE_TESTS APPEND .cpp OUTPUT_VARIABLE _sources)
add_executable(packsim_engine_tests ${_sources} test_support.cpp)
target_link_libraries(packsim_engine_tests PRIVATE packsim_core GTest::gtest GTest::gtest_main
  ${HDF5_C_LIBRARIES})  # test_scene reads the packing file back
target_include_directories(packsim_engine_tests PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(packsim_engine_tests PRIVATE
  PACKSIM_EXE="$<TARGET_FILE:packsim>" PACKSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(packsim_engine_tests packsim)
# The settling bed takes a while: give discovered tests room (seconds).
gtest_discover_tests(packsim_engine_tests PROPERTIES TIMEOUT 900 DISCOVERY_TIMEOUT 60)

# The ParaView files (.pvd, .vtp), opened with VTK's own reader (Debian python3-vtk9, or the same
# modules from python3-paraview); skipped with a message when neither is installed.
add_test(NAME vtp_opens_in_vtk
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtp_opens.py $<TARGET_FILE:packsim>
          ${CMAKE_SOURCE_DIR}/scenes/paper.yaml ${CMAKE_CURRENT_BINARY_DIR}/vtp_opens)
set_tests_properties(vtp_opens_in_vtk PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# Every dataset and numeric attribute of the packing file carries its unit (h5py).
add_test(NAME packing_file_units
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/packing_units.py $<TARGET_FILE:packsim>
          ${CMAKE_SOURCE_DIR}/scenes/paper.yaml ${CMAKE_CURRENT_BINARY_DIR}/packing_units)
set_tests_properties(packing_file_units PROPERTIES TIMEOUT 300)

# engine/README.md's key table is `packsim keys`' output (one source: scene.cpp's key table).
add_test(NAME engine_readme_key_table
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/key_table.py $<TARGET_FILE:packsim>
          ${CMAKE_SOURCE_DIR}/engine/README.md)

# scenes/paper.yaml names every key of the key table, with its default where that is not auto.
add_test(NAME paper_scene_keys
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paper_scene_keys.py $<TARGET_FILE:packsim>
          ${CMAKE_SOURCE_DIR})
set_tests_properties(paper_scene_keys PROPERTIES TIMEOUT 60)

# engine/'s folders are layers (engine/README.md, "Source map"): no include points up.
add_test(NAME engine_include_layers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.py ${CMAKE_SOURCE_DIR}/engine)
set_tests_properties(engine_include_layers PROPERTIES TIMEOUT 60)

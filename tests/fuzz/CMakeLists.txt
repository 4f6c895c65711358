# The fuzzers' triage rule (fuzz/first_frame.awk) on saved sanitizer reports; the fuzzers
# themselves need clang and run in CI through fuzz/run.sh.
add_test(NAME fuzz_first_frame COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_first_frame.sh)

# Byte flips into a valid checkpoint (fuzz/fuzz_checkpoint_reader.cpp, its random driver):
# every changed file must be refused, an unchanged one resume to the state written.
if("engine" IN_LIST FINEPACK_PARTS)
  add_executable(fuzz_checkpoint_reader ${CMAKE_SOURCE_DIR}/fuzz/fuzz_checkpoint_reader.cpp)
  target_link_libraries(fuzz_checkpoint_reader PRIVATE packsim_core ${HDF5_C_LIBRARIES})
  target_include_directories(fuzz_checkpoint_reader PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  add_test(NAME fuzz_checkpoint_flips COMMAND fuzz_checkpoint_reader --runs 1000 --seed 26)
  set_tests_properties(fuzz_checkpoint_flips PROPERTIES TIMEOUT 300)
endif()

# Reliability of packsim and packstat as programs: full disk, two writers, packstat's output
# folder and damaged packings, options checked before the run, another output's files and
# what is not a regular file, inputs that once hung, device nodes (root only: skipped else).
# Each script runs the real executables in a scratch folder under the build tree and prints
# one line a case.
foreach(name full_disk two_writers damaged_checkpoint packstat_io run_options other_outputs hostile_paths devices)
  add_test(NAME reliability_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:packsim> $<TARGET_FILE:packstat>
            ${CMAKE_SOURCE_DIR}/scenes/paper.yaml ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(reliability_${name} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()

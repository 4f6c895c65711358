# The workflow's Python tests (schema, check, fits, aggregation, a fake-tool run of the
# Snakefile, the SLURM profile against stand-in commands) as one ctest entry. Needs Debian's
# python3-pytest, snakemake, python3-pandas ... The real-SLURM test is an entry of its own:
# it starts a private cluster and takes minutes (skipped, with the reason, where munge and
# slurm are not installed: FINEPACK_SLURM_TEST=1 ./run.sh test installs them).
add_test(NAME workflow_py COMMAND /usr/bin/python3 -m pytest -q -rs
         --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_real.py
         --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_progress_real.py ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(workflow_py PROPERTIES TIMEOUT 1500 LABELS workflow)  # ~7-13 min on a loaded 2-core machine
# Skipped (exit 77, which ctest reports as "Skipped") where SLURM or the tools are missing.
add_test(NAME workflow_slurm COMMAND ${CMAKE_COMMAND} -E env FINEPACK_SKIP_RETURN_CODE=77
         /usr/bin/python3 -m pytest -q -rs ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_real.py)
set_tests_properties(workflow_slurm PROPERTIES TIMEOUT 900 LABELS workflow SKIP_RETURN_CODE 77)
# The real packsim's progress lines through run_packsim.py's regexes (this build's packsim).
add_test(NAME workflow_progress_real COMMAND ${CMAKE_COMMAND} -E env FINEPACK_PACKSIM=$<TARGET_FILE:packsim>
         /usr/bin/python3 -m pytest -q -rs ${CMAKE_CURRENT_SOURCE_DIR}/test_progress_real.py)
set_tests_properties(workflow_progress_real PROPERTIES TIMEOUT 300 LABELS workflow)

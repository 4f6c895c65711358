# The workflow's Python tests (schema, check, fits, aggregation, a fake-tool run of the
# Snakefile) as one ctest entry. Needs Debian's python3-pytest, snakemake, python3-pandas ...
add_test(NAME workflow_py COMMAND /usr/bin/python3 -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(workflow_py PROPERTIES TIMEOUT 600 LABELS workflow)

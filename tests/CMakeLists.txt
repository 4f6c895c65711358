# GoogleTest suites, one folder per part; ctest runs them all.
include(GoogleTest)
foreach(part IN LISTS FINEPACK_PARTS)
  add_subdirectory(${part})
endforeach()
# Both programs end to end (needs both parts).
if("engine" IN_LIST FINEPACK_PARTS AND "analysis" IN_LIST FINEPACK_PARTS)
  add_subdirectory(reliability)
  add_subdirectory(scenes)
endif()
# The workflow's Python tests (schema, check logic, fits, a whole run on fake tools).
add_subdirectory(workflow)
# The fuzzers' triage rule on saved reports.
add_subdirectory(fuzz)

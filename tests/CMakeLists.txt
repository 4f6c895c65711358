# GoogleTest suites, one folder per part; ctest runs them all.
include(GoogleTest)
foreach(part IN LISTS FINEPACK_PARTS)
  add_subdirectory(${part})
endforeach()

# packstat tests: one executable (compile time on a shared 2-core machine), run by ctest.
add_executable(packstat_tests
  test_geometry.cpp
  test_lattices.cpp
  test_rdf_ideal_gas.cpp
  test_force_ratios.cpp
  test_cli.cpp
  test_hostile_input.cpp
  test_size_classes.cpp)
target_link_libraries(packstat_tests PRIVATE packstat_core GTest::gtest GTest::gtest_main)
target_compile_definitions(packstat_tests PRIVATE
  PACKSTAT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(packstat_tests DISCOVERY_TIMEOUT 60)

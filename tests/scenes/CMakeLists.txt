# The example scenes of scenes/ that are not the paper's run to rest and are analysed (both
# programs end to end, small copies: about a minute).
add_test(NAME scene_examples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples.sh $<TARGET_FILE:packsim> $<TARGET_FILE:packstat>
          ${CMAKE_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/examples)
set_tests_properties(scene_examples PROPERTIES TIMEOUT 600)

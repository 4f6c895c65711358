# The fuzzers' triage rule (fuzz/first_frame.awk) on saved sanitizer reports; the fuzzers
# themselves need clang and run in CI through fuzz/run.sh.
add_test(NAME fuzz_first_frame COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_first_frame.sh)

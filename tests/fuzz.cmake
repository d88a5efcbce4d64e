# Fuzz smoke run (issue 10): every libFuzzer target for 15 s, a minute in all. The test configures a small clang
# sub-build of tests/fuzz in BINARY/fuzz (only the sources the targets need, no OMPL; see docs/reliability.md for its
# cost), so CI needs no second full build. Skipped (exit 77) when clang or libFuzzer is missing.
add_test(NAME fuzz_smoke COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 15 --build-dir ${PROJECT_BINARY_DIR}/fuzz
    --jobs 2)
set_tests_properties(fuzz_smoke PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

#!/usr/bin/env bash
# Build the whole test suite with AddressSanitizer and UndefinedBehaviorSanitizer (-DOMPL_GLIDER_SANITIZE=ON) in
# build-asan/ and run it under ctest. Any sanitizer report fails the test that triggered it (UBSan does not
# recover; ASan aborts). Run before each release: it is a second full build, too slow for CI on 2 cores.
#   scripts/sanitize.sh [--jobs N] [ctest arguments, e.g. -R test_scenario]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs=2
if [ "${1:-}" = --jobs ]; then jobs="$2"; shift 2; fi
build="$root/build-asan"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_GLIDER_SANITIZE=ON -DOMPL_GLIDER_BUILD_PYTHON=OFF \
    -DOMPL_GLIDER_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j"$jobs"
# Leak checking stays on; OMPL's and yaml-cpp's static singletons are reachable at exit, not leaks.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
ctest --output-on-failure -j"$jobs" --timeout 1800 "$@"

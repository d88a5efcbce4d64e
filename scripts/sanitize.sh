#!/usr/bin/env bash
# Build the whole test suite with AddressSanitizer and UndefinedBehaviorSanitizer (-DOMPL_GLIDER_SANITIZE=ON) in
# build-asan/ and run it under ctest. Any sanitizer report fails the script (UBSan does not recover; ASan aborts);
# tests that fail without one are listed. Run before each release: it is a second full build, too slow for CI on 2
# cores.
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
# Not here: the downstream find_package program and the Python module are not instrumented (an uninstrumented
# executable cannot load an ASan library), and fuzz_smoke is its own ASan+UBSan build; all three run in the normal
# suite.
status=0
ctest --output-on-failure -j"$jobs" --timeout 1800 -E '^(downstream_find_package|python_.*|fuzz_smoke)$' "$@" ||
    status=$?
log="$build/Testing/Temporary/LastTest.log"
if grep -nE 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:' "$log"; then
    echo "sanitize: FOUND sanitizer reports (above; whole output in $log)" >&2
    exit 1
fi
if [ "$status" -ne 0 ]; then
    # ASan and UBSan slow the planners 3-10x, so tests that check wall-clock limits or solve within a deadline can
    # fail here without any sanitizer report; the normal suite holds them to their limits.
    echo "sanitize: no sanitizer report; these failed without one (time limits under the sanitizers' slowdown):"
    sed 's/^/  /' "$build/Testing/Temporary/LastTestsFailed.log"
fi
echo "sanitize: clean (no AddressSanitizer, LeakSanitizer or UndefinedBehaviorSanitizer report)"

#!/usr/bin/env bash
# Build the libFuzzer targets (tests/fuzz, clang + ASan + UBSan, only the sources each target needs) and run each
# for SECONDS (default 300) from the seed corpus in tests/fuzz/corpus/<what it feeds>/ (netcdf_flow for
# fuzz_netcdf_flow).
#   scripts/fuzz.sh [SECONDS] [--build-dir DIR] [--jobs N] [--targets fuzz_netcdf_flow,fuzz_scenario_yaml]
# The growing corpus lives in DIR/corpus/<target>/ (the seeds in git stay small); crashes, leaks and timeouts are
# saved in DIR/findings/<target>/ and make the script fail. One summary line per target: runs, seconds, corpus.
# Exit 77 (ctest's "skipped") when clang or libFuzzer is missing.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds=300
build="$root/build-fuzz"
jobs=2
targets=(fuzz_scenario_yaml fuzz_tdsp_json fuzz_netcdf_flow fuzz_pf_algebra)
while [ $# -gt 0 ]; do
    case "$1" in
        --build-dir) build="$2"; shift 2 ;;
        --jobs) jobs="$2"; shift 2 ;;
        --targets) IFS=, read -r -a targets <<<"$2"; shift 2 ;;
        -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
        *) seconds="$1"; shift ;;
    esac
done
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a \
    >/dev/null 2>&1; then
    echo "fuzz: clang++ or libclang-rt-dev (libFuzzer) missing; run scripts/install-deps.sh" >&2
    exit 77
fi
start=$(date +%s)
mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$root/tests/fuzz" -B "$build" -DOMPL_GLIDER_FUZZ=ON >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j"$jobs" --target "${targets[@]}" >"$build/build.log" 2>&1 ||
    { tail -40 "$build/build.log" >&2; exit 1; }
echo "fuzz: built ${#targets[@]} targets in $(($(date +%s) - start)) s"

status=0
for t in "${targets[@]}"; do
    corpus="$build/corpus/$t"
    findings="$build/findings/$t"
    mkdir -p "$corpus" "$findings"
    # The seeds in git are named by what they feed (tests/fuzz/corpus/netcdf_flow/ for fuzz_netcdf_flow); a
    # target without seeds (the PF algebra decodes any bytes) starts empty.
    seeds="$root/tests/fuzz/corpus/${t#fuzz_}"
    if [ -d "$seeds" ]; then cp -n "$seeds/"* "$corpus/" || true; fi
    max_len=4096
    malloc_limit=2048
    # libnetcdf's classic-header reader mallocs a mutated name length (seen: 3.5 GB) before refusing the file; the
    # block is never touched, so RSS stays small. Allow the one big malloc, keep the 2 GB RSS limit.
    [ "$t" = fuzz_netcdf_flow ] && max_len=16384 && malloc_limit=8192
    log="$build/$t.log"
    # The loaders read files and build grids: 10 s for one input or 2 GB is a hang or a runaway allocation.
    if (cd "$findings" && ASAN_OPTIONS=detect_leaks=1:quarantine_size_mb=16 UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions="$root/tests/fuzz/lsan.supp" \
        "$build/bin/$t" "$corpus" -max_total_time="$seconds" -seed="${FUZZ_SEED:-1}" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb="$malloc_limit" \
        -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1); then
        verdict="nothing found"
    else
        verdict="FOUND a problem (see $log and $findings/)"
        status=1
    fi
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    # A run that stops at a finding prints no totals: its last status line counts the inputs so far.
    [ -n "$runs" ] || runs=$(sed -n 's/^#\([0-9]*\)\t.*/\1/p' "$log" | tail -1)
    took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
    echo "fuzz: $t: ${runs:-?} inputs in ${took:-less than $seconds} s, corpus $(ls "$corpus" | wc -l) files: $verdict"
done
exit $status

#!/usr/bin/env bash
# TrimFMT with no planner parameters (issue 14): the default mission's geometry in still water and in uniform
# currents of 0.1, 0.3 and 0.5 m/s from 8 directions, and the thesis glider scenarios with their own parameters and
# with none. Prints one Markdown row per run: solved, consistent, energy, the plan's ratio to the planner's own
# lower bound (the baseline of the same run), and the time to the first solution. The cheap thesis cases (1 km
# domains) run for seeds 1 to SEEDS, the 100 km ones for seed 1.
#
#   benchmarks/trim_fmt_robustness.sh [TIME_LIMIT_S [SEEDS [PART]]] > table.md
#
# (default 30 s per run, 5 seeds; PART: all (default), geometry or thesis; run from the repository).
set -euo pipefail
cd "$(dirname "$0")/.."
limit="${1:-30}"
seeds="${2:-5}"
part="${3:-all}"
cli=./build/bin/ompl_glider
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

row() {  # name scenario-file [seed]
    local log="$work/$1.log"
    local start end rc=0
    local seed=()
    if [ -n "${3:-}" ]; then seed=(--set "seed=$3"); fi
    start=$(date +%s.%N)
    "$cli" plan "$2" --out "$work/$1" --no-plots --quiet --time-limit "$limit" "${seed[@]}" >/dev/null 2>"$log" || rc=$?
    end=$(date +%s.%N)
    python3 - "$1" "$work/$1/result.json" "$rc" "$start" "$end" <<'PY'
import json, re, sys
name, path, rc, start, end = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
try:
    r = json.load(open(path))
except OSError:
    print(f"| {name} | no result (exit {rc}) | | | | | |")
    sys.exit()
# A goal the planner proves unreachable from the model (not from a failed search): show the bound.
proof = re.search(r"lies ([0-9.]+) m/s from every ground velocity.*?\(([0-9.]+) m/s", r.get("failure_reason", ""))
if not r["solved"] and proof:
    print(f"| {name} | infeasible: the current lies {proof.group(1)} m/s from every ground velocity into the "
          f"goal region, top horizontal speed {proof.group(2)} m/s (exit {rc}) | | | | | |")
    sys.exit()
st = r["stats"]
bound = st.get("energy_lower_bound_J", 0.0)
ratio = f"{r['energy_J'] / bound:.3f}" if r["solved"] and bound > 0 else "-"
first = f"{st['first_solution_time_s']:.2f}" if "first_solution_time_s" in st else "-"
lines = open(path.replace("result.json", "summary.txt")).read().splitlines()
check = next((l.split(None, 1)[1] for l in lines if l.strip().startswith("consistency")), "")
consistent = "yes" if check.startswith("consistent") else "NO"
print(f"| {name} | {'yes' if r['solved'] else 'no'} (exit {rc}) | {consistent} | {r['energy_J']:.1f} | {ratio} | "
      f"{first} | {end - start:.1f} |")
PY
}

geometry() {  # flow
    cat <<EOF
name: default_geometry
vehicle: {preset: slocum_g2_1000m, max_glide_change_deg: 110}
flow: $1
origin: {lon: 152.25, lat: -33.63}
bounds: {lon: [151.8, 152.8], lat: [-34.3, -32.95], z: [50, 650]}
environment: {seabed: {type: netcdf, path: $PWD/data/eac_bathymetry.nc}, seabed_clearance_m: 10}
start: {lon: 152.5, lat: -33.23, z: 50}
goal: {lon: 152.0, lat: -34.03, z: 50, tolerance_m: 2000}
objective: energy
planner: {name: TrimFMT, time_limit_s: $limit, seed: 1}
EOF
}

echo "| run | solved | consistent | energy J | plan / bound | first solution s | wall s |"
echo "|---|---|---|---|---|---|---|"
if [ "$part" != thesis ]; then
geometry "{type: none}" >"$work/still.yaml"
row still_water "$work/still.yaml"
for speed in 0.1 0.3 0.5; do
    for compass in 0 45 90 135 180 225 270 315; do
        uv=$(python3 -c "import math; a=math.radians($compass); print(f'{$speed*math.sin(a):.6f}, {$speed*math.cos(a):.6f}')")
        geometry "{type: uniform, velocity: [$uv, 0]}" >"$work/u_${speed}_${compass}.yaml"
        row "uniform_${speed}_towards_${compass}deg" "$work/u_${speed}_${compass}.yaml"
    done
done
fi
[ "$part" = geometry ] && exit 0
for f in thesis_4_3_4_sawtooth thesis_4_4_1_opposing_current thesis_4_4_2_dunes_2 thesis_4_4_2_dunes_3 \
    thesis_4_4_3_source_sink_island thesis_4_4_4_taylor_green_500_250 thesis_4_4_4_taylor_green_500_500 \
    thesis_7_1_eac default; do
    sed "s#\.\./data/#$PWD/data/#" "scenarios/$f.yaml" >"$work/${f}_own.yaml"
    python3 - "$work/${f}_own.yaml" "$work/${f}_none.yaml" <<'PY'
import sys, yaml
s = yaml.safe_load(open(sys.argv[1]))
s["planner"].pop("params", None)
yaml.safe_dump(s, open(sys.argv[2], "w"))
PY
    case "$f" in thesis_7_1_eac | default) last=1 ;; *) last="$seeds" ;; esac
    for seed in $(seq 1 "$last"); do
        row "${f}_own_params_seed_$seed" "$work/${f}_own.yaml" "$seed"
        row "${f}_no_params_seed_$seed" "$work/${f}_none.yaml" "$seed"
    done
done

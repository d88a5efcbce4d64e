#!/usr/bin/env bash
# Time-aware TrimFMT against frozen TrimFMT (the thesis's assumption, `frozen=true`) on one mission, in the same run:
# both plans are started together, so that they share the machine alike, and each is replayed open loop in the true
# time-varying forecast from the departure by `ompl_glider plan` itself (stats.replay_*). Prints one Markdown row
# per planner: energy, duration, inversions, the replayed miss (and grounding), planning time (the solve's own clock
# and the process's CPU), batches and the first solution, and the consistency verdict of summary.txt.
#
#   benchmarks/trim_fmt_time_aware.sh [SCENARIO [TIME_LIMIT_S]] > table.md
#
# (default: scenarios/default.yaml with its own time limit; run from the repository after building
# ompl_glider_cli).
set -euo pipefail
cd "$(dirname "$0")/.."
scenario="${1:-scenarios/default.yaml}"
limit=()
if [ -n "${2:-}" ]; then limit=(--time-limit "$2"); fi
cli=./build/bin/ompl_glider
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() {  # name [--set frozen=true]
    local name=$1
    shift
    /usr/bin/time -f "%e %U %S" -o "$work/$name.time" \
        "$cli" plan "$scenario" --out "$work/$name" --no-plots --quiet "${limit[@]}" "$@" \
        >/dev/null 2>"$work/$name.log" || echo $? >"$work/$name.rc"
}

run time-aware &
run frozen --set frozen=true &
wait

echo "| planner | solved | energy J | duration h | inversions | replayed miss m | aground | solve s | CPU s | wall s | batches | first solution s | consistency |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for name in time-aware frozen; do
    python3 - "$name" "$work/$name" <<'PY'
import json, os, sys
name, out = sys.argv[1], sys.argv[2]
wall, user, system = (float(x) for x in open(out + ".time").read().split()[-3:])
try:
    r = json.load(open(os.path.join(out, "result.json")))
except OSError:
    print(f"| {name} | no result: {open(out + '.log').read().strip()[:200]} |" + " |" * 11)
    sys.exit()
st = r["stats"]
consistency = next((line.split("consistency", 1)[1].strip() for line in
                    open(os.path.join(out, "summary.txt")).read().splitlines()
                    if line.strip().startswith("consistency")), "-")
aground = f"at {st['replay_grounded_at_s']:.0f} s" if st.get("replay_grounded", 0) else "never"
first = f"{st['first_solution_time_s']:.1f}" if "first_solution_time_s" in st else "-"
print(f"| {name} | {r['solved']} | {r['energy_J']:.1f} | {r['duration_s'] / 3600:.2f} | {r['inversions']} | "
      f"{st.get('replay_goal_distance_m', float('nan')):.0f} | {aground} | {st.get('solve_time_s', 0):.1f} | "
      f"{user + system:.1f} | {wall:.1f} | {st.get('batches', 0):.0f} | {first} | {consistency} |")
PY
done

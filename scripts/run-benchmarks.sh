#!/usr/bin/env bash
# Run the benchmark suite (benchmarks/configs/*.yaml) with `ompl_glider benchmark`, merge the logs into one
# Planner Arena database with Debian's ompl_benchmark_statistics, plot it (benchmarks.pdf), and print the
# per-scenario summary tables of docs/bench/planners.md.
#   scripts/run-benchmarks.sh [OUT_DIR] [ompl_glider benchmark options, e.g. --runs 3 --time-limit 5]
#   scripts/run-benchmarks.sh --summary DATABASE     (only the tables, e.g. of a database merged from shards)
# Environment: OMPL_GLIDER (default build/bin/ompl_glider), CONFIGS (default benchmarks/configs/*.yaml).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"

summary() {
    python3 - "$1" <<'PY'
import sqlite3, statistics, sys
db = sqlite3.connect(sys.argv[1])
ours = {"TrimFMT", "PFTDSP", "HierarchicalRRT"}
rows = db.execute("""SELECT e.scenario, e.objective, p.name, r.solved, r.time, r.energy, r.travel_time,
                            r.plan_consistent
                     FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid JOIN experiments e ON e.id = r.experimentid
                     ORDER BY e.scenario, p.name""").fetchall()
scenarios = {}
for scenario, objective, planner, solved, time, energy, travel, consistent in rows:
    name = planner.split("_", 1)[1] if planner.startswith(("geometric_", "control_")) else planner
    entry = scenarios.setdefault(scenario, (objective, {}))[1].setdefault(name, [])
    entry.append((solved == 1, time, energy if objective == "energy" else travel, consistent == 1))

def stats(runs):
    solved = [r for r in runs if r[0] and r[2] is not None]
    value = statistics.median(r[2] for r in solved) if solved else None
    return {"runs": len(runs), "success": len(solved) / len(runs), "value": value,
            "time": statistics.median(r[1] for r in runs), "consistent": sum(r[3] for r in solved)}

def fmt(x, digits=4):
    return "-" if x is None else f"{x:.{digits}g}"

for scenario, (objective, planners) in scenarios.items():
    unit = "energy (J)" if objective == "energy" else "travel time (s)"
    print(f"\n### {scenario} ({objective})\n")
    print(f"| planner | runs | success | median {unit} of solved runs | consistent solved runs | median time (s) |")
    print("|---|---|---|---|---|---|")
    table = {name: stats(runs) for name, runs in planners.items()}
    for name, s in table.items():
        print(f"| {name} | {s['runs']} | {s['success']:.0%} | {fmt(s['value'])} | {s['consistent']} | "
              f"{fmt(s['time'], 3)} |")
    stock = {n: s for n, s in table.items() if n not in ours and s["value"] is not None}
    best = min(stock, key=lambda n: stock[n]["value"]) if stock else None
    for name in sorted(n for n in table if n in ours):
        s = table[name]
        if best is None:
            print(f"\n{name}: no stock planner solved a run, so there is no ratio.")
            continue
        b = stock[best]
        ratio = fmt(s["value"] / b["value"], 3) if s["value"] is not None else "- (no solved run)"
        print(f"\n{name} / best stock planner ({best}): {objective} {ratio}, success {s['success']:.0%} / "
              f"{b['success']:.0%}, median time {fmt(s['time'] / b['time'], 3)}")
PY
}

if [[ "${1:-}" == "--summary" ]]; then
    summary "$2"
    exit 0
fi
out="${1:-$here/build/benchmark-suite}"
shift || true
cli="${OMPL_GLIDER:-$here/build/bin/ompl_glider}"
mkdir -p "$out/logs"
for config in ${CONFIGS:-$here/benchmarks/configs/*.yaml}; do
    echo "== $config"
    "$cli" benchmark "$config" --out "$out/logs" "$@"
done
ompl_benchmark_statistics "$out"/logs/*.log -d "$out/benchmarks.db" >/dev/null
(cd "$out" && ompl_benchmark_statistics -d benchmarks.db -p >/dev/null)
summary "$out/benchmarks.db"

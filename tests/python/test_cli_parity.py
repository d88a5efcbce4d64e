"""og.plan and `ompl_glider plan` go through the same mission-layer entry (planMission): a scenario with an arrival
deadline and a departure window, in a tide (a current the same everywhere that oscillates in time), gives the same
result.json either way, deadline search, best departure, replay in the true flow and energy-time front included.
Skipped without the compiled module or the CLI binary (OMPL_GLIDER_CLI, set by the ctest registration)."""
import json
import os
import subprocess

import pytest

pytest.importorskip("numpy")
pytest.importorskip("ompl_glider._core", reason="ompl_glider._core not built")
import ompl_glider as og  # noqa: E402

CLI = os.environ.get("OMPL_GLIDER_CLI", "")

# A 900 m glide east in the tide u = 0.15 cos(2 pi t / 12000) m/s; the planner stops on its batch count, not its
# clock, so that the two runs plan alike under any load.
SCENARIO = """name: parity
vehicle: {type: glider}
flow: {type: tide, amplitude: [0.15, 0], period: 12000}
departure_window_s: [0, 6000]
bounds: {x: [0, 1000], y: [-50, 50], z: [0, 200]}
start: {x: 50, y: 0, z: 5, glide_angle_deg: -20, heading_deg: 0, ballast: full}
goal: {x: 950, y: 0, z: 5, tolerance_m: 2.0, arrive_by_s: %s}
objective: energy
planner: {name: TrimFMT, time_limit_s: 600, seed: 1,
          params: {sampler: random, num_positions: 120, max_batches: 1, threads: 2}}
"""


def comparable(result):
    """The result without what depends on the clock (timings)."""
    r = dict(result)
    r["stats"] = {k: v for k, v in r.get("stats", {}).items() if not k.endswith("_time_s")}
    return json.dumps(r, sort_keys=True)


@pytest.mark.skipif(not os.path.isfile(CLI), reason="OMPL_GLIDER_CLI (the ompl_glider binary) not set")
def test_python_plans_like_the_cli(tmp_path):
    # The deadline: 0.85 of the least-energy flight's duration after the window's last departure, so that some
    # departures must buy time with energy.
    free_text = SCENARIO.replace("departure_window_s: [0, 6000]\n", "").replace(", arrive_by_s: %s", "")
    free = og.plan(og.load_scenario(_write(tmp_path / "free.yaml", free_text)))
    assert free["solved"]
    deadline = round(6000 + 0.85 * free["duration_s"], 1)
    path = _write(tmp_path / "parity.yaml", SCENARIO % deadline)

    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    run = subprocess.run([CLI, "plan", path, "--out", str(cli_dir), "--no-plots", "--quiet"],
                         capture_output=True, text=True)
    assert run.returncode in (0, 3), run.stderr
    with open(cli_dir / "result.json") as f:
        cli = json.load(f)
    py = og.plan(og.load_scenario(path), out_dir=str(py_dir), flow_samples=False)
    with open(py_dir / "result.json") as f:
        written = json.load(f)

    # What the mission layer adds is there ...
    assert len(cli["departures"]) == 9
    assert cli["energy_time_front"]["arrive_by_s"] == deadline
    assert len(cli["energy_time_front"]["points"]) >= 1
    assert len(cli["replay_trajectory"]) >= 2
    assert cli["solved"], cli.get("failure_reason")
    assert cli["waypoints"][-1]["t"] <= deadline + 1e-6
    # ... and Python gets the same document, in the file it writes and in the dict it returns.
    assert comparable(written) == comparable(cli)
    assert py["energy_J"] == cli["energy_J"]
    assert py["energy_time_front"] == cli["energy_time_front"]
    assert py["departures"] == cli["departures"]
    assert py["replay_trajectory"] == cli["replay_trajectory"]
    assert py["trajectory"].tolist() == cli["trajectory"]


def _write(path, text):
    path.write_text(text)
    return str(path)

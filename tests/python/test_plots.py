"""The figures of a plan, a TDSP solution and a benchmark database, drawn from hand-made fixtures."""
import ast
import os
import sqlite3
import subprocess
import sys

import pytest

np = pytest.importorskip("numpy")
pytest.importorskip("matplotlib")

import matplotlib.collections  # noqa: E402
import matplotlib.image as mpimg  # noqa: E402

from conftest import ROOT, write  # noqa: E402
from ompl_glider import plots  # noqa: E402

# Low resolution keeps the suite quick; the figures' layout does not depend on it.
DPI = 80


def check_png(path, min_width=500):
    """A real, non-blank PNG of report size."""
    with open(path, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    image = mpimg.imread(path)
    height, width = image.shape[:2]
    assert width >= min_width and height >= 300
    # Not a blank canvas: many distinct colours.
    assert len(np.unique((image[..., :3] * 255).astype(np.uint8).reshape(-1, 3), axis=0)) > 200


def test_geographic_plan_gives_top_3d_and_depth_figures(fixture_dir):
    written = plots.plot_file(str(fixture_dir / "geo_result.json"), str(fixture_dir / "png"), dpi=DPI)
    names = sorted(os.path.basename(p) for p in written)
    assert names == ["depth_profile.png", "top_view.png", "view_3d.png"]
    for path in written:
        check_png(path)
    # Written atomically: no temporary files left.
    assert not [n for n in os.listdir(fixture_dir / "png") if n.endswith(".tmp")]


def test_plots_work_without_flow_samples(tmp_path, fixture_result):
    path = write(tmp_path / "result.json", fixture_result)
    written = plots.plot_file(path, str(tmp_path / "png"), dpi=DPI)
    assert len(written) == 3
    for p in written:
        check_png(p)


def test_time_varying_flow_gives_small_multiples(fixture_result, fixture_dir):
    flow = plots.load_flow_samples(str(fixture_dir / "flow_samples.json"))
    fig = plots.top_view_figure(fixture_result, flow)
    panels = [ax for ax in fig.axes if ax.get_visible() and ax.get_title().startswith("t = +")]
    assert len(panels) == len(flow["times_s"]) == 6
    assert panels[-1].get_xlabel() == "east of 151.450°E (km)"
    assert panels[0].get_ylabel() == "north of 33.950°S (km)"
    colourbars = [ax for ax in fig.axes if "current speed" in ax.get_ylabel()]
    assert colourbars and "(m/s)" in colourbars[0].get_ylabel()


def test_inversions_on_the_depth_profile_match_the_plan(fixture_result):
    events = plots._chain(fixture_result)
    assert len(events) == fixture_result["inversions"] == 7
    # Pumping out (bottom inversions) happens at the depths where the fixture turns from a dive to a climb.
    bottoms = sorted(z for _, z, kind in events if kind == "bottom")
    assert bottoms == [200.0, 250.0, 320.0, 400.0]


def test_planar_scenario_gets_a_side_view(tmp_path, planar_result):
    path = write(tmp_path / "result.json", planar_result)
    written = plots.plot_file(path, str(tmp_path / "png"), dpi=DPI)
    assert sorted(os.path.basename(p) for p in written) == ["depth_profile.png", "side_view.png"]
    for p in written:
        check_png(p)


def test_asv_plan_gets_a_top_view_only(tmp_path, asv_result):
    path = write(tmp_path / "result.json", asv_result)
    written = plots.plot_file(path, str(tmp_path / "png"), dpi=DPI)
    assert [os.path.basename(p) for p in written] == ["top_view.png"]
    check_png(written[0])
    assert "T_Λ" in plots._summary(asv_result)


def test_tdsp_travel_time_and_policy(tmp_path, tdsp_result):
    written = plots.plot_file(write(tmp_path / "tdsp.json", tdsp_result), str(tmp_path / "png"), dpi=DPI)
    assert [os.path.basename(p) for p in written] == ["tdsp.png"]
    check_png(written[0], min_width=400)
    fig = plots.tdsp_figure(tdsp_result)
    ax = [a for a in fig.axes if a.get_title() == "node s0"][0]
    xs, ys = ax.lines[0].get_data()
    # Left-closed pieces: 5.1 on [0, 0.3), 4.4 on [0.3, 1.9), ...
    assert list(ys[:4]) == [5.1, 5.1, 4.4, 4.4] and list(xs[:4]) == [0, 0.3, 0.3, 1.9]
    with pytest.raises(plots.PlotError, match="unknown node 'nope'"):
        plots.tdsp_figure(tdsp_result, nodes=["nope"])


def make_arena_db(path):
    """A Planner Arena database in OMPL's benchmark schema."""
    con = sqlite3.connect(path)
    con.executescript("""
        CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL,
            timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024),
            cpuinfo TEXT, date DATETIME, seed INTEGER, setup TEXT);
        CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);
        CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
        CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
            time REAL, solved INTEGER, best_cost REAL, memory REAL);
        CREATE TABLE progress (runid INTEGER, time REAL, best_cost REAL, PRIMARY KEY (runid, time));
    """)
    con.execute("INSERT INTO experiments (name, timelimit, memorylimit, runcount) VALUES ('thesis 4.4.1', 10, 4096, 5)")
    rng = np.random.default_rng(1)
    for pid, (name, cost) in enumerate([("geometric_TrimFMT", 3900.0), ("geometric_RRTstar", 4800.0)], start=1):
        con.execute("INSERT INTO plannerConfigs (name, settings) VALUES (?, '{}')", (name,))
        for _ in range(5):
            solved = int(rng.random() > 0.2 * (pid - 1))
            cur = con.execute("INSERT INTO runs (experimentid, plannerid, time, solved, best_cost) VALUES (1, ?, ?, ?, ?)",
                              (pid, float(rng.uniform(1, 3)), solved, cost * rng.uniform(1, 1.1) if solved else None))
            for k, t in enumerate(np.linspace(0.1, 3.0, 8)):
                con.execute("INSERT INTO progress VALUES (?, ?, ?)",
                            (cur.lastrowid, float(t), cost * (1 + 1.0 / (k + 1)) if k else None))
    con.commit()
    con.close()


def test_benchmark_database_plots(tmp_path):
    db = str(tmp_path / "bench.db")
    make_arena_db(db)
    written = plots.plot_file(db, str(tmp_path / "png"), dpi=DPI)
    assert sorted(os.path.basename(p) for p in written) == ["benchmark_thesis_4_4_1.png",
                                                             "benchmark_thesis_4_4_1_progress.png"]
    for p in written:
        check_png(p, min_width=400)


def test_bad_inputs_are_one_line_errors(tmp_path, fixture_result):
    with pytest.raises(plots.PlotError, match="key 'segments': missing"):
        plots.load_result(write(tmp_path / "partial.json", {k: v for k, v in fixture_result.items()
                                                              if k != "segments"}))
    (tmp_path / "broken.json").write_text('{"solved": tru')
    with pytest.raises(plots.PlotError, match=r"broken.json: line 1: not valid JSON"):
        plots.plot_file(str(tmp_path / "broken.json"), str(tmp_path))
    with pytest.raises(plots.PlotError, match="neither a result.json"):
        plots.plot_file(write(tmp_path / "other.json", {"hello": 1}), str(tmp_path))
    (tmp_path / "x.db").write_text("not sqlite at all, just text " * 50)
    with pytest.raises(plots.PlotError, match="x.db"):
        plots.plot_file(str(tmp_path / "x.db"), str(tmp_path))


def test_module_command_line(fixture_dir, tmp_path):
    env = dict(os.environ, PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = tmp_path / "png"
    done = subprocess.run([sys.executable, "-m", "ompl_glider", "plot", str(fixture_dir / "geo_result.json"),
                           "--out", str(out), "--dpi", str(DPI)], env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert sorted(os.path.basename(line) for line in done.stdout.split()) == [
        "depth_profile.png", "top_view.png", "view_3d.png"]
    bad = subprocess.run([sys.executable, "-m", "ompl_glider", "plot", str(tmp_path / "missing.json"), "--out",
                          str(out)], env=env, capture_output=True, text=True, timeout=60)
    assert bad.returncode == 1
    assert bad.stderr.count("\n") == 1 and "missing.json" in bad.stderr


def test_replay_track_is_drawn_beside_the_plan(fixture_result):
    result = dict(fixture_result)
    traj = np.asarray(result["trajectory"], dtype=float)
    # The replay drifts 300 m north of the plan, growing along it, as a frozen plan flown in the true flow would.
    drift = np.linspace(0.0, 300.0, len(traj))
    replay = np.column_stack([traj[:, 0], traj[:, 1], traj[:, 2] + drift, traj[:, 3]])
    result["replay_trajectory"] = replay.tolist()
    fig = plots.top_view_figure(result, None)
    ax = fig.axes[0]
    lines = [line for line in ax.get_lines() if line.get_label() == "open-loop replay in the true flow"]
    assert len(lines) == 1
    x, y = lines[0].get_data()
    assert np.allclose(y[-1] - y[0], (replay[-1, 2] - replay[0, 2]) / 1000.0)  # km axes
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "open-loop replay in the true flow (end)" in legend
    # Without a replay (a static flow) nothing of it is drawn.
    plain = plots.top_view_figure(fixture_result, None)
    assert not [line for line in plain.axes[0].get_lines() if "replay" in str(line.get_label())]


def test_energy_time_front_gives_pareto_png(tmp_path, fixture_result):
    result = dict(fixture_result)
    points = [{"price_w": 8.0, "energy_J": 5200.0, "duration_s": 3600.0, "arrival_s": 3600.0},
              {"price_w": 2.0, "energy_J": 4100.0, "duration_s": 5400.0, "arrival_s": 5400.0},
              {"price_w": 0.0, "energy_J": 3900.0, "duration_s": 7200.0, "arrival_s": 7200.0}]
    result["energy_time_front"] = {"arrive_by_s": 6000.0, "points": points}
    written = plots.plot_file(write(tmp_path / "result.json", result), str(tmp_path / "png"), dpi=DPI)
    assert "pareto.png" in [os.path.basename(p) for p in written]
    check_png([p for p in written if p.endswith("pareto.png")][0], min_width=400)
    fig = plots.front_figure(result)
    ax = fig.axes[0]
    x, y = [line for line in ax.get_lines() if line.get_label() == "plans (time price in W)"][0].get_data()
    assert np.allclose(x, [1.0, 1.5, 2.0]) and np.allclose(y, [5.2, 4.1, 3.9])
    with pytest.raises(plots.PlotError):
        plots.front_figure(fixture_result)


def test_ensemble_fan_draws_every_member_of_both_plans(tmp_path, fixture_result, fixture_dir):
    result = dict(fixture_result)
    traj = np.asarray(result["trajectory"], dtype=float)

    def plan(offsets, arrived):
        members = []
        for k, (dy, ok) in enumerate(zip(offsets, arrived)):
            drift = np.linspace(0.0, dy, len(traj))
            track = np.column_stack([traj[:, 0], traj[:, 1], traj[:, 2] + drift, traj[:, 3]])
            members.append({"arrived": ok, "grounded": False, "miss_m": abs(dy), "track": track.tolist()})
        return {"basis": [0, 1, 2], "solved": True, "energy_J": 1.0, "duration_s": 1.0,
                "arrived_planning": sum(arrived[:3]), "arrived_held_out": sum(arrived[3:]), "members": members}

    result["ensemble"] = {
        "members": [{"source": "m%d" % k, "role": "planning" if k < 3 else "held_out"} for k in range(4)],
        "min_arrival": 0.0, "candidates": 2, "predicted_arrival": 0.5,
        "chosen": plan([10.0, -20.0, 30.0, 900.0], [True, True, True, False]),
        "mean_plan": plan([400.0, -500.0, 600.0, 700.0], [False, False, False, False])}
    written = plots.plot_file(write(tmp_path / "result.json", result), str(tmp_path / "png"), dpi=DPI)
    fan = [p for p in written if p.endswith("ensemble_fan.png")]
    assert fan
    check_png(fan[0])
    fig = plots.ensemble_figure(result, None)
    for ax, arrivals in zip(fig.axes[:2], ("arrives in 3 of 4", "arrives in 0 of 4")):
        assert arrivals in ax.get_title()
        # One line and one end marker per member.
        ends = [line for line in ax.get_lines() if line.get_marker() in ("o", "X") and len(line.get_xdata()) == 1]
        assert len([e for e in ends if e.get_marker() == "X"]) >= (1 if "3 of 4" in arrivals else 4)
    # With the flow samples, both panels draw the current under the fan, on one colour scale.
    flow = plots.load_flow_samples(str(fixture_dir / "flow_samples.json"))
    fig = plots.ensemble_figure(result, flow)
    meshes = [c for ax in fig.axes[:2] for c in ax.collections if isinstance(c, matplotlib.collections.QuadMesh)]
    assert len(meshes) == 2 and meshes[0].norm.vmax == meshes[1].norm.vmax > 0.0
    with pytest.raises(plots.PlotError):
        plots.ensemble_figure(fixture_result)


def _calls(function):
    """The calls of plots.function in plots.py's source."""
    with open(plots.__file__) as f:
        tree = ast.parse(f.read())
    return [node for node in ast.walk(tree)
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == function]


def test_every_statistic_the_plots_read_is_a_plan_statistic():
    core = pytest.importorskip("ompl_glider._core", reason="ompl_glider._core not built")
    known = {row["name"] for row in core.plan_stats()}
    read = set()
    for call in _calls("_stat"):
        name = call.args[1]
        assert isinstance(name, ast.Constant) and isinstance(name.value, str), (
            "plots.py line %d: a statistic read by a computed name" % call.lineno)
        read.add(name.value)
    assert read, "plots.py reads no statistic through _stat"
    assert read <= known, "not in PlanStat's table: %s" % sorted(read - known)
    # Nothing reads result["stats"] around _stat.
    with open(plots.__file__) as f:
        assert f.read().count('"stats"') == 1


def test_benchmark_runs_columns_are_read_only_by_their_declared_names():
    # tests/test_benchmark_cli.cpp checks these declared names against a real benchmark database.
    for call in _calls("_column"):
        if isinstance(call.args[0], ast.Name) and call.args[0].id == "columns":
            literals = [a.value for a in call.args[1:] if isinstance(a, ast.Constant)]
            assert not literals, "plots.py line %d: runs column %s read by a literal" % (call.lineno, literals)
    core = pytest.importorskip("ompl_glider._core", reason="ompl_glider._core not built")
    assert set(plots.RUN_COLUMNS) == {row["name"] for row in core.run_columns()}
    assert set(plots.OBJECTIVE_COLUMN.values()) <= set(plots.RUN_COLUMNS)


def test_the_summary_reports_where_the_replay_ends(fixture_result):
    result = dict(fixture_result, stats=dict(fixture_result["stats"], replay_goal_distance_m=412.0, replay_grounded=0))
    assert "open-loop replay ends 412 m from the goal" in plots._summary(result)
    assert "aground" not in plots._summary(result)
    result["stats"]["replay_grounded"] = 1
    assert plots._summary(result).endswith("412 m from the goal, aground")
    assert "replay" not in plots._summary(fixture_result)

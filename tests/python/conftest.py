import copy
import json
import os
import shutil

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "tests", "data")


@pytest.fixture
def fixture_result():
    with open(os.path.join(DATA, "geo_result.json")) as f:
        return json.load(f)


@pytest.fixture
def fixture_dir(tmp_path):
    """A copy of the geographic fixture with its flow samples, as `ompl_glider plan` leaves them."""
    for name in ("geo_result.json", "flow_samples.json"):
        shutil.copy(os.path.join(DATA, name), tmp_path / name)
    return tmp_path


def write(path, doc):
    with open(path, "w") as f:
        json.dump(doc, f)
    return str(path)


@pytest.fixture
def planar_result(fixture_result):
    """The fixture flattened into an x-z section (as thesis 4.3.4): no extent in y."""
    r = copy.deepcopy(fixture_result)
    for p in r["trajectory"]:
        p[2] = 0.0
    for w in r["waypoints"]:
        w["y"] = 0.0
    for s in r["segments"]:
        s["from"][1] = s["to"][1] = 0.0
    r.pop("origin")
    r["environment"]["bounds"] = {"lower": [-100.0, 0.0, 0.0], "upper": [5000.0, 0.0, 600.0]}
    r["environment"]["islands"] = []
    r["environment"]["zones"] = []
    return r


@pytest.fixture
def asv_result(fixture_result):
    r = copy.deepcopy(fixture_result)
    r["vehicle"] = "asv"
    r["objective"] = "time"
    r["planner"] = "PFTDSP"
    for p in r["trajectory"]:
        p[3] = 0.0
    for w in r["waypoints"]:
        w["z"] = 0.0
    for s in r["segments"]:
        s["from"][2] = s["to"][2] = 0.0
        del s["glide_angle_rad"], s["ballast_kg"]
    r["inversions"] = 0
    r["discrete"] = {"nodes": ["s%d" % i for i in range(len(r["waypoints"]))],
                     "schedule_s": [w["t"] * 0.98 for w in r["waypoints"]],
                     "travel_time_s": r["duration_s"] * 0.98}
    return r


@pytest.fixture
def tdsp_result():
    """The pinned output for the issue's example graph (thesis example 5.2, Fig. 5.2)."""
    return {
        "converged": True, "iterations": 5, "solve_seconds": 0.0001,
        "travel_time": {"s0": {"times": [0, 0.3, 1.9, 3.5], "values": [5.1, 4.4, 2.8, 1.2]},
                        "s1": {"times": [0], "values": [0]}},
        "policy": {"s0": {"times": [0, 0.3, 3.5], "next": ["s1", "s0", "s1"]},
                   "s1": {"times": [0], "next": [None]}},
        "queries": [{"from": "s0", "departure": 0.3, "travel_time": 4.4, "arrival": 4.7,
                     "path": ["s0", "s0", "s0", "s1"], "times": [0.3, 1.9, 3.5, 4.7]}],
        "departure_windows": [{"from": "s0", "earliest": 0, "latest": 10, "best_departure": 3.5,
                               "travel_time": 1.2}],
    }

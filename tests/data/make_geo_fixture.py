#!/usr/bin/env python3
"""Writes the hand-made geographic fixture tests/data/geo_result.json and tests/data/flow_samples.json.

A glider off Sydney flies an irregular sawtooth (mid-depth trim change, inversions at different depths, one
inversion below the surface) through a synthetic southward jet with a drifting eddy. The trim of each segment is
chosen by hand; the trajectory is the forward integration of that trim in the flow with the thesis's steady-glide
speed (appendix A), so segments chain exactly. Lon/lat use an exact ENU -> WGS84 conversion at the origin.

    /usr/bin/python3 tests/data/make_geo_fixture.py
"""
import json
import math
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
LON0, LAT0 = 151.45, -33.95
# Table A.1
G, M, MH, MBAR, MBMAX, KD0, KD, KL0, KL = 9.81, 11.22, 8.22, 2.0, 2.0, 5.0, 20.0, 0.0, 306.0


def alpha(gamma):
    cot = 1.0 / math.tan(gamma)
    return KL / (2 * KD) * math.tan(gamma) * (-1 + math.sqrt(1 - 4 * KD / KL ** 2 * cot * (KD0 * cot + KL0)))


def glide_speed(gamma, ballast):
    a = alpha(gamma)
    lift, drag = KL0 + KL * a, KD0 + KD * a * a
    return math.sqrt((ballast - (M - MH - MBAR)) * G / (-drag * math.sin(gamma) + lift * math.cos(gamma)))


def coast_x(y):
    return -4500.0 + 700.0 * math.sin(y / 2500.0)


def flow(x, y, z, t):
    """(u east, v north) m/s: a southward jet decaying with depth plus an eddy drifting south."""
    jet = -0.45 * math.exp(-((x - 1000.0) / 3000.0) ** 2) * math.exp(-z / 350.0)
    cx, cy = 4200.0, -1500.0 - 0.15 * t
    dx, dy = x - cx, y - cy
    r2 = (dx * dx + dy * dy) / 1600.0 ** 2
    swirl = 0.3 * math.exp(-r2) * math.exp(-z / 600.0) / 1600.0
    return np.array([-swirl * dy, jet + swirl * dx])


def seabed(x, y):
    return min(2500.0, max(0.0, 30.0 + 0.1 * (x - coast_x(y))))


def enu_to_lonlat(x, y):
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    lat0, lon0 = math.radians(LAT0), math.radians(LON0)
    n0 = a / math.sqrt(1 - e2 * math.sin(lat0) ** 2)
    x0, y0, z0 = n0 * math.cos(lat0) * math.cos(lon0), n0 * math.cos(lat0) * math.sin(lon0), n0 * (1 - e2) * math.sin(lat0)
    sl, cl, sp, cp = math.sin(lon0), math.cos(lon0), math.sin(lat0), math.cos(lat0)
    X = x0 - sl * x - sp * cl * y
    Y = y0 + cl * x - sp * sl * y
    Z = z0 + cp * y
    lon = math.atan2(Y, X)
    p = math.hypot(X, Y)
    lat = math.atan2(Z, p * (1 - e2))
    for _ in range(10):
        n = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
        h = p / math.cos(lat) - n
        lat = math.atan2(Z, p * (1 - e2 * n / (n + h)))
    return math.degrees(lon), math.degrees(lat)


GOAL = np.array([4700.0, -6300.0])
# (glide angle deg, depth at the end of the segment m)
PROFILE = [(-22, 180), (-15, 320), (20, 20), (-25, 250), (18, 60), (-20, 400), (12, 150), (25, 5), (-20, 200),
           (20, 5)]


def main():
    t, p = 0.0, np.array([0.0, 0.0, 5.0])
    trajectory = [[t, *p]]
    waypoints, segments = [], []
    attitude = (math.radians(PROFILE[0][0]), 0.0, MBMAX)
    waypoints.append({"t": t, "x": p[0], "y": p[1], "z": p[2], "glide_angle_rad": attitude[0], "heading_rad": 0.0,
                      "ballast_kg": MBMAX})
    buoyancy = mass = heading_cost = 0.0
    for gamma_deg, depth_to in PROFILE:
        gamma = math.radians(gamma_deg)
        ballast = MBMAX if gamma < 0 else 0.0
        speed = glide_speed(gamma, ballast)
        # Aim through the current at the segment start, towards the goal (a hand-made trim, not an optimum).
        to_goal = GOAL - p[:2]
        to_goal /= np.linalg.norm(to_goal)
        w = flow(p[0], p[1], p[2], t)
        cross = w[0] * -to_goal[1] + w[1] * to_goal[0]
        vh = speed * math.cos(gamma)
        phi = math.atan2(to_goal[1], to_goal[0]) - math.asin(max(-1, min(1, cross / vh)))
        start_t, start_p = t, p.copy()
        dt = 5.0
        last_sample = t
        while True:
            w = flow(p[0], p[1], p[2], t)
            v = np.array([vh * math.cos(phi) + w[0], vh * math.sin(phi) + w[1], -speed * math.sin(gamma)])
            step = dt
            if (p[2] + v[2] * dt - depth_to) * (p[2] - depth_to) <= 0:
                step = (depth_to - p[2]) / v[2]
            p = p + v * step
            t += step
            if step < dt or abs(p[2] - depth_to) < 1e-9:
                p[2] = depth_to
                trajectory.append([t, *p])
                break
            if t - last_sample >= 60.0:
                trajectory.append([t, *p])
                last_sample = t
        if ballast < attitude[2]:
            buoyancy += G * start_p[2] * (attitude[2] - ballast)
        mass += 0.4 * abs(gamma - attitude[0]) * MBAR
        heading_cost += abs(math.remainder(phi - attitude[1], 2 * math.pi))
        segments.append({"start_time_s": start_t, "duration_s": t - start_t, "from": list(start_p), "to": list(p),
                         "glide_angle_rad": gamma, "heading_rad": phi, "ballast_kg": ballast,
                         "pitch_rad": gamma + alpha(gamma)})
        attitude = (gamma, phi, ballast)
        waypoints.append({"t": t, "x": p[0], "y": p[1], "z": p[2], "glide_angle_rad": gamma, "heading_rad": phi,
                          "ballast_kg": ballast})
    hotel = t
    cumulative = 0.0
    total = buoyancy + mass + heading_cost + hotel
    for i, wp in enumerate(waypoints):
        wp["energy_J"] = round(total * (wp["t"] / t), 6)
        wp["lon"], wp["lat"] = enu_to_lonlat(wp["x"], wp["y"])
    inversions = sum(1 for a, b in zip([MBMAX] + [s["ballast_kg"] for s in segments],
                                       [s["ballast_kg"] for s in segments]) if a != b)
    distance = sum(math.dist(a[1:], b[1:]) for a, b in zip(trajectory, trajectory[1:]))
    source = {"name": "sydney_offshore_fixture", "vehicle": {"type": "glider"},
              "origin": {"lon": LON0, "lat": LAT0}, "objective": "energy"}
    result = {
        "format": "ompl_glider.result", "format_version": 1,
        "solved": True, "approximate": False, "planner": "TrimFMT", "objective": "energy", "vehicle": "glider",
        "failure_reason": "",
        "energy_J": total,
        "energy_breakdown_J": {"buoyancy": buoyancy, "moving_mass": mass, "heading": heading_cost, "hotel": hotel},
        "duration_s": t, "departure_time_s": 0.0, "distance_m": distance, "inversions": inversions,
        "stats": {"solve_time_s": 12.5, "samples": 4000, "shots": 250000},
        "waypoints": waypoints, "segments": segments,
        "trajectory": trajectory,
        "trajectory_lonlat": [list(enu_to_lonlat(q[1], q[2])) for q in trajectory],
        "origin": {"lon": LON0, "lat": LAT0},
        "scenario": {"name": "sydney_offshore_fixture", "path": "", "source": source},
        "environment": {
            "start": {"x": 0.0, "y": 0.0, "z": 5.0, "glide_angle_rad": waypoints[0]["glide_angle_rad"],
                      "heading_rad": 0.0, "ballast_kg": MBMAX},
            "goal": {"x": GOAL[0], "y": GOAL[1], "z": 5.0, "tolerance_m": 300.0, "any_depth": True},
            "bounds": {"lower": [-6000.0, -10000.0, 0.0], "upper": [8000.0, 1500.0, 1000.0]},
            "seabed": {"type": "grid", "depth_m": 0.0, "amplitude_m": 0.0, "count": 0.0, "clearance_m": 10.0},
            "islands": [{"center": [2600.0, -7200.0], "semi_axes": [600.0, 350.0], "rotation_rad": 0.5}],
            "zones": [{"center": [5800.0, -3300.0], "radius_m": 700.0}],
        },
    }
    with open(os.path.join(HERE, "geo_result.json"), "w") as f:
        json.dump(result, f, indent=1)
        f.write("\n")

    xs = np.linspace(-6000.0, 8000.0, 29)
    ys = np.linspace(-10000.0, 1500.0, 24)
    zs = np.linspace(5.0, 400.0, 5)
    times = np.linspace(0.0, t, 6)
    u = [[[None] * len(xs) for _ in ys] for _ in times]
    v = [[[None] * len(xs) for _ in ys] for _ in times]
    land = [[bool(x < coast_x(y)) for x in xs] for y in ys]
    for k, tk in enumerate(times):
        for j, y in enumerate(ys):
            for i, x in enumerate(xs):
                if not land[j][i]:
                    mean = np.mean([flow(x, y, z, tk) for z in zs], axis=0)
                    u[k][j][i], v[k][j][i] = round(float(mean[0]), 5), round(float(mean[1]), 5)
    section_depths = list(np.linspace(0.0, 500.0, 26))
    columns, col_t, col_bed = [], [], []
    for i in np.linspace(0, len(trajectory) - 1, min(200, len(trajectory))).astype(int):
        q = trajectory[i]
        a, b = trajectory[max(i - 1, 0)], trajectory[min(i + 1, len(trajectory) - 1)]
        d = np.array([b[1] - a[1], b[2] - a[2]])
        d /= np.linalg.norm(d)
        columns.append([round(float(flow(q[1], q[2], z, q[0]) @ d), 5) for z in section_depths])
        col_t.append(q[0])
        col_bed.append(seabed(q[1], q[2]))
    samples = {
        "format": "ompl_glider.flow_samples", "format_version": 1, "flow_type": "fixture_jet_eddy",
        "time_varying": True, "x_m": list(xs), "y_m": list(ys), "times_s": list(times),
        "depths_averaged_m": list(zs), "u_ms": u, "v_ms": v, "land": land,
        "seabed_depth_m": [[seabed(x, y) if not land[j][i] else 0.0 for i, x in enumerate(xs)]
                           for j, y in enumerate(ys)],
        "section": {"t_s": col_t, "depths_m": section_depths, "along_track_ms": columns, "seabed_depth_m": col_bed},
    }
    with open(os.path.join(HERE, "flow_samples.json"), "w") as f:
        json.dump(samples, f)
        f.write("\n")


if __name__ == "__main__":
    main()

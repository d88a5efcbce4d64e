"""Report figures of ompl_glider results (matplotlib, Agg backend).

Every function takes plain dicts as read from the files the command writes (docs/result-json.md):

- ``top_view_figure``: the path over the depth-averaged current (colour = speed, arrows = direction) with land,
  coastline, islands, restricted zones, start, goal and waypoints; small multiples at the plan's times when the
  flow varies in time.
- ``view_3d_figure``: the path in 3-D over the seabed.
- ``depth_profile_figure``: depth against time over the along-track current, with the seabed and the buoyancy
  inversions marked (the irregular sawtooth).
- ``side_view_figure``: depth against x for planar (x-z) scenarios.
- ``front_figure``: the energy-time front of an arrival deadline (energy against duration, the deadline marked).
- ``ensemble_figure``: an ensemble plan search's fan: the chosen plan and the ensemble-mean plan flown open loop in
  every member.
- ``tdsp_figure``: travel-time functions and policies of TDSP nodes against departure time (small multiples).
- ``benchmark_figures``: Planner Arena database plots (solved share, time, cost; cost against time).

``plot_file`` picks what to draw from the file's content and writes PNGs atomically.
"""
import json
import math
import os
import sqlite3
import tempfile

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import patheffects  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Ellipse, Patch, Polygon  # noqa: E402

LAND = "#d8c9a3"
LAND_EDGE = "#6b5b3e"
PATH = "#d7301f"
ZONE = "#c51b7d"
DIVE = "#2166ac"
CLIMB = "#b2182b"
REPLAY = "#7b3294"
PINNED = ("solved", "planner", "objective", "waypoints", "segments", "trajectory")
# Light end to mid blue only, so that black current arrows stay readable over the strongest currents.
SPEED_CMAP = matplotlib.colors.LinearSegmentedColormap.from_list(
    "speed", plt.get_cmap("YlGnBu")(np.linspace(0.0, 0.78, 256)))


class PlotError(Exception):
    """A file that cannot be plotted; the message names the file and the problem."""


# ------------------------------------------------------------------------------------------------ loading

def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as error:
        raise PlotError("%s: cannot read (%s)" % (path, error.strerror)) from error
    except json.JSONDecodeError as error:
        raise PlotError("%s: line %d: not valid JSON (%s)" % (path, error.lineno, error.msg)) from error


def load_result(path):
    """A result.json as a dict, checked for the pinned fields."""
    result = load_json(path)
    if not isinstance(result, dict):
        raise PlotError("%s: expected a JSON object" % path)
    missing = [key for key in PINNED if key not in result]
    if missing:
        raise PlotError("%s: key '%s': missing (not a result.json?)" % (path, missing[0]))
    return result


def load_flow_samples(path):
    """flow_samples.json as a dict, or None if there is no such file."""
    if path is None or not os.path.exists(path):
        return None
    return load_json(path)


def trajectory_array(result, key="trajectory"):
    """The trajectory as an (n, 4) array of t, x, y, z (the waypoints when it is empty); with another ``key``
    (``replay_trajectory``) that track, empty when absent."""
    traj = np.asarray(result.get(key) or [], dtype=float).reshape(-1, 4)
    if traj.size == 0 and key == "trajectory":
        wps = result.get("waypoints") or []
        traj = np.array([[w["t"], w["x"], w["y"], w["z"]] for w in wps], dtype=float).reshape(-1, 4)
    return traj


def _grid(values):
    """A nested list with nulls as a float array with NaNs."""
    return np.array([[np.nan if v is None else v for v in row] for row in values], dtype=float)


# ------------------------------------------------------------------------------------------------ helpers

class _Axes:
    """Plot units for a horizontal extent: km for large domains, m otherwise, and origin-aware labels."""

    def __init__(self, extent_m, origin=None):
        self.scale = 1000.0 if extent_m > 5000.0 else 1.0
        self.unit = "km" if self.scale > 1 else "m"
        self.origin = origin

    def label(self, axis):
        if self.origin:
            lon, lat = self.origin["lon"], self.origin["lat"]
            ref = ("%.3f°%s" % (abs(lon), "E" if lon >= 0 else "W")) if axis == "x" else (
                "%.3f°%s" % (abs(lat), "N" if lat >= 0 else "S"))
            return "%s of %s (%s)" % ("east" if axis == "x" else "north", ref, self.unit)
        return "%s (%s)" % ("x, east" if axis == "x" else "y, north", self.unit)


def _time_axis(duration_s):
    """(divisor, label) for a time axis of a given span."""
    if duration_s > 3 * 3600:
        return 3600.0, "time since departure (h)"
    if duration_s > 600:
        return 60.0, "time since departure (min)"
    return 1.0, "time since departure (s)"


def _bounds(result, flow):
    """Horizontal plot area (xmin, xmax, ymin, ymax) in metres."""
    env = result.get("environment") or {}
    bounds = env.get("bounds")
    if bounds and all(v is not None for v in bounds["lower"][:2] + bounds["upper"][:2]):
        lo, hi = bounds["lower"], bounds["upper"]
        return lo[0], hi[0], lo[1], hi[1]
    if flow and flow.get("x_m") and flow.get("y_m"):
        return flow["x_m"][0], flow["x_m"][-1], flow["y_m"][0], flow["y_m"][-1]
    traj = trajectory_array(result)
    xmin, xmax = traj[:, 1].min(), traj[:, 1].max()
    ymin, ymax = traj[:, 2].min(), traj[:, 2].max()
    pad = max(0.1 * max(xmax - xmin, ymax - ymin), 1.0)
    return xmin - pad, xmax + pad, ymin - pad, ymax + pad


def is_planar(result, flow=None):
    """True when the scenario has no extent in y (an x-z section such as thesis 4.3.4)."""
    xmin, xmax, ymin, ymax = _bounds(result, flow)
    traj = trajectory_array(result)
    return ymax - ymin <= 1e-9 or (np.ptp(traj[:, 2]) <= 1e-9 and ymax - ymin <= 1e-6 * max(xmax - xmin, 1.0))


def _title(result):
    scenario = (result.get("scenario") or {}).get("name") or "plan"
    vehicle = result.get("vehicle", "glider")
    head = "%s: %s, %s-optimal %s" % (scenario, result.get("planner", "?"), result.get("objective", "?"),
                                     "ASV" if vehicle == "asv" else "glider")
    if not result.get("solved", False):
        head += " (NOT SOLVED%s)" % (": " + result["failure_reason"] if result.get("failure_reason") else "")
    elif result.get("approximate"):
        head += " (approximate)"
    return head


def _stat(result, name):
    """The planner statistic ``name`` of a result.json (docs/result-json.md lists them), None when not reported. Every
    statistic the plots read goes through here (tests/python/test_plots.py checks the names against the table)."""
    return (result.get("stats") or {}).get(name)


def _metres(value):
    return ("%.2f km" % (value / 1000)) if value >= 5000 else ("%.0f m" % value)


def _summary(result):
    parts = []
    energy = result.get("energy_J")
    if energy is not None and result.get("vehicle") != "asv":
        parts.append("energy %s" % (("%.2f kJ" % (energy / 1000)) if energy >= 1e4 else ("%.1f J" % energy)))
    duration = result.get("duration_s", 0.0)
    parts.append("duration %s" % (("%.2f h" % (duration / 3600)) if duration >= 3 * 3600 else
                                  ("%.1f min" % (duration / 60)) if duration >= 600 else ("%.1f s" % duration)))
    distance = result.get("distance_m")
    if distance is not None:
        parts.append("distance %s" % _metres(distance))
    if result.get("vehicle") != "asv":
        n = result.get("inversions", 0)
        parts.append("%d inversion%s" % (n, "" if n == 1 else "s"))
    discrete = result.get("discrete")
    if discrete:
        parts.append("T_Λ %.2f s (discrete) vs T_σ %.2f s" % (discrete["travel_time_s"], duration))
    miss = _stat(result, "replay_goal_distance_m")
    if miss is not None:
        parts.append("open-loop replay ends %s from the goal%s" % (
            _metres(miss), ", aground" if _stat(result, "replay_grounded") else ""))
    return " · ".join(parts)


def _save(fig, out_dir, name, dpi):
    """Write a figure atomically: a reader sees the old PNG or the new one, never a torn one."""
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, name)
    fd, tmp = tempfile.mkstemp(prefix="." + name + ".", suffix=".tmp", dir=out_dir)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=dpi, format="png", bbox_inches="tight", facecolor="white")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
        plt.close(fig)
    return path


def _nice_speed(value):
    """A round reference speed for the quiver key."""
    if not np.isfinite(value) or value <= 0:
        return 0.1
    exponent = math.floor(math.log10(value))
    for m in (5, 2, 1):
        if m * 10 ** exponent <= value:
            return m * 10 ** exponent
    return 10 ** exponent


def _chain(result):
    """The buoyancy inversions along waypoint -> trim -> waypoint: (t, depth, 'bottom'|'top') at each change."""
    wps, segs = result["waypoints"], result["segments"]
    events = []
    if result.get("vehicle") == "asv" or not wps:
        return events
    previous = wps[0].get("ballast_kg", 0.0)
    for i, seg in enumerate(segs):
        # A change into segment i happens at waypoint i; a change out of it at waypoint i + 1.
        for ballast, wp in ((seg.get("ballast_kg", previous), wps[i]),
                            (wps[i + 1].get("ballast_kg", previous) if i + 1 < len(wps) else None, None)):
            if ballast is None:
                continue
            where = wp if wp is not None else wps[i + 1]
            if ballast != previous:
                events.append((where["t"], where["z"], "bottom" if ballast < previous else "top"))
            previous = ballast
    return events


# ------------------------------------------------------------------------------------------------ top view

def _draw_environment(ax, result, flow, units):
    s = units.scale
    if flow and flow.get("land") is not None and flow.get("x_m"):
        land = np.array(flow["land"], dtype=float)
        if land.any():
            x, y = np.asarray(flow["x_m"]) / s, np.asarray(flow["y_m"]) / s
            ax.contourf(x, y, land, levels=[0.5, 1.5], colors=[LAND], zorder=3)
            ax.contour(x, y, land, levels=[0.5], colors=[LAND_EDGE], linewidths=1.2, zorder=3)
    env = result.get("environment") or {}
    for island in env.get("islands", []):
        if "polygon" in island:
            patch = Polygon(np.asarray(island["polygon"]) / s, closed=True)
        else:
            cx, cy = island["center"]
            a, b = island["semi_axes"]
            patch = Ellipse((cx / s, cy / s), 2 * a / s, 2 * b / s, angle=math.degrees(island.get("rotation_rad", 0)))
        patch.set(facecolor=LAND, edgecolor=LAND_EDGE, linewidth=1.2, zorder=4)
        ax.add_patch(patch)
    for zone in env.get("zones", []):
        cx, cy = zone["center"]
        ax.add_patch(Circle((cx / s, cy / s), zone["radius_m"] / s, facecolor=ZONE, alpha=0.18, edgecolor=ZONE,
                            hatch="//", linewidth=1.2, zorder=4))


def _draw_flow(ax, flow, k, units, speed_norm, arrows=22):
    x, y = np.asarray(flow["x_m"], dtype=float), np.asarray(flow["y_m"], dtype=float)
    u, v = _grid(flow["u_ms"][k]), _grid(flow["v_ms"][k])
    speed = np.hypot(u, v)
    s = units.scale
    # Land cells have no current; colour them as still water under the land patch, or Gouraud shading leaves a
    # white seam along the coast.
    mesh = ax.pcolormesh(x / s, y / s, np.nan_to_num(speed, nan=0.0),
                         shading="gouraud" if min(len(x), len(y)) > 1 else "nearest", cmap=SPEED_CMAP,
                         norm=speed_norm, zorder=1, rasterized=True)
    step_x = max(1, int(math.ceil(len(x) / arrows)))
    step_y = max(1, int(math.ceil(len(y) / arrows)))
    xs, ys = np.meshgrid(x[::step_x], y[::step_y])
    uq, vq = u[::step_y, ::step_x], v[::step_y, ::step_x]
    spacing = max((x[-1] - x[0]) / max(len(x[::step_x]) - 1, 1), (y[-1] - y[0]) / max(len(y[::step_y]) - 1, 1))
    vmax = np.nanmax(speed) if np.isfinite(speed).any() else 1.0
    scale = vmax / (0.9 * spacing / s) if vmax > 0 else 1.0
    q = ax.quiver(xs / s, ys / s, uq, vq, color="#1a1a1a", alpha=0.8, angles="xy", scale_units="xy", scale=scale,
                  width=0.0028, headwidth=3.8, zorder=2)
    return mesh, q, vmax


def _draw_path(ax, result, units, until=None, label=True):
    s = units.scale
    traj = trajectory_array(result)
    halo = [patheffects.Stroke(linewidth=4.2, foreground="white"), patheffects.Normal()]
    if until is None:
        ax.plot(traj[:, 1] / s, traj[:, 2] / s, color=PATH, lw=2.2, zorder=6, path_effects=halo,
                label="planned path" if label else None)
    else:
        done = traj[:, 0] <= until
        ax.plot(traj[:, 1] / s, traj[:, 2] / s, color=PATH, lw=1.2, ls=(0, (2, 2)), alpha=0.6, zorder=5)
        if done.any():
            ax.plot(traj[done, 1] / s, traj[done, 2] / s, color=PATH, lw=2.2, zorder=6, path_effects=halo)
            px = np.interp(until, traj[:, 0], traj[:, 1]) / s
            py = np.interp(until, traj[:, 0], traj[:, 2]) / s
            ax.plot(px, py, "o", ms=7, mfc=PATH, mec="white", mew=1.5, zorder=8)
    replay = trajectory_array(result, "replay_trajectory")
    if len(replay):
        # The plan flown open loop in the true (time-varying) forecast: where a pilot's vehicle would go.
        shown = replay if until is None else replay[replay[:, 0] <= until]
        ax.plot(shown[:, 1] / s, shown[:, 2] / s, color=REPLAY, lw=1.6, ls=(0, (5, 2)), zorder=6,
                label="open-loop replay in the true flow" if label and until is None else None)
        if until is None or len(shown) == len(replay):
            ax.plot(replay[-1, 1] / s, replay[-1, 2] / s, "X", ms=8, mfc=REPLAY, mec="white", zorder=8)
    wps = result["waypoints"]
    segs = result["segments"]
    if result.get("vehicle") != "asv":
        for i, wp in enumerate(wps[1:-1], start=1):
            dive = i < len(segs) and segs[i].get("glide_angle_rad", 0) < 0
            ax.plot(wp["x"] / s, wp["y"] / s, "v" if dive else "^", ms=5.5, mfc=DIVE if dive else CLIMB,
                    mec="white", mew=0.6, zorder=7)
    else:
        ax.plot([w["x"] / s for w in wps[1:-1]], [w["y"] / s for w in wps[1:-1]], "o", ms=3.5, mfc="white",
                mec=PATH, zorder=7)


def _draw_start_goal(ax, result, units):
    s = units.scale
    env = result.get("environment") or {}
    start = env.get("start") or result["waypoints"][0]
    ax.plot(start["x"] / s, start["y"] / s, "o", ms=9, mfc="#1a9641", mec="white", mew=1.5, zorder=9)
    goal = env.get("goal")
    if goal is None and result["waypoints"]:
        goal = dict(result["waypoints"][-1], tolerance_m=0.0)
    if goal is not None:
        if goal.get("tolerance_m", 0) > 0:
            ax.add_patch(Circle((goal["x"] / s, goal["y"] / s), goal["tolerance_m"] / s, fill=False, ls="--",
                                ec="#444444", lw=1.0, zorder=8))
        ax.plot(goal["x"] / s, goal["y"] / s, "*", ms=15, mfc="#fdae61", mec="#444444", mew=0.8, zorder=9)


def _legend_handles(result, flow):
    handles = [Line2D([], [], color=PATH, lw=2.2, label="planned path"),
               Line2D([], [], ls="", marker="o", ms=8, mfc="#1a9641", mec="white", label="start"),
               Line2D([], [], ls="", marker="*", ms=13, mfc="#fdae61", mec="#444444", label="goal (tolerance)")]
    if result.get("replay_trajectory"):
        handles.append(Line2D([], [], color=REPLAY, lw=1.6, ls=(0, (5, 2)), marker="X", mfc=REPLAY, mec="white",
                              markevery=[1], label="open-loop replay in the true flow (end)"))
    if result.get("vehicle") != "asv":
        handles += [Line2D([], [], ls="", marker="v", ms=6, mfc=DIVE, mec="white", label="node: dive"),
                    Line2D([], [], ls="", marker="^", ms=6, mfc=CLIMB, mec="white", label="node: climb")]
    env = result.get("environment") or {}
    land = flow is not None and np.array(flow.get("land") or [[0]], dtype=float).any()
    if env.get("islands") or land:
        handles.append(Patch(facecolor=LAND, edgecolor=LAND_EDGE, label="land / island"))
    if env.get("zones"):
        handles.append(Patch(facecolor=ZONE, alpha=0.3, edgecolor=ZONE, hatch="//", label="restricted zone"))
    return handles


def top_view_figure(result, flow=None):
    """The path over the currents; one panel per flow sample time when the flow varies in time."""
    xmin, xmax, ymin, ymax = _bounds(result, flow)
    units = _Axes(max(xmax - xmin, ymax - ymin), result.get("origin"))
    s = units.scale
    has_flow = bool(flow and flow.get("u_ms"))
    times = flow["times_s"] if has_flow else [None]
    multiple = has_flow and len(times) > 1
    aspect = (ymax - ymin) / max(xmax - xmin, 1e-9)
    if multiple:
        ncols = 3 if len(times) > 4 else 2
        nrows = int(math.ceil(len(times) / ncols))
        width = 5.2 * ncols
        fig, axes = plt.subplots(nrows, ncols, figsize=(width, min(4.4 * aspect, 6.5) * nrows + 1.4), squeeze=False,
                                 sharex=True, sharey=True, constrained_layout=True)
    else:
        fig, ax = plt.subplots(figsize=(9, min(max(9 * aspect, 1.0), 11) + (1.9 if aspect < 0.35 else 0.8)),
                               constrained_layout=True)
        axes = np.array([[ax]])
    norm = None
    if has_flow:
        speeds = np.hypot(np.array([_grid(g) for g in flow["u_ms"]]), np.array([_grid(g) for g in flow["v_ms"]]))
        vmax = np.nanmax(speeds) if np.isfinite(speeds).any() else 1.0
        norm = matplotlib.colors.Normalize(0.0, vmax)
    mesh = quiver = None
    first_quiver = None
    departure = result.get("departure_time_s", 0.0)
    divisor, _ = _time_axis(result.get("duration_s", 0.0))
    tunit = {3600.0: "h", 60.0: "min", 1.0: "s"}[divisor]
    for k, ax in enumerate(axes.flat):
        if k >= len(times):
            ax.set_visible(False)
            continue
        if has_flow:
            mesh, quiver, _ = _draw_flow(ax, flow, k, units, norm, arrows=16 if multiple else 22)
            first_quiver = first_quiver or quiver
        _draw_environment(ax, result, flow, units)
        _draw_path(ax, result, units, until=times[k] if multiple else None)
        _draw_start_goal(ax, result, units)
        ax.set_xlim(xmin / s, xmax / s)
        ax.set_ylim(ymin / s, ymax / s)
        ax.set_aspect("equal")
        ax.grid(True, color="white", lw=0.5, alpha=0.6)
        if multiple:
            ax.set_title("t = +%.2f %s" % ((times[k] - departure) / divisor, tunit), fontsize=10)
        if not multiple or k % axes.shape[1] == 0:
            ax.set_ylabel(units.label("y"))
        if not multiple or k >= len(times) - axes.shape[1]:
            ax.set_xlabel(units.label("x"))
    if mesh is not None:
        depths = flow.get("depths_averaged_m") or [0]
        what = ("current speed, mean over %.0f-%.0f m depth (m/s)" % (min(depths), max(depths))
                if max(depths) - min(depths) > 1e-6 else "current speed at %.0f m (m/s)" % depths[0])
        # A wide, shallow domain (a channel) gets its colourbar underneath, where it has room.
        wide = not multiple and aspect < 0.35
        fig.colorbar(mesh, ax=axes.ravel().tolist(), label=what, shrink=0.85 if not multiple else 0.6, pad=0.02,
                     location="bottom" if wide else "right", aspect=40 if wide else 20)
        ref = _nice_speed(norm.vmax * 0.6)
        axes.flat[0].quiverkey(first_quiver, 0.80, 1.025, ref, "%g m/s" % ref, labelpos="E", coordinates="axes",
                               fontproperties={"size": 8})
    if not multiple and aspect < 0.35:
        axes.flat[0].legend(handles=_legend_handles(result, flow), loc="lower center", bbox_to_anchor=(0.5, 1.02),
                            ncol=4, fontsize=8, frameon=False)
    else:
        axes.flat[0].legend(handles=_legend_handles(result, flow), loc="best", fontsize=8, framealpha=0.85)
    fig.suptitle(_title(result) + "\n" + _summary(result), fontsize=11)
    return fig


# ------------------------------------------------------------------------------------------------ 3-D view

def _seabed_under(flow, xmin, xmax, ymin, ymax, n=48):
    """The seabed of flow_samples.json resampled onto an n x n grid over the box (bilinear, the grid's edge values
    beyond it): one continuous surface, land at depth 0 and bottomless nodes at the deepest seabed. None without a
    seabed grid."""
    if not flow or flow.get("seabed_depth_m") is None or min(len(flow.get("x_m") or []),
                                                             len(flow.get("y_m") or [])) < 2:
        return None
    x, y = np.asarray(flow["x_m"], dtype=float), np.asarray(flow["y_m"], dtype=float)
    bed = _grid(flow["seabed_depth_m"])
    if bed.shape != (len(y), len(x)) or not np.isfinite(bed).any():
        return None
    bed[~np.isfinite(bed)] = np.nanmax(bed)
    land = np.array(flow.get("land") or np.zeros(bed.shape, dtype=bool), dtype=bool)
    if land.shape == bed.shape:
        bed[land] = 0.0
    bed = np.maximum(bed, 0.0)
    # np.interp wants increasing nodes; a grid written north-down or west-going is flipped first.
    if x[0] > x[-1]:
        x, bed = x[::-1], bed[:, ::-1]
    if y[0] > y[-1]:
        y, bed = y[::-1], bed[::-1]
    xq, yq = np.linspace(xmin, xmax, n), np.linspace(ymin, ymax, n)
    rows = np.array([np.interp(xq, x, row) for row in bed])
    return xq, yq, np.array([np.interp(yq, y, col) for col in rows.T]).T


def _depth_axis(path_deepest, bed):
    """A piecewise-linear depth axis: (depth knots, axis knots), so that the dive profile and the seabed relief both
    show. The path's band keeps its own scale; a seabed much deeper than the path is drawn compressed below it, the
    empty water between them squeezed to a sliver, so that the relief gets as much height as the dives."""
    top = max(path_deepest * 1.1, 1.0)
    if bed is None or bed.max() <= 2.0 * top:
        deepest = top if bed is None else max(top, bed.max() * 1.02)
        return np.array([0.0, deepest]), np.array([0.0, deepest])
    lo, hi = bed.min(), bed.max() * 1.02
    gap_end = lo - 0.1 * (hi - lo)
    if gap_end > 1.5 * top:
        return np.array([0.0, top, gap_end, hi]), np.array([0.0, top, 1.15 * top, 2.15 * top])
    return np.array([0.0, top, hi]), np.array([0.0, top, 2.0 * top])


def _depth_ticks(depths, axis):
    """Round depths on each band of a depth axis, as (axis positions, labels)."""
    from matplotlib.ticker import MaxNLocator

    ticks = []
    for k in range(len(depths) - 1):
        span = axis[k + 1] - axis[k]
        if span < 0.2 * axis[-1]:
            continue  # a squeezed band (empty water) gets no ticks of its own
        found = MaxNLocator(nbins=4 if k == 0 else 3).tick_values(depths[k], depths[k + 1])
        ticks += [d for d in found if depths[k] <= d <= depths[k + 1]
                  and all(abs(d - t) > 0.08 * (depths[k + 1] - depths[k]) for t in ticks)]
    ticks = sorted(set(ticks))
    return np.interp(ticks, depths, axis), ["%.0f" % d for d in ticks]


def view_3d_figure(result, flow=None):
    """The path in 3-D (depth down) over the seabed as one surface under the whole path, seen from its side."""
    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the projection)

    traj = trajectory_array(result)
    dxmin, dxmax, dymin, dymax = _bounds(result, flow)
    # The path's neighbourhood, not the whole domain: a 3-D box flattens a small path in a large domain.
    pad = 0.25 * max(np.ptp(traj[:, 1]), np.ptp(traj[:, 2]), 1.0)
    xmin, xmax = max(dxmin, traj[:, 1].min() - pad), min(dxmax, traj[:, 1].max() + pad)
    ymin, ymax = max(dymin, traj[:, 2].min() - pad), min(dymax, traj[:, 2].max() + pad)
    units = _Axes(max(xmax - xmin, ymax - ymin), result.get("origin"))
    s = units.scale
    fig = plt.figure(figsize=(10, 7.5))
    # Inset from the figure's edges: a 3-D axes' labels otherwise fall outside the canvas.
    ax = fig.add_axes([0.07, 0.0, 0.86, 0.93], projection="3d")
    # Drawn in call order: the path lies above the seabed and the view is from above, so the surface goes first and
    # the path always shows over it (mplot3d's own depth sort puts the large surface in front).
    ax.computed_zorder = False
    seabed = _seabed_under(flow, xmin, xmax, ymin, ymax)
    depths, axis = _depth_axis(traj[:, 3].max(), None if seabed is None else seabed[2])
    zmap = lambda z: np.interp(z, depths, axis)  # noqa: E731
    if seabed is not None:
        xq, yq, bed = seabed
        X, Y = np.meshgrid(xq / s, yq / s)
        colours = plt.get_cmap("YlOrBr")(0.15 + 0.6 * (bed - bed.min()) / max(np.ptp(bed), 1e-9))
        ax.plot_surface(X, Y, zmap(bed), facecolors=colours, alpha=0.8, linewidth=0, antialiased=True,
                        rcount=len(yq), ccount=len(xq), shade=True)
    env = result.get("environment") or {}
    inside = lambda cx, cy: xmin <= cx <= xmax and ymin <= cy <= ymax  # noqa: E731
    for island in env.get("islands", []):
        if "polygon" in island:
            poly = np.asarray(island["polygon"] + [island["polygon"][0]], dtype=float)
        else:
            a, b = island["semi_axes"]
            th = np.linspace(0, 2 * np.pi, 60)
            r = island.get("rotation_rad", 0.0)
            ex, ey = a * np.cos(th), b * np.sin(th)
            poly = np.c_[island["center"][0] + ex * math.cos(r) - ey * math.sin(r),
                         island["center"][1] + ex * math.sin(r) + ey * math.cos(r)]
        if inside(*poly.mean(axis=0)):
            ax.plot(poly[:, 0] / s, poly[:, 1] / s, np.zeros(len(poly)), color=LAND_EDGE, lw=1.5)
    for zone in env.get("zones", []):
        if inside(*zone["center"]):
            th = np.linspace(0, 2 * np.pi, 60)
            ax.plot((zone["center"][0] + zone["radius_m"] * np.cos(th)) / s,
                    (zone["center"][1] + zone["radius_m"] * np.sin(th)) / s, np.zeros_like(th), color=ZONE, lw=1.5)
    ax.plot(traj[:, 1] / s, traj[:, 2] / s, np.zeros(len(traj)), color="#777777", lw=0.9, ls="--",
            label="surface projection")
    ax.plot(traj[:, 1] / s, traj[:, 2] / s, zmap(traj[:, 3]), color=PATH, lw=2.2, label="planned path")
    wps = result["waypoints"]
    ax.scatter([w["x"] / s for w in wps], [w["y"] / s for w in wps], zmap([w["z"] for w in wps]), s=14, c="black",
               depthshade=False, label="nodes")
    ax.scatter([wps[0]["x"] / s], [wps[0]["y"] / s], zmap([wps[0]["z"]]), s=70, c="#1a9641", edgecolors="white",
               depthshade=False, label="start")
    goal = env.get("goal") or wps[-1]
    ax.scatter([goal["x"] / s], [goal["y"] / s], zmap([goal["z"]]), s=160, c="#fdae61", edgecolors="#444444",
               marker="*", depthshade=False, label="goal")
    ax.set_xlim(xmin / s, xmax / s)
    ax.set_ylim(ymin / s, ymax / s)
    ax.set_zlim(axis[-1], 0.0)
    ticks, labels = _depth_ticks(depths, axis)
    ax.set_zticks(ticks)
    ax.set_zticklabels(labels)
    ax.set_box_aspect((1.0, max(min((ymax - ymin) / max(xmax - xmin, 1e-9), 2.0), 0.3), 0.6), zoom=0.92)
    ax.set_xlabel(units.label("x"), labelpad=8)
    ax.set_ylabel(units.label("y"), labelpad=8)
    broken = len(depths) > 2
    ax.set_zlabel("depth (m)" + ("; compressed below %.0f m" % depths[1] if broken else ""), labelpad=8)
    # Look at the path from its side, slightly from above.
    heading = math.degrees(math.atan2(traj[-1, 2] - traj[0, 2], traj[-1, 1] - traj[0, 1]))
    ax.view_init(elev=22, azim=heading - 70)
    handles, labels = ax.get_legend_handles_labels()
    if seabed is not None:
        handles.append(Patch(facecolor="#d08c3c", alpha=0.8, label="seabed %.0f-%.0f m%s" % (
            seabed[2].min(), seabed[2].max(), " (depth compressed)" if broken else "")))
    ax.legend(handles=handles, loc="upper left", fontsize=8)
    fig.suptitle(_title(result) + "\n" + _summary(result), fontsize=11)
    return fig


# ------------------------------------------------------------------------------------------------ depth profile

def depth_profile_figure(result, flow=None):
    """Depth against time over the along-track current, with the seabed and the buoyancy inversions."""
    traj = trajectory_array(result)
    t0 = result.get("departure_time_s", traj[0, 0] if len(traj) else 0.0)
    divisor, tlabel = _time_axis(result.get("duration_s", np.ptp(traj[:, 0]) if len(traj) else 0.0))
    fig, ax = plt.subplots(figsize=(11, 4.8), constrained_layout=True)
    deepest = traj[:, 3].max() if len(traj) else 1.0
    section = (flow or {}).get("section")
    if section and section.get("along_track_ms"):
        ts = (np.asarray(section["t_s"], dtype=float) - t0) / divisor
        zs = np.asarray(section["depths_m"], dtype=float)
        along = _grid(section["along_track_ms"]).T
        lim = np.nanmax(np.abs(along)) if np.isfinite(along).any() else 1.0
        lim = lim if lim > 0 else 1.0
        mesh = ax.pcolormesh(ts, zs, along, cmap="RdBu", norm=TwoSlopeNorm(0.0, -lim, lim), shading="gouraud",
                             rasterized=True, zorder=0)
        fig.colorbar(mesh, ax=ax, label="along-track current (m/s)\n+ with the vehicle, − against", pad=0.01)
        bed = np.asarray([np.nan if b is None else b for b in section.get("seabed_depth_m", [])], dtype=float)
        if len(bed) == len(ts) and np.isfinite(bed).any() and np.nanmin(bed) < zs.max():
            bottom = max(np.nanmax(bed), zs.max()) * 1.05
            ax.fill_between(ts, bed, bottom, color=LAND, edgecolor=LAND_EDGE, lw=1.0, zorder=2, label="seabed")
        deepest = max(deepest, zs.max()) / 1.05
    ax.plot((traj[:, 0] - t0) / divisor, traj[:, 3], color="black", lw=1.8, zorder=5, label="depth")
    wps = result["waypoints"]
    ax.plot([(w["t"] - t0) / divisor for w in wps], [w["z"] for w in wps], "o", ms=4, mfc="white", mec="black",
            zorder=6, label="nodes (trim changes)")
    events = _chain(result)
    bottoms = [(t, z) for t, z, kind in events if kind == "bottom"]
    tops = [(t, z) for t, z, kind in events if kind == "top"]
    if bottoms:
        ax.plot([(t - t0) / divisor for t, _ in bottoms], [z for _, z in bottoms], "^", ms=9, mfc=CLIMB,
                mec="white", zorder=7, label="inversion: pump out, climb (costs ∝ depth)")
        for t, z in bottoms:
            ax.annotate("%.0f m" % z, ((t - t0) / divisor, z), textcoords="offset points", xytext=(0, -13),
                        ha="center", fontsize=7.5, color=CLIMB, zorder=8)
    if tops:
        ax.plot([(t - t0) / divisor for t, _ in tops], [z for _, z in tops], "v", ms=9, mfc=DIVE, mec="white",
                zorder=7, label="inversion: flood, dive")
    discrete = result.get("discrete")
    if discrete and discrete.get("schedule_s"):
        for ts_ in discrete["schedule_s"]:
            ax.axvline((ts_ - t0) / divisor, color="#555555", lw=0.6, ls=":", zorder=1)
    ax.set_xlim(0, max((traj[-1, 0] - t0) / divisor, 1e-9))
    ax.set_ylim(deepest * 1.05 if deepest > 0 else 1.0, 0.0)
    ax.set_xlabel(tlabel)
    ax.set_ylabel("depth (m)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), fontsize=8, frameon=False, ncol=5)
    ax.set_title(_title(result) + "\n" + _summary(result), fontsize=11)
    return fig


def side_view_figure(result, flow=None):
    """Depth against x for planar scenarios (thesis Fig. 4.4b-4.6), with the seabed."""
    traj = trajectory_array(result)
    span = np.ptp(traj[:, 1]) if len(traj) else 1.0
    units = _Axes(span, result.get("origin"))
    s = units.scale
    fig, ax = plt.subplots(figsize=(11, 4.5), constrained_layout=True)
    deepest = traj[:, 3].max()
    if flow and flow.get("seabed_depth_m") is not None and flow.get("x_m"):
        bed = _grid(flow["seabed_depth_m"])[0]
        if np.isfinite(bed).any():
            x = np.asarray(flow["x_m"]) / s
            bottom = max(np.nanmax(bed), deepest) * 1.08
            ax.fill_between(x, bed, bottom, color=LAND, edgecolor=LAND_EDGE, lw=1.0, label="seabed")
            deepest = bottom / 1.08
    ax.plot(traj[:, 1] / s, traj[:, 3], color=PATH, lw=2.0, label="planned path")
    wps = result["waypoints"]
    ax.plot([w["x"] / s for w in wps], [w["z"] for w in wps], "o", ms=4.5, mfc="white", mec="black",
            label="nodes (trim changes)")
    ax.set_ylim(deepest * 1.08 if deepest > 0 else 1.0, 0.0)
    ax.set_xlabel(units.label("x"))
    ax.set_ylabel("depth (m)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left", fontsize=8)
    ax.set_title(_title(result) + "\n" + _summary(result), fontsize=11)
    return fig


# ------------------------------------------------------------------------------------------------ ensemble

MEAN_PLAN = "#878787"


def ensemble_figure(result, flow=None):
    """The fan of an ensemble plan search (``ensemble``): the chosen plan and the plan on the ensemble mean, each
    flown open loop in every member, beside each other; a member's track ends in a dot where it arrives and a cross
    where it misses, and held-out members are dashed."""
    ensemble = result.get("ensemble") or {}
    if not ensemble.get("chosen"):
        raise PlotError("no ensemble in the result")
    xmin, xmax, ymin, ymax = _bounds(result, flow)
    for key in ("chosen", "mean_plan"):
        for member in ensemble[key]["members"]:
            for row in member.get("track") or []:
                xmin, xmax = min(xmin, row[1]), max(xmax, row[1])
                ymin, ymax = min(ymin, row[2]), max(ymax, row[2])
    units = _Axes(max(xmax - xmin, ymax - ymin), result.get("origin"))
    s = units.scale
    aspect = (ymax - ymin) / max(xmax - xmin, 1e-9)
    fig, axes = plt.subplots(1, 2, figsize=(13, min(max(6.2 * aspect, 2.5), 8) + 1.2), sharex=True, sharey=True,
                             constrained_layout=True)
    roles = [m.get("role") for m in ensemble.get("members") or []]
    total = len(roles)
    # Under the fan, the current the plans were made in at departure: where the members part is where it is strong.
    has_flow = bool(flow and flow.get("u_ms"))
    mesh = None
    if has_flow:
        speed = np.hypot(_grid(flow["u_ms"][0]), _grid(flow["v_ms"][0]))
        norm = matplotlib.colors.Normalize(0.0, np.nanmax(speed) if np.isfinite(speed).any() else 1.0)
    for ax, key, colour, name in ((axes[0], "chosen", PATH, "chosen plan"),
                                  (axes[1], "mean_plan", MEAN_PLAN, "plan on the ensemble mean")):
        plan = ensemble[key]
        if has_flow:
            mesh, _, _ = _draw_flow(ax, flow, 0, units, norm, arrows=16)
        _draw_environment(ax, result, flow, units)
        for k, member in enumerate(plan["members"]):
            track = np.array(member.get("track") or [], dtype=float)
            if not len(track):
                continue
            held = k < total and roles[k] == "held_out"
            ax.plot(track[:, 1] / s, track[:, 2] / s, color=colour, lw=1.0, alpha=0.7,
                    ls=(0, (4, 2)) if held else "-", zorder=5)
            ax.plot(track[-1, 1] / s, track[-1, 2] / s, "o" if member.get("arrived") else "X", ms=6, mfc=colour,
                    mec="white", zorder=7)
        _draw_start_goal(ax, result, units)
        arrived = sum(1 for m in plan["members"] if m.get("arrived"))
        ax.set_title("%s (mean of %d members): arrives in %d of %d" % (name, len(plan["basis"]), arrived,
                                                                       len(plan["members"])), fontsize=10)
        ax.set_xlim(xmin / s, xmax / s)
        ax.set_ylim(ymin / s, ymax / s)
        ax.set_aspect("equal")
        ax.grid(True, alpha=0.3)
        ax.set_xlabel(units.label("x"))
    axes[0].set_ylabel(units.label("y"))
    if mesh is not None:
        fig.colorbar(mesh, ax=axes.ravel().tolist(), label="current speed of the planning flow at departure (m/s)",
                     shrink=0.8, pad=0.02)
    axes[0].legend(handles=[Line2D([], [], color=PATH, lw=1.0, label="member replay (dashed: held out)"),
                            Line2D([], [], ls="", marker="o", mfc=PATH, mec="white", label="arrives"),
                            Line2D([], [], ls="", marker="X", mfc=PATH, mec="white", label="misses")],
                   loc="best", fontsize=8, framealpha=0.85)
    fig.suptitle(_title(result) + "\nopen loop in each ensemble member; predicted arrival %.2f"
                 % ensemble.get("predicted_arrival", 0.0), fontsize=11)
    return fig


# ------------------------------------------------------------------------------------------------ TDSP

def front_figure(result):
    """Energy against duration of the plans an arrival deadline tried (``energy_time_front``), the deadline and the
    chosen plan marked: what arriving earlier costs."""
    front = result.get("energy_time_front") or {}
    points = front.get("points") or []
    if not points:
        raise PlotError("no energy_time_front in the result")
    hours = np.array([p["duration_s"] for p in points]) / 3600.0
    energy = np.array([p["energy_J"] for p in points]) / 1000.0
    fig, ax = plt.subplots(figsize=(8, 5), constrained_layout=True)
    ax.step(hours, energy, where="post", color="#999999", lw=1.0, zorder=1)
    ax.plot(hours, energy, "o", ms=7, mfc=PATH, mec="white", zorder=3, label="plans (time price in W)")
    for h, e, p in zip(hours, energy, points):
        ax.annotate("%.3g W" % p["price_w"], (h, e), textcoords="offset points", xytext=(6, 4), fontsize=8)
    deadline = front.get("arrive_by_s")
    departure = result.get("departure_time_s", 0.0)
    if deadline is not None:
        ax.axvline((deadline - departure) / 3600.0, color="#444444", ls="--", lw=1.0,
                   label="arrival deadline (from this departure)")
    if result.get("solved"):
        ax.plot(result["duration_s"] / 3600.0, result["energy_J"] / 1000.0, "*", ms=16, mfc="#fdae61",
                mec="#444444", zorder=4, label="chosen: least energy in time")
    ax.set_xlabel("duration (h)")
    ax.set_ylabel("energy (kJ)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(_title(result) + "\nenergy against duration: less time never costs less energy", fontsize=11)
    return fig


def _pf_steps(times, values, t_end):
    """Step-plot arrays of a left-closed PF (None = not traversable) up to t_end."""
    xs, ys = [], []
    for i, (t, v) in enumerate(zip(times, values)):
        t_next = times[i + 1] if i + 1 < len(times) else t_end
        xs += [t, t_next]
        ys += [np.nan if v is None else v] * 2
    return np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)


def tdsp_figure(tdsp, nodes=None, max_nodes=6):
    """Travel time to the goal and the policy of TDSP nodes against departure time (Figs. 5.4, 5.6, 6.3)."""
    travel, policy = tdsp.get("travel_time") or {}, tdsp.get("policy") or {}
    if not travel:
        raise PlotError("TDSP result has no travel_time")
    if nodes:
        unknown = [n for n in nodes if n not in travel]
        if unknown:
            raise PlotError("--nodes: unknown node '%s'" % unknown[0])
    else:
        nodes = []
        for query in tdsp.get("queries") or []:
            for n in query.get("path") or [query.get("from")]:
                if n in travel and n not in nodes:
                    nodes.append(n)
        moving = [n for n in travel if any(v not in (None, 0) for v in travel[n]["values"])]
        nodes = [n for n in nodes if n in moving] or moving
        nodes = nodes[:max_nodes]
    breakpoints = [t for n in nodes for t in travel[n]["times"]]
    for w in tdsp.get("departure_windows") or []:
        breakpoints += [w["earliest"], w["latest"]]
    t_min, t_max = (min(breakpoints), max(breakpoints)) if breakpoints else (0.0, 1.0)
    t_end = t_max + max(0.1 * (t_max - t_min), 1.0)
    targets = sorted({n for node in nodes for n in (policy.get(node, {}).get("next") or []) if n is not None})
    palette = plt.get_cmap("tab20" if len(targets) > 10 else "tab10")
    colour = {n: palette(i % palette.N) for i, n in enumerate(targets)}

    ncols = 1 if len(nodes) == 1 else 2 if len(nodes) <= 4 else 3
    nrows = int(math.ceil(len(nodes) / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.6 * ncols, 3.6 * nrows + 0.8), squeeze=False,
                             constrained_layout=True)
    for ax, node in zip(axes.flat, nodes):
        pf = travel[node]
        xs, ys = _pf_steps(pf["times"], pf["values"], t_end)
        ax.plot(xs, ys, color="black", lw=1.8, label="travel time T(t)")
        pol = policy.get(node)
        if pol:
            for i, (t, nxt) in enumerate(zip(pol["times"], pol["next"])):
                t_next = pol["times"][i + 1] if i + 1 < len(pol["times"]) else t_end
                if nxt is not None:
                    ax.axvspan(t, t_next, ymin=0, ymax=0.07, color=colour[nxt], lw=0, zorder=3)
        for query in tdsp.get("queries") or []:
            if query.get("from") == node and query.get("travel_time") is not None:
                ax.plot(query["departure"], query["travel_time"], "o", ms=6, mfc="white", mec=PATH, mew=1.5,
                        zorder=5, label="query")
        for window in tdsp.get("departure_windows") or []:
            if window.get("from") == node and window.get("best_departure") is not None:
                ax.axvspan(window["earliest"], window["latest"], color="#fee08b", alpha=0.35, lw=0, zorder=0,
                           label="departure window")
                ax.plot(window["best_departure"], window["travel_time"], "*", ms=13, mfc="#fdae61", mec="black",
                        zorder=6, label="best departure")
        finite = ys[np.isfinite(ys)]
        top = finite.max() if finite.size else 1.0
        ax.set_ylim(-0.1 * top, top * 1.12 if top > 0 else 1.0)
        ax.set_xlim(t_min, t_end)
        ax.set_title("node %s" % node, fontsize=10)
        ax.set_xlabel("departure time t (s)")
        ax.set_ylabel("time to goal (s)")
        ax.grid(True, alpha=0.3)
        handles, labels = ax.get_legend_handles_labels()
        unique = dict(zip(labels, handles))  # several queries from one node share one legend entry
        ax.legend(unique.values(), unique.keys(), fontsize=7, loc="upper right")
    for ax in list(axes.flat)[len(nodes):]:
        ax.set_visible(False)
    if targets:
        fig.legend(handles=[Patch(color=colour[n], label=str(n)) for n in targets], title="policy: next node",
                   loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=min(len(targets), 10), fontsize=8,
                   title_fontsize=8)
    fig.suptitle("Travel time to the goal and policy against departure time (%s, %d iterations)" % (
        "converged" if tdsp.get("converged") else "NOT converged", tdsp.get("iterations", 0)), fontsize=11)
    return fig


# ------------------------------------------------------------------------------------------------ benchmarks

# The glider columns `ompl_glider benchmark` adds to every run, by their database names, with their labels: the
# same list as RunColumn in include/ompl_glider/app/RunColumns.hpp (tests/test_benchmark_cli.cpp checks both
# against a real database).
RUN_COLUMNS = {
    "energy": "energy (J)",
    "travel_time": "travel time (s)",
    "inversions": "buoyancy inversions",
    "shots": "trajectories integrated",
    "plan_consistent": "plan re-integrates consistently",
    "goal_distance": "re-integrated end to goal (m)",
}
# The run column that measures each objective (the experiment parameter `objective`).
OBJECTIVE_COLUMN = {"energy": "energy", "time": "travel_time"}
# The columns of OMPL's own that the summary reads: ompl::tools::Benchmark writes them for every run.
OMPL_RUN_COLUMNS = ("solved", "time")
# What the cost panel falls back to in a database without the glider columns (another tool's benchmark).
FOREIGN_COST_COLUMNS = ("best_cost", "solution_length")


def _column(columns, *names):
    lookup = {c.lower().replace(" ", "_"): c for c in columns}
    for name in names:
        if name in lookup:
            return lookup[name]
    return None


def benchmark_figures(db_path):
    """Planner Arena database (OMPL's benchmark schema): a summary figure per experiment, and cost against time
    when progress was recorded. Returns [(name, figure)]."""
    if not os.path.exists(db_path):
        raise PlotError("%s: no such database" % db_path)
    try:
        con = sqlite3.connect("file:%s?mode=ro" % db_path, uri=True)
        tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    except sqlite3.DatabaseError as error:
        raise PlotError("%s: not an SQLite database (%s)" % (db_path, error)) from error
    if not {"runs", "plannerConfigs", "experiments"} <= tables:
        raise PlotError("%s: not a Planner Arena database (needs tables experiments, plannerConfigs, runs)" % db_path)
    columns = [r[1] for r in con.execute("PRAGMA table_info(runs)")]
    solved_c, time_c = (_column(columns, name) for name in OMPL_RUN_COLUMNS)
    exp_columns = [r[1] for r in con.execute("PRAGMA table_info(experiments)")]
    objective_c = _column(exp_columns, "objective")
    figures = []
    for exp_id, exp_name in con.execute("SELECT id, name FROM experiments ORDER BY id").fetchall():
        objective = (con.execute('SELECT "%s" FROM experiments WHERE id = ?' % objective_c, (exp_id,)).fetchone()[0]
                     if objective_c else None)
        cost_c = _column(columns, OBJECTIVE_COLUMN.get(objective, OBJECTIVE_COLUMN["energy"]),
                         OBJECTIVE_COLUMN["time"], *FOREIGN_COST_COLUMNS)
        planners = con.execute("SELECT DISTINCT p.id, p.name FROM plannerConfigs p JOIN runs r ON r.plannerid = p.id "
                               "WHERE r.experimentid = ? ORDER BY p.id", (exp_id,)).fetchall()
        if not planners:
            continue
        labels = [name.replace("geometric_", "").replace("control_", "") for _, name in planners]
        panels = [c for c in (solved_c, time_c, cost_c) if c]
        fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 4.6), squeeze=False,
                                 constrained_layout=True)
        for ax, col in zip(axes.flat, panels):
            data = [[r[0] for r in con.execute('SELECT "%s" FROM runs WHERE experimentid = ? AND plannerid = ?' %
                                                  col, (exp_id, pid))] for pid, _ in planners]
            if col == solved_c:
                share = [100.0 * np.mean([bool(v) for v in d]) if d else 0.0 for d in data]
                bars = ax.bar(range(len(labels)), share, color="#4575b4")
                ax.bar_label(bars, fmt="%.0f%%", fontsize=8)
                ax.set_ylim(0, 110)
                ax.set_ylabel("solved runs (%)")
            else:
                clean = [[v for v in d if v is not None and np.isfinite(v)] for d in data]
                ax.boxplot([c if c else [np.nan] for c in clean], widths=0.55, medianprops={"color": PATH})
                ax.set_xticks(range(1, len(labels) + 1))
                ax.set_ylabel({time_c: "solve time (s)"}.get(col, RUN_COLUMNS.get(col, col.replace("_", " "))))
            ax.set_xticks(range(len(labels)) if col == solved_c else range(1, len(labels) + 1))
            ax.set_xticklabels(labels, rotation=25, ha="right")
            ax.grid(True, axis="y", alpha=0.3)
        runs = con.execute("SELECT COUNT(*) FROM runs WHERE experimentid = ?", (exp_id,)).fetchone()[0]
        fig.suptitle("Benchmark '%s': %d runs over %d planners" % (exp_name, runs, len(planners)), fontsize=11)
        figures.append(("benchmark_%s.png" % _slug(exp_name or str(exp_id)), fig))

        if "progress" in tables:
            pcols = [r[1] for r in con.execute("PRAGMA table_info(progress)")]
            pcost = _column(pcols, "best_cost")
            if pcost:
                fig, ax = plt.subplots(figsize=(7.5, 4.6), constrained_layout=True)
                drawn = False
                for (pid, _), label in zip(planners, labels):
                    rows = con.execute('SELECT p.runid, p.time, p."%s" FROM progress p JOIN runs r ON r.id = p.runid '
                                       'WHERE r.experimentid = ? AND r.plannerid = ? ORDER BY p.time' % pcost,
                                       (exp_id, pid)).fetchall()
                    if not rows:
                        continue
                    grid = np.unique([r[1] for r in rows])
                    series = {}
                    for run, t, c in rows:
                        series.setdefault(run, []).append((t, np.nan if c is None or not np.isfinite(c) else c))
                    # Each run's best cost so far, held between its samples, on a common time grid.
                    stacked = []
                    for samples in series.values():
                        st, sc = zip(*samples)
                        idx = np.searchsorted(st, grid, side="right") - 1
                        stacked.append(np.where(idx >= 0, np.asarray(sc)[np.clip(idx, 0, None)], np.nan))
                    stacked = np.array(stacked)
                    with np.errstate(all="ignore"):
                        import warnings
                        with warnings.catch_warnings():
                            warnings.simplefilter("ignore", RuntimeWarning)
                            med = np.nanmedian(stacked, axis=0)
                            lo, hi = np.nanpercentile(stacked, 25, axis=0), np.nanpercentile(stacked, 75, axis=0)
                    line, = ax.plot(grid, med, lw=1.8, label=label)
                    ax.fill_between(grid, lo, hi, color=line.get_color(), alpha=0.2, lw=0)
                    drawn = True
                if drawn:
                    ax.set_xlabel("time (s)")
                    ax.set_ylabel("best cost (median, 25-75 %)")
                    ax.grid(True, alpha=0.3)
                    ax.legend(fontsize=8)
                    ax.set_title("Benchmark '%s': cost against time" % exp_name, fontsize=11)
                    figures.append(("benchmark_%s_progress.png" % _slug(exp_name or str(exp_id)), fig))
                else:
                    plt.close(fig)
    con.close()
    return figures


def _slug(text):
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in text).strip("_") or "experiment"


# ------------------------------------------------------------------------------------------------ files

def plot_result(result, out_dir, flow=None, dpi=150):
    """Every figure a plan supports; returns the PNG paths."""
    written = []
    planar = is_planar(result, flow)
    if planar:
        written.append(_save(side_view_figure(result, flow), out_dir, "side_view.png", dpi))
    else:
        written.append(_save(top_view_figure(result, flow), out_dir, "top_view.png", dpi))
    if result.get("vehicle") != "asv":
        if not planar:
            written.append(_save(view_3d_figure(result, flow), out_dir, "view_3d.png", dpi))
        written.append(_save(depth_profile_figure(result, flow), out_dir, "depth_profile.png", dpi))
    if (result.get("energy_time_front") or {}).get("points"):
        written.append(_save(front_figure(result), out_dir, "pareto.png", dpi))
    if (result.get("ensemble") or {}).get("chosen"):
        written.append(_save(ensemble_figure(result, flow), out_dir, "ensemble_fan.png", dpi))
    return written


def plot_file(path, out_dir, flow_path=None, nodes=None, dpi=150):
    """Plot a result.json, a TDSP result or a Planner Arena database into out_dir; returns the PNG paths."""
    if path.endswith((".db", ".sqlite", ".sqlite3")):
        return [_save(fig, out_dir, name, dpi) for name, fig in benchmark_figures(path)]
    doc = load_json(path)
    if isinstance(doc, dict) and "travel_time" in doc and "policy" in doc:
        try:
            return [_save(tdsp_figure(doc, nodes), out_dir, "tdsp.png", dpi)]
        except PlotError as error:
            raise PlotError("%s: %s" % (path, error)) from error
    if isinstance(doc, dict) and all(key in doc for key in PINNED):
        flow = load_flow_samples(flow_path or os.path.join(os.path.dirname(os.path.abspath(path)),
                                                           "flow_samples.json"))
        if not doc["trajectory"] and not doc["waypoints"]:
            raise PlotError("%s: the plan is empty (solved: %s%s)" % (
                path, doc.get("solved"), ", " + doc["failure_reason"] if doc.get("failure_reason") else ""))
        return plot_result(doc, out_dir, flow, dpi)
    raise PlotError("%s: neither a result.json (pinned plan fields) nor a TDSP result (travel_time, policy)" % path)

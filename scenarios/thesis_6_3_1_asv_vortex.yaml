# Thesis 6.3.1: an ASV at 0.5 m/s through the timed vortex sequence, from (0.5, 1) to (8.5, 2) on a 9 x 3 grid of
# state lines (42 states), departing at t0 = 0. The thesis reports T_Lambda = 31.95 s and T_sigma = 32.53 s, with
# three loops around each of the first two vortices. docs/thesis-reproduction-tdsp.md compares our figures.
name: thesis-6.3.1-asv-vortex
vehicle: {type: asv, speed_mps: 0.5, max_heading_change_deg: 180}
flow: {type: vortex_sequence}
bounds: {x: [0, 9], y: [0, 3]}
start: {x: 0.5, y: 1, heading_deg: 0}
goal: {x: 8.5, y: 2, tolerance_m: 0.5}   # crossing the goal's state line (half-length 0.5 m) reaches it
departure_time_s: 0
objective: time
planner:
  name: PFTDSP
  time_limit_s: 1500
  params: {graph: grid, cells: "9,3", partitions: 60, horizon_s: 60, headings: 36, branches: 4}

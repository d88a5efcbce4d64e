# Thesis 6.3.1, best departure (Problems 2 and 4): the same ASV, flow, 9 x 3 grid and policy as
# thesis_6_3_1_asv_vortex.yaml, planning for the policy's exact best departure in [0, 20] s. The thesis reports
# t0* = 9 s, T_Lambda = 19.75 s and T_sigma = 20.1 s.
name: thesis-6.3.1-asv-vortex-best-departure
vehicle: {type: asv, speed_mps: 0.5, max_heading_change_deg: 180}
flow: {type: vortex_sequence}
bounds: {x: [0, 9], y: [0, 3]}
start: {x: 0.5, y: 1, heading_deg: 0}
goal: {x: 8.5, y: 2, tolerance_m: 0.5}   # crossing the goal's state line (half-length 0.5 m) reaches it
departure_time_s: 0
departure_window_s: [0, 20]
objective: time
planner:
  name: PFTDSP
  time_limit_s: 1500
  params: {graph: grid, cells: "9,3", partitions: 60, horizon_s: 60, headings: 36, branches: 4}

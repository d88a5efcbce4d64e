# Thesis 5.5.2: a 200-node PRM* roadmap over the Taylor-Green gyre sweeping east, from the bottom-left corner to the
# top-right one, departing at t0 = 0. Edges are shots at each of Q departure partitions (an unreachable partition is
# null, never a closest approach). The thesis reports 42.599 s with a loiter in the eddies (r = 1.735, 44
# iterations, 583 s to solve). The vessel's speed is not given in the thesis; we use 0.5 m/s against U = 1 m/s.
name: thesis-5.5.2-prm-taylor-green
vehicle: {type: asv, speed_mps: 0.5, max_heading_change_deg: 180}
flow: {type: taylor_green_sweeping}
bounds: {x: [0, 9.42477796], y: [0, 6.28318531]}
start: {x: 0.4, y: 0.4, heading_deg: 0}
goal: {x: 9.0, y: 5.9, tolerance_m: 0.05}
departure_time_s: 0
objective: time
planner:
  name: PFTDSP
  time_limit_s: 1500
  seed: 1
  params: {graph: prm, samples: 200, radius: 1.735, partitions: 30, horizon_s: 120, shot_tolerance_m: 0.02,
           integrator_tolerance: 1.0e-9}

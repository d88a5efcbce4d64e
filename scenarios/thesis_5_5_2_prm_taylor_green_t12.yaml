# Thesis 5.5.2 (Fig. 5.7): the roadmap, flow and policy of thesis_5_5_2_prm_taylor_green.yaml, departing at
# t0 = 12 s. The thesis shows shorter travel times than for t0 = 0, since the flow has relaxed by then.
name: thesis-5.5.2-prm-taylor-green-t12
vehicle: {type: asv, speed_mps: 0.5, max_heading_change_deg: 180}
flow: {type: taylor_green_sweeping}
bounds: {x: [0, 9.42477796], y: [0, 6.28318531]}
start: {x: 0.4, y: 0.4, heading_deg: 0}
goal: {x: 9.0, y: 5.9, tolerance_m: 0.05}
departure_time_s: 12
objective: time
planner:
  name: PFTDSP
  time_limit_s: 1500
  seed: 1
  params: {graph: prm, samples: 200, radius: 1.735, partitions: 30, horizon_s: 120, shot_tolerance_m: 0.02,
           integrator_tolerance: 1.0e-9}

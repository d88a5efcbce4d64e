# Thesis 6.3.2: the glider of appendix A (table A.1) in the vortex sequence of 6.3.1 extended over depth (the same
# flow at every depth), from (0.5, 1, 0) to (8.5, 2) at any depth. State lines become vertical state planes; the
# glider saws between the depth limits of the bounds (0 to 2 m here), inverting its ballast at each limit, and each
# inversion costs pumping energy under the pinned model. The thesis reports T_Lambda = T_sigma = 15.4 s.
name: thesis-6.3.2-glider-vortex
vehicle: {type: glider, glide_angle_deg: [10, 45], max_glide_change_deg: 180, max_heading_change_deg: 180}
flow: {type: vortex_sequence}
bounds: {x: [0, 9], y: [0, 3], z: [0, 2]}
start: {x: 0.5, y: 1, z: 0, glide_angle_deg: -30, heading_deg: 0, ballast: full}
goal: {x: 8.5, y: 2, z: 1, any_depth: true, tolerance_m: 0.5}
departure_time_s: 0
objective: time
planner:
  name: PFTDSP
  time_limit_s: 1500
  params: {graph: grid, cells: "9,3", partitions: 30, horizon_s: 60, headings: 24, glide_angles_deg: "30",
           branches: 4}

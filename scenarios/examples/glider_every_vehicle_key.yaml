# Every vehicle, departure, planner and benchmark key, on an analytic opposing current over cosine dunes in the xz
# plane (thesis 4.4.2 style). Values are illustrative, not tuned.
name: glider-every-vehicle-key
description: Opposing current that decays with depth, three dunes, every vehicle key set.
vehicle:
  type: glider
  params:                       # table A.1 overrides (GliderParams field names); unset fields keep table A.1
    g: 9.81
    J2: 0.1
    m: 11.22
    mBar: 2.0
    mbMax: 2.0
    mh: 8.22
    mf1: 2.0
    mf3: 14.0
    zp: 0.04
    KD0: 5.0
    KD: 20.0
    KL0: 0.0
    KL: 306.0
    KM0: 0.0
    KM: -36.5
  energy: {eta_pump: 1.0, eta_mass: 1.0, eta_heading: 1.0, hotel_w: 1.0}
  glide_angle_deg: [5, 45]
  max_glide_change_deg: 30
  max_heading_change_deg: 45
flow: {type: depth_decaying, surface_velocity: [-0.3, 0], decay_depth: 300}
bounds: {x: [0, 1000], y: [0, 0], z: [0, 350]}
environment:
  seabed: {type: dunes, depth: 200, amplitude: 125, count: 3}
  seabed_clearance_m: 5
departure_time_s: 0
start: {x: 50, y: 0, z: 5, glide_angle_deg: -11.459, heading_deg: 0, ballast: full}
goal: {x: 950, y: 0, z: 5, tolerance_m: 10, glide_angle_deg: 11.459, heading_deg: 0, ballast: empty}
objective: energy
planner:
  name: TrimFMT
  time_limit_s: 60
  seed: 7
  params: {num_positions: 3000}
benchmark:
  planners: [TrimFMT]
  runs: 10
  time_limit_s: 30
  memory_limit_mb: 2048

# Thesis 6.3.1 / 6.3.2: three vortices appearing in turn over a westward current of 1.2 m/s near the goal;
# time-optimal on the state-line grid (9 x 3 cells). As in 6.3.2 the vehicle is the glider in a layer extended over
# depth (3 m here), reaching the goal at any depth.
name: bench_6_3_1_vortex_sequence
vehicle: {type: glider}
flow: {type: vortex_sequence}
bounds: {x: [0, 9], y: [0, 3], z: [0, 3]}
start: {x: 0.5, y: 1.0, z: 0.5, heading_deg: 0}
goal: {x: 8.5, y: 2.0, any_depth: true, tolerance_m: 0.3}
objective: time
planner:
  name: PFTDSP
  seed: 1
  params: {graph: grid, cells: "9,3", partitions: 60, horizon_s: 60}
benchmark:
  planners: [PFTDSP, ompl::geometric::RRTstar, ompl::geometric::PRMstar, ompl::geometric::FMT, ompl::geometric::BITstar, ompl::control::SST, ompl::control::RRT, ompl::control::KPIECE1]
  runs: 10
  time_limit_s: 30
  memory_limit_mb: 4096

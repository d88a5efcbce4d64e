# Thesis 5.5.2 (Fig. 5.6): the Taylor-Green gyres sweeping east over a [0, 3 pi] x [0, 2 pi] domain; time-optimal,
# on the state-line grid (6 x 4 cells): the thesis's PRM* roadmap (graph: prm) currently aborts for a glider (an
# exception from the roadmap's edge shots escapes FlowGraph's parallelFor). The thesis's vehicle is a 2-D point; here it is the glider of
# table A.1 in a 5 m deep layer (the registry's stock planners plan on the glider state space), and the gyres turn
# at 0.4 m/s so that the glider can cross where they weaken.
name: bench_5_5_2_sweeping_taylor_green
vehicle: {type: glider}
flow: {type: taylor_green_sweeping, speed: 0.4, sweep_speed: 0.1}
bounds: {x: [0, 9.42], y: [0, 6.28], z: [0, 5]}
start: {x: 0.5, y: 0.5, z: 1, heading_deg: 45}
goal: {x: 8.9, y: 5.8, any_depth: true, tolerance_m: 0.5}
objective: time
planner:
  name: PFTDSP
  seed: 1
  params: {graph: grid, cells: "6,4", partitions: 60, horizon_s: 120}
benchmark:
  planners: [PFTDSP, ompl::geometric::RRTstar, ompl::geometric::PRMstar, ompl::geometric::FMT, ompl::geometric::BITstar, ompl::control::SST, ompl::control::RRT, ompl::control::KPIECE1]
  runs: 10
  time_limit_s: 30
  memory_limit_mb: 4096

# Thesis 7.2: time-optimal path through the time-varying EAC (the bundled synthetic forecast, 15 daily fields). The
# thesis sends a 0.3 m/s ASV 750 km from Brisbane to Sydney; here the registry's glider crosses the eddy field off
# Coffs Harbour (about 110 km, 3-4 days), where day-0 currents differ from later ones, reaching the goal at any depth.
name: bench_7_2_eac_dynamic
vehicle: {type: glider}
flow: {type: netcdf, path: ../../data/eac_hycom.nc, beyond_forecast: hold}
departure_time: "2024-01-01T00:00:00Z"
bounds: {lon: [153.4, 154.4], lat: [-31.0, -30.0], z: [0, 300]}
environment:
  seabed: {type: netcdf, path: ../../data/eac_bathymetry.nc}
start: {lon: 153.6, lat: -30.15, z: 20}
goal: {lon: 154.2, lat: -30.85, any_depth: true, tolerance_m: 3000}
objective: time
planner:
  name: PFTDSP
  seed: 1
  params: {graph: grid, cells: "10,10", partitions: 24, horizon_s: 864000, max_edge_duration_s: 86400}
benchmark:
  planners: [PFTDSP, ompl::geometric::RRTstar, ompl::geometric::PRMstar, ompl::geometric::FMT, ompl::geometric::BITstar, ompl::control::SST, ompl::control::RRT, ompl::control::KPIECE1]
  runs: 10
  time_limit_s: 60
  memory_limit_mb: 4096

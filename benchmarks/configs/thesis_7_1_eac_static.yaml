# Thesis 7.1: energy-optimal glider path from off Newcastle (152.5E, 33.23S) to off Sydney (152E, 34.03S), about
# 100 km, through the bundled synthetic EAC forecast (data/, not a real forecast) held static at the departure, over
# its GEBCO-style bathymetry, 50-650 m deep.
name: bench_7_1_eac_static
vehicle: {type: glider}
flow: {type: netcdf, path: ../../data/eac_hycom.nc, beyond_forecast: hold}
departure_time: "2024-01-01T00:00:00Z"
bounds: {lon: [151.9, 152.7], lat: [-34.15, -33.1], z: [0, 650]}
environment:
  seabed: {type: netcdf, path: ../../data/eac_bathymetry.nc}
start: {lon: 152.5, lat: -33.23, z: 50}
goal: {lon: 152.0, lat: -34.03, z: 50, tolerance_m: 2000}
objective: energy
planner:
  name: TrimFMT
  seed: 1
  params: {frozen: true}           # the samples and edges TrimFMT derives from the scenario
benchmark:
  planners: [TrimFMT, ompl::geometric::RRTstar, ompl::geometric::PRMstar, ompl::geometric::FMT, ompl::geometric::BITstar, ompl::control::SST, ompl::control::RRT, ompl::control::KPIECE1]
  runs: 10
  time_limit_s: 60
  memory_limit_mb: 4096

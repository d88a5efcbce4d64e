# Thesis 7.2's static comparison: the passage of thesis_7_2_asv_eac.yaml planned as if the current stayed frozen at
# day 9 (t = 777600 s), then replayed open loop in the true time-varying forecast. The plan command reports where the
# replay ends (distance to the goal) or where it first leaves the water. The thesis: a plan frozen at day 0 runs
# aground after 11.35 days; one frozen at day 9 is stranded 130.2 km from the goal.
name: thesis-7.2-asv-eac-frozen-day9
vehicle: {type: asv, speed_mps: 0.3, max_heading_change_deg: 180}
flow: {type: netcdf, path: ../data/eac_hycom.nc, beyond_forecast: hold}
origin: {lon: 152.75, lat: -31.0}
bounds: {lon: [151.0, 154.5], lat: [-35.0, -27.0]}
start: {lon: 154.0, lat: -27.5, heading_deg: 180}
goal: {lon: 151.5, lat: -34.0, tolerance_m: 5000}
departure_time_s: 0
objective: time
planner:
  name: PFTDSP
  time_limit_s: 3000
  params: {graph: grid, cells: "10,20", partitions: 40, horizon_s: 1728000, headings: 36, branches: 8,
           max_edge_duration_s: 345600, shot_tolerance_m: 200,
           frozen_flow_time_s: 777600}

# Thesis 7.2: a time-optimal ASV passage at 0.3 m/s from off Brisbane (154E, 27.5S) to off Sydney (151.5E, 34S) on
# the bundled time-varying demo forecast (daily fields for 15 days, held beyond them as the thesis assumes),
# departing at the forecast's first field. The graph is a 20 x 10 grid of state lines (370 states; 10 columns east
# by 20 rows north, since the passage runs north-south). The thesis reports T_Lambda = 13.375 days and T_sigma =
# 14.7 days (an 11.25 km miss), 440.77 s for the discrete path and 642.26 s for the continuous one. The two
# frozen-flow comparisons are thesis_7_2_asv_eac_frozen_day0.yaml and thesis_7_2_asv_eac_frozen_day9.yaml.
name: thesis-7.2-asv-eac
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
           max_edge_duration_s: 345600, shot_tolerance_m: 200}

# A Slocum G2 (1000 m) 98 km north-east across the Rockall Trough between 50 m and 950 m deep, on a real GLORYS12V1
# reanalysis field (Mercator Ocean, the daily mean of 2012-01-01, every tenth node of the 1/12 deg grid: 0.83 deg
# spacing, levels 6, 35, 194, 1069 and 3868 m; data/real/, see data/README.md). The file's currents at 35, 194 and
# 1069 m at the nodes around the box are 0.009-0.098 m/s (mean 0.04-0.05 m/s): the ordinary ocean, a tenth of the
# glider's speed. The seabed is deeper than 1069 m at all of them. One time: a steady field; fill below the seabed is
# land. tests/test_real_deep_gliders.cpp plans it with these params and with none (data/README.md, docs/data.md).
name: real-glorys-rockall-slocum
vehicle:
  preset: slocum_g2_1000m
  max_glide_change_deg: 110     # a Slocum inverts through >= 2 x 18.4 deg (its shallowest glide)
  max_heading_change_deg: 45
flow: {type: netcdf, path: ../data/real/GLORYS_NA_20120101.nc}
origin: {lon: -12.5, lat: 57.75}
bounds:
  lon: [-13.4, -11.6]
  lat: [57.2, 58.3]
  z: [50, 950]
start: {lon: -13.0, lat: 57.4, z: 50}
goal: {lon: -12.0, lat: 58.1, z: 50, tolerance_m: 1000}
objective: energy
planner:
  name: TrimFMT
  time_limit_s: 60
  seed: 1
  params: {max_batches: 2}      # the first plan and one refinement, as the Hatteras missions

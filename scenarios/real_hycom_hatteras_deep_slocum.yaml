# A Slocum G2 (1000 m) 25 km east between 700 m and 950 m deep on the real HYCOM forecast off Cape Hatteras
# (GLBy0.08 expt_93.0, one field valid 2019-03-07T15:00Z, data/real/; see data/README.md), in the north-east corner of
# the file, the only place where the water a 1000 m Slocum can reach is weak: the file's currents at 700, 800, 900 and
# 1000 m there are 0.008-0.175 m/s (mean 0.07-0.15 m/s), setting south-south-west, across the route. The seabed is
# deeper than 1250 m throughout. One time: a steady field; fill below the seabed is land.
# tests/test_real_deep_gliders.cpp plans it with these params and with none (data/README.md, docs/data.md).
name: real-hycom-hatteras-deep-slocum
vehicle:
  preset: slocum_g2_1000m
  max_glide_change_deg: 110     # a Slocum inverts through >= 2 x 18.4 deg (its shallowest glide)
  max_heading_change_deg: 45
flow: {type: netcdf, path: ../data/real/hycom_glby_930_2019030712_t003_uv3z.nc}
origin: {lon: -74.56, lat: 35.60}
bounds:
  lon: [-74.72, -74.40]
  lat: [35.56, 35.64]
  z: [700, 950]
start: {lon: -74.70, lat: 35.60, z: 700}
goal: {lon: -74.42, lat: 35.60, z: 700, tolerance_m: 1000}
objective: energy
planner:
  name: TrimFMT
  time_limit_s: 60
  seed: 1
  params: {max_batches: 2}      # the first plan and one refinement, as the other Hatteras missions

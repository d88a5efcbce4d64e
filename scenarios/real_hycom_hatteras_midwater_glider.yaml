# A glider 21 km north-north-east between 1000 m and 1900 m deep on the real HYCOM forecast off Cape Hatteras
# (GLBy0.08 expt_93.0, one field valid 2019-03-07T15:00Z, data/real/; see data/README.md), in the south-east corner
# of the file, below and south-east of the Gulf Stream. There the file's currents at 1000, 1250, 1500 and 2000 m are
# 0.004-0.153 m/s (mean 0.03-0.11 m/s, eastward at 1000 m turning north-east below). The seabed is deeper than 2000 m
# throughout. The thesis glider (table A.1, no depth rating) stands in for a deep glider, the real presets being rated
# to 1000 m. One time: a steady field; fill below the seabed is land.
name: real-hycom-hatteras-midwater-glider
vehicle:
  preset: thesis
  max_glide_change_deg: 110
  max_heading_change_deg: 45
flow: {type: netcdf, path: ../data/real/hycom_glby_930_2019030712_t003_uv3z.nc}
origin: {lon: -74.40, lat: 34.46}
bounds:
  lon: [-74.48, -74.32]
  lat: [34.36, 34.56]
  z: [1000, 1900]
start: {lon: -74.46, lat: 34.38, z: 1000}
goal: {lon: -74.34, lat: 34.54, z: 1000, tolerance_m: 1000}
objective: energy
planner:
  name: TrimFMT
  time_limit_s: 60
  seed: 1
  params: {max_batches: 2}      # the first plan and one refinement, as the other Hatteras missions

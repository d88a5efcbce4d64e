# A glider 54 km north between 2000 m and 2900 m deep on the real HYCOM forecast off Cape Hatteras (GLBy0.08 expt_93.0,
# one field valid 2019-03-07T15:00Z, data/real/; see data/README.md), in the file's weakest water: its easternmost
# columns (74.40-74.32 W), under the Gulf Stream, where the seabed is deeper than 3000 m. There the file's currents
# at 2000, 2500 and 3000 m are 0.006-0.095 m/s (mean 0.04-0.05 m/s), about a twentieth of the glider's speed: the
# ordinary deep ocean. No real glider preset dives this deep (the Slocum G2 and Seaglider are rated to 1000 m), so the
# vehicle is the thesis glider (table A.1, no depth rating), standing in for a deep glider. The file is one time: a
# steady field; its fill below the seabed is land.
name: real-hycom-hatteras-abyssal-glider
vehicle:
  preset: thesis
  max_glide_change_deg: 110
  max_heading_change_deg: 45
flow: {type: netcdf, path: ../data/real/hycom_glby_930_2019030712_t003_uv3z.nc}
origin: {lon: -74.36, lat: 34.66}
bounds:
  lon: [-74.40, -74.32]
  lat: [34.38, 34.94]
  z: [2000, 2900]
start: {lon: -74.36, lat: 34.42, z: 2000}
goal: {lon: -74.36, lat: 34.90, z: 2000, tolerance_m: 1000}
objective: energy
planner:
  name: TrimFMT
  time_limit_s: 60
  seed: 1
  params: {max_batches: 2}      # the first plan and one refinement, as the other Hatteras missions

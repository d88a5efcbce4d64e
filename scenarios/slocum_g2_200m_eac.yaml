# A Slocum G2 with the 200 m pump on the bundled demo forecast and bathymetry: 21 km south-west from off Newcastle
# with the East Australian Current (1.15 m/s towards 230 deg at the start, three times the Slocum's horizontal
# speed, so the goal, towards 238 deg, lies down the current), energy-optimal, between 20 m and 180 m deep. Every key is documented
# in docs/scenario.md; the vehicle in docs/model.md.
name: slocum-g2-200m-eac
description: >-
  Slocum G2 (200 m) from off Newcastle (152.5E, 33.23S) to 152.31E, 33.33S with the EAC on the bundled demo
  HYCOM-style forecast; energy-optimal, trim-based FMT*, between 20 m and 180 m deep.
vehicle:
  preset: slocum_g2_200m
  max_glide_change_deg: 110     # a Slocum inverts through >= 2 x 18.4 deg (its shallowest glide)
  max_heading_change_deg: 45
flow:
  type: netcdf
  path: ../data/eac_hycom.nc    # relative to this file
departure_time_s: 0             # the forecast's first field
origin: {lon: 152.4, lat: -33.28}
bounds:
  lon: [152.25, 152.56]
  lat: [-33.40, -33.17]
  z: [20, 180]                  # inside the 200 m rating
environment:
  seabed: {type: netcdf, path: ../data/eac_bathymetry.nc}
  seabed_clearance_m: 10
start: {lon: 152.5, lat: -33.23, z: 20}
goal: {lon: 152.31, lat: -33.33, z: 20, tolerance_m: 1000}
objective: energy
planner:                        # no params: TrimFMT derives its samples and edges from the vehicle
  name: TrimFMT
  time_limit_s: 120
  seed: 1

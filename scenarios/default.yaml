# The default mission of `ompl_glider plan` (thesis section 7.1): an energy-optimal glide from off Newcastle to off
# Sydney across the East Australian Current, about 100 km, on the bundled demo forecast and bathymetry. Trim-based
# FMT* shoots every edge in the forecast as it evolves from the edge's start time (the thesis froze it at the
# departure; `--set frozen=true` does that for comparison).
# Every key is documented in docs/scenario.md.
name: default
description: >-
  Glider from off Newcastle (152.5E, 33.23S) to off Sydney (152.0E, 34.03S) across the EAC on the bundled demo
  HYCOM-style forecast (thesis 7.1) with a Slocum G2 (1000 m); energy-optimal, trim-based FMT*, between 50 m and
  650 m deep.
vehicle:
  preset: slocum_g2_1000m       # a real glider, so that the Slocum export is a mission a pilot can load
                                # (docs/model.md); the thesis scenarios keep the table A.1 glider
  max_glide_change_deg: 110     # a Slocum inverts through >= 2 x 18.4 deg (its shallowest glide), so the
                                # thesis's 30 deg would forbid every inversion
  max_heading_change_deg: 45
flow:
  type: netcdf
  path: ../data/eac_hycom.nc    # relative to this file
  beyond_forecast: error
departure_time_s: 0             # the forecast's first field
origin: {lon: 152.25, lat: -33.63}  # midway between start and goal
bounds:
  lon: [151.8, 152.8]
  lat: [-34.3, -32.95]
  z: [50, 650]                  # thesis 7.1.1: nodes between 50 m and 650 m deep
environment:
  seabed: {type: netcdf, path: ../data/eac_bathymetry.nc}
  seabed_clearance_m: 10
start: {lon: 152.5, lat: -33.23, z: 50}
goal: {lon: 152.0, lat: -34.03, z: 50, tolerance_m: 2000}
objective: energy
planner:                        # no params: TrimFMT derives its samples and edges from the vehicle, the depth band
  name: TrimFMT                 # and the current, and prints what it chose
  time_limit_s: 110             # so that the whole run (forecast, plan, checks, replay, plots) stays under 2 min
  seed: 1

# A surface vessel (z is fixed at 0) in the time-varying vortex sequence of thesis 6.3.1, time-optimal, with a
# departure window for the exact best-departure search of the TDSP planners (thesis ch. 6), planned by PFTDSP.
name: asv-time-window
vehicle: {type: asv, speed_mps: 0.5, max_heading_change_deg: 180}
flow: {type: vortex_sequence}
bounds: {x: [0, 9], y: [0, 3]}
start: {x: 0.5, y: 1.5, heading_deg: 0}
goal: {x: 8.5, y: 1.5, tolerance_m: 0.2}
departure_time_s: 0
departure_window_s: [0, 20]
objective: time
planner: {name: PFTDSP}

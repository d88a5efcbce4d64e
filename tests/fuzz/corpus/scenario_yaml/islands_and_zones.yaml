# Obstacles of every kind (thesis 4.4.3 style): an elliptical island, a polygon island (non-convex is fine), and
# restricted zones over the eyes of a source and a sink vortex. The goal accepts any depth.
name: islands-and-zones
flow: {type: source_sink, source_center: [300, 0], sink_center: [700, 0], strength: 200, circulation: 200}
bounds: {x: [0, 1000], y: [-300, 300], z: [0, 100]}
environment:
  seabed: {type: flat, depth: 120}
  seabed_clearance_m: 5
  islands:
    - {center: [500, 0], semi_axes: [80, 40], rotation_deg: 20}
    - polygon: [[150, 150], [250, 150], [250, 250], [200, 200], [150, 250]]
  zones:
    - {center: [300, 0], radius: 40}
    - {center: [700, 0], radius: 40}
start: {x: 50, y: -100, z: 5}
goal: {x: 950, y: 100, tolerance_m: 15, any_depth: true}

# An inline gridded seabed: depth rows, one per y, each with one value per x (m, positive down; <= 0 is land).
# Between nodes the depth is linear on each cell's two triangles, exactly as the collision checker sees it.
name: grid-seabed
flow: {type: uniform, velocity: [0.05, 0.02, 0]}
bounds: {x: [0, 2000], y: [0, 1000], z: [0, 250]}
environment:
  seabed:
    type: grid
    x: [0, 500, 1000, 1500, 2000]
    y: [0, 500, 1000]
    depth:
      - [220, 200, 150, 200, 220]
      - [230, 180, -5, 180, 230]
      - [240, 210, 160, 210, 240]
  seabed_clearance_m: 10
start: {x: 100, y: 500, z: 20}
goal: {x: 1900, y: 500, z: 20, tolerance_m: 20}

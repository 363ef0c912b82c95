# A tiny world for tests and smoke runs: a 6 km square, the four corner AUVs, short episodes.
name: tiny
env:
  area_m: 6000.0
  max_steps: 40
drift:
  drift: library
  target_speed: 1.0
map:
  cell_m: 1000.0
  visual_cells: 3

# The paper's scenario (Sensors 2022, 22, 8562, §4.1-§4.2), with our reading of its open points
# (docs/design.md: "The world", "Drift", "Exploration map and features"). Every field not
# named here takes its documented default.
name: paper
env:
  area_m: 20000.0          # 20 km x 20 km
  num_agents: 4            # starts at the four corners (eq. 6)
  step_s: 120.0            # 2 min
  max_speed_mps: 4.0
  min_separation_m: 50.0
  sonar: disk
  sonar_range_m: 1000.0
  position_noise_m: 20.0
  max_steps: 400
  observation: coords
drift:
  drift: library           # real drifter windows (shipped Barents Sea library)
  target_speed: 1.0        # speed class, m/s (1, 2 or 3 in the paper)
map:
  cell_m: 1000.0
  map_memory_steps: 50     # t_m (§4.2)
  visual_cells: 10         # l_m (§4.2)
  features: rays
reward:
  shared_reward: true

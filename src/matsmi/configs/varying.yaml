# The paper's world with a speed class drawn per episode (1, 2 or 3 m/s, uniformly) and AUV
# starts moved per episode by up to 2 km from the corners: a search where the setting is
# known at the start (observed) but differs between searches, so one fixed plan cannot fit
# every episode (docs/results/varying.md).
name: varying
env:
  start_spread_m: 2000.0
  observe_target_speed: true
drift:
  drift: library
  target_speed_choices: [1.0, 2.0, 3.0]

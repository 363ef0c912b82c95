# The paper's world with a synthetic tidal drift (M2 ellipse + residual + OU noise), for
# controlled studies that should not depend on a particular drifter record.
name: synthetic
drift:
  drift: synthetic
  target_speed: 1.0

# The measured-currents world (docs/worlds-currents.md): the paper's world (4 AUVs,
# 20 km, 2-minute steps, 4 m/s, 1 km sonar) drifting through the MARACOOS HF-radar field as the
# studies use it (drift: field, scaled to 1 m/s), where the field is only the forecast: each
# episode's truth adds an error field drawn from the file's own u_err/v_err maps, and every AUV
# measures the true current where it is. The field path names the file matsmi ships, as it lies in
# the repository: it is found in the installed package from any folder.
name: measured-currents
env:
  area_m: 20000.0
  num_agents: 4
  step_s: 120.0
  max_speed_mps: 4.0
  min_separation_m: 50.0
  sonar: disk
  sonar_range_m: 1000.0
  position_noise_m: 20.0
  max_steps: 400
  observation: coords
  measure_currents: true
drift:
  drift: field
  field_path: src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc
  target_speed: 1.0
  current_error: true

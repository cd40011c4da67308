# The pilot's question with uncertain inputs (issue 18): how likely is the arrival 20 km east,
# and by when? The case of pilot-20km-east.yaml (east-sea-60kg from 37.5 N 130.9 E, a current
# from the north), with the current's speed and direction, the drag and the buoyancy used
# drawn from distributions. Each sample flies the mission as `glidekit plan` does.
#   glidekit montecarlo data/runs/montecarlo-pilot.yaml --out mc-pilot/montecarlo.csv
#   glidekit plot mc-pilot      # histograms and the probability of arrival against time
name: montecarlo-pilot
description: pilot-20km-east with an uncertain current, drag and buoyancy; arrival by 20:00Z
vehicle: {builtin: east-sea-60kg}
ocean:
  builtin: east-sea-summer
  latitude_deg: 37.5
  longitude_deg: 130.9
  current: {type: uniform, speed_m_s: 0.3, direction_deg: 180}
mission:
  yoyo: {climb_depth_m: 10, dive_depth_m: 200, pitch_deg: 35, buoyancy_fraction: 1.0}
  start_utc: 2026-06-01T00:00:00Z
  waypoints:
    - {name: east-20km, x_m: 20000, y_m: 0, radius_m: 500}
  surface_every_h: 3
simulation: {builtin: default}
output: {builtin: default}
montecarlo:
  samples: 40
  seed: 1
  # evaluator: mission is the default for a run with waypoints
  arrive_by_utc: 2026-06-01T20:00:00Z   # "how likely is arrival by 20:00 UTC?"
  inputs:
    # The forecast current: 0.3 m/s +/- 0.05 (1 sigma), from the north +/- 15 deg.
    ocean.current.speed_m_s: {distribution: truncated_normal, mean: 0.3, std: 0.05, min: 0.15, max: 0.45}
    ocean.current.direction_deg: {distribution: normal, mean: 180, std: 15}
    # The drag not in the model (fouling, a lost fairing): the locked propeller's drag area
    # (0.0033 m2 as built) times a lognormal factor of median 1, sigma 0.5 (x1.65 at 1 sigma).
    vehicle.appendages[0].cd_area_m2: {distribution: lognormal, median: 0.0033, sigma: 0.5}
    # The share of the engine's stroke the pilot commands: the speed through the water.
    mission.yoyo.buoyancy_fraction: {distribution: uniform, min: 0.8, max: 1.0}

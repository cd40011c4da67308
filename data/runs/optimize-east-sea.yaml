# The seed paper's design question as an optimisation (issue 17): for east-sea-60kg in the East
# Sea summer profile, the pitch and the buoyancy stroke (the engine's half-range) that maximise
# the range over ground against a 0.7 kn head current (the East Sea's mean, [Seed]) while
# making good at least 1 kn, beside the paper's 35 deg and +/-600 cc. Every candidate is
# trimmed (glidekit trim: ballast for neutral at the middle of the band, level at mid-travel)
# and evaluated by steady glides; the optimum is flown by the 6-DOF (docs/optimisation.md).
# Result (docs/user-guide.md, sec. 5): infeasible. Making good 1 kn needs a stroke (~+/-1.6 l)
# that the nose-mounted engine cannot reverse before the surface at the 10 m inflection
# (engine_reverses, flown in 6-DOF, 1 m of clearance) nor the 10 kg moving mass turn
# (moving_mass_trims); the best design that meets both (42.6 deg, +/-907 cc) makes good 0.59 kn.
#   glidekit optimize data/runs/optimize-east-sea.yaml --out out/optimize-east-sea
#   glidekit plot out/optimize-east-sea
name: optimize-east-sea
description: pitch and stroke of east-sea-60kg for the most range at 1 kn made good in 0.7 kn
vehicle: {builtin: east-sea-60kg}
ocean: {builtin: east-sea-summer}
mission:
  heading_deg: 0
  yoyo:
    climb_depth_m: 10
    dive_depth_m: 200
    pitch_deg: 35
    buoyancy_fraction: 1.0
    cycles: 2
  thruster: {mode: off}
simulation: {builtin: default}
output: {builtin: default}
optimize:
  variables:
    - {key: mission.yoyo.pitch_deg, min: 15, max: 55, start: 35}
    # +/-200 cc to +/-2400 cc (0.3-4 % of the displacement; the paper's +/-600 cc is 1 %).
    - {key: vehicle.buoyancy_engine.range_m3, min: 0.0002, max: 0.0024, start: 0.0006}
  objective: {maximize: range_km}
  current_speed_kn: 0.7
  constraints:
    min_speed_made_good_kn: 1.0
    max_mass_kg: 65
  search: {seed: 1, samples: 24, local_starts: 3, local_evaluations: 40}
  verify: {cycles: 3}
  pareto:
    samples: 160
    fronts:
      - {name: endurance-speed, x: horizontal_speed_m_s, y: endurance_days}
      - {name: range-smg-1kn, x: speed_made_good_m_s, y: range_km, current_speed_kn: 1.0}

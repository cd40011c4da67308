# The LABORATORY model of Leonard & Graver, not a real Slocum's drag: its K_D0 = 2.15 kg/m is
# about a third of the drag a real Slocum shows in flight (slocum-g2.yaml, calibrated on a
# Slocum flight record: K_D0 = 7.7 kg/m, C_d0 = 0.15 on S = 0.1 m2).
# slocum-like: the Leonard & Graver parameter set (validation.md sec. 3; Leonard, N. E. and
# Graver, J. G. (2001), "Model-based feedback control of autonomous underwater gliders", IEEE
# J. Oceanic Eng. 26(4), 633-645; Graver (2005), PhD thesis, Princeton): hull mass 40 kg,
# movable mass 9 kg at r_p3 = 0.05 m, displaced mass 50 kg, inertia diag(4, 12, 11) kg m^2,
# lift-drag hydrodynamics. The hull is a plain cylinder of the Slocum G2's size (1.5 m long,
# 0.22 m diameter; glider-facts.md) whose displaced volume is given, not derived.
name: slocum-like
hull:
  type: cylinder
  length_m: 1.5
  diameter_m: 0.22
  # 50 kg of water at 1025 kg/m3 (Leonard & Graver's displaced mass m = 50 kg).
  displaced_volume_m3: 0.0487805
fins:
  - name: rudder
    vertical: true
    panels: 1
    span_m: 0.25
    root_chord_m: 0.10
    tip_chord_m: 0.06
    station_m: 1.35
    movable: true
    max_deflection_deg: 30
components:
  # m_h = 40 kg with its CG at the CB and J_h = diag(4, 12, 11) (Leonard & Graver's hull).
  - name: hull (m_h)
    mass_kg: 40.0
    position_m: [0.75, 0.0, 0.0]
    inertia_kg_m2: [4.0, 12.0, 11.0]
  # 40 + 9 = 49 kg against 50 kg displaced: Graver's point-mass ballast m_w at the CB, 1 kg,
  # makes the vehicle neutral with the engine at neutral.
  - name: ballast (m_w)
    mass_kg: 1.0
    position_m: [0.75, 0.0, 0.0]
moving_mass:
  # m-bar = 9 kg, r_p3 = 0.05 m below the CB; travel +/-0.10 m about the CB (a choice: the
  # published set gives no limits).
  mass_kg: 9.0
  travel_m: 0.20
  station_m: 0.75
  z_m: 0.05
buoyancy_engine:
  range_m3: 0.0005
  position_m: [0.75, 0.0, 0.0]
battery:
  # CHOICE: Leonard & Graver's set gives no battery or hotel load. This laboratory model has a
  # Slocum G2's size, so it carries a real Slocum's pack and hotel load (glider-facts.md, "A
  # measured Slocum energy budget"), as slocum-g2 does, rather than east-sea-60kg's 17 MJ pack
  # and 0.5 W, which it took when these sections were absent: 3381 Wh, 90 % usable.
  capacity_wh: 3381
  usable_fraction: 0.9
hotel:
  # Same budget: 1.31 W diving, 1.00 W climbing, 5.5498 W at the surface (satellite link).
  dive_w: 1.31
  climb_w: 1.00
  surface_w: 5.5498
hydro:
  model: lift-drag
  K_L0: 0
  K_L: 132.5
  K_D0: 2.15
  K_D: 25
  K_M0: 0
  K_M: -100
  K_Omega: -50
  added_mass_kg: [5, 60, 70]
  # CHOICE: stall at 20 deg (the default is 15 deg): this laboratory set's shallowest glide is
  # at alpha = sqrt(K_D0/K_D) = 16.8 deg (validation.md sec. 3), inside its own model. The
  # lateral terms (K_beta, K_MR, K_MY, the rudder, the crossflow and the quadratic rotational
  # damping) are not in the published set and come from the geometry (hydro_schema.hpp).
  stall_deg: 20

# east-sea-60kg: the reference glider of the seed paper (an optimal design of an underwater
# glider for the East Sea of Korea, combining a buoyancy engine and a thruster;
# ../shared/reference/paper-figures.md). The paper gives: 60 kg in all, a torpedo hull with a
# Myring nose and tail, a 10 kg moving battery with 15 cm of travel, a +/-600 cc hydraulic
# engine with an 18 cm piston, up to 20 kg of battery, wings and a rudder, a Tecnadyne
# Model 300 class thruster, 200 m rating, coefficients by Prestero's method.
# Every number the paper does not give is a glidekit choice, marked CHOICE with its reason
# (docs/vehicles.md repeats them). None was tuned to reproduce a figure of the paper.
name: east-sea-60kg
# Paper (design conditions): "the operating depth was limited to 200 m", the depth its engine
# was sized and tested for (0-25 bar, its eq. 6-7). A mission below it is refused.
depth_rating_m: 200
hull:
  type: myring
  # CHOICE: diameter 0.25 m and a 0.30 m elliptic nose (n = 2), 0.45 m tail at 20 deg: a
  # Slocum-like slender body (l/d = 6.1) large enough for an 18 cm piston and 20 kg of cells.
  # CHOICE: mid-body b = 0.784 m so that the displaced volume is 0.05866 m3, i.e. 60.0 kg of
  # water at 1023 kg/m3 (East Sea summer surface): neutral at the surface with the engine at
  # neutral; the +/-600 cc range is then +/-1.0 % of the displacement, as the paper states.
  a_m: 0.30
  b_m: 0.784
  c_m: 0.45
  n: 2
  tail_angle_deg: 20
  diameter_m: 0.25
  # CHOICE: an aluminium pressure hull a little stiffer than seawater (Seaglider-class hulls
  # are designed the other way; this one is not): 3.0e-6 per dbar, and the thermal expansion
  # of aluminium, 3 x 23e-6 per degC in volume.
  compressibility_per_dbar: 3.0e-6
  thermal_expansion_per_c: 6.9e-5
  reference_temperature_c: 20
wings:
  # CHOICE: a swept, tapered pair like a Slocum's: 1.0 m tip to tip, chords 0.15/0.08 m,
  # 30 deg quarter-chord sweep, placed well aft (root leading edge at station 1.00 m, as on a
  # Slocum) so that its lift moment about the CB outweighs the hull's destabilizing Munk
  # moment: with the wings 5 cm aft of the CB (an earlier choice) the 6-DOF model was
  # statically unstable in pitch and diverged (docs/vehicles.md, "pitch stability").
  - name: wings
    span_m: 1.0
    root_chord_m: 0.15
    tip_chord_m: 0.08
    sweep_deg: 30
    station_m: 1.00
fins:
  # CHOICE: a fixed vertical stabilizer above and below the tail cone (tips 0.30 m from the
  # axis, chords 0.12/0.07 m, 35 deg sweep), as on Seaglider, and a small all-moving rudder on
  # top behind it (tip 0.18 m above the axis, chords 0.07/0.05 m, +/-25 deg, as Slocum's).
  # Why a stabilizer: with a rudder alone (0.30 m, chords 0.14/0.08, at station 1.32) the fin's
  # yaw stiffness (Prestero's estimate, fin part of N_uv about +29 kg) did not cover the hull's
  # Munk moment (about -57 kg): N_uv = -27 kg, directionally unstable, and a constant 5 deg of
  # rudder spiralled at 2.3 m radius. With the stabilizer N_uv = +10.2 kg (stable; Fan &
  # Woolsey 2013 size the vertical stabilizer for this) and the steady turn at -35 deg pitch and
  # 300 cc has a radius of 21 m at 5 deg of rudder, 10 m at 10 deg and 4.4 m at 25 deg
  # (glidekit steady --rudder-deg). It costs 6.5 % more drag at 0.6 m/s (C_D on the frontal
  # area 0.280 -> 0.298), and keeps C_D under 0.4 down to 0.2 m/s in 1 degC water.
  - name: stabilizer
    vertical: true
    panels: 2
    span_m: 0.60
    root_chord_m: 0.12
    tip_chord_m: 0.07
    sweep_deg: 35
    station_m: 1.35
  - name: rudder
    vertical: true
    panels: 1
    span_m: 0.18
    root_chord_m: 0.07
    tip_chord_m: 0.05
    sweep_deg: 20
    station_m: 1.46
    movable: true
    max_deflection_deg: 25
appendages:
  # Drag-only appendages (hydro/drag_buildup.hpp: D = 1/2 rho (C_D A) u|u| at the position).
  # The paper's figures (not in the text we have) may show more; only what the text names is
  # here. No antenna mast: the GPS/Iridium antenna is taken to sit in the upper stabilizer, as on
  # the Slocum the design is based on (CHOICE; a mast would add drag and a nose-up moment).
  # CHOICE: the Tecnadyne Model 300 class thruster at the tail, idle while gliding: a locked
  # 0.10 m propeller whose blades cover ~30 % of the disc at C_D ~ 1.2 (a flat plate broadside,
  # Hoerner 1965, ch. 3) = 0.0028 m2, plus the friction of its duct and hub ~0.0005 m2.
  - name: thruster (locked propeller, duct)
    cd_area_m2: 0.0033
    position_m: [1.534, 0.0, 0.0]
  # CHOICE: an unpumped CTD (the paper's glider observes T and S; Slocum-class sensor) as a
  # 5 cm cylinder standing out of the hull top at station 0.40 m, axial C_D ~ 0.8 on its
  # frontal area pi (0.025)^2 (a blunt short cylinder, Hoerner 1965, ch. 3) = 0.0016 m2.
  - name: CTD
    cd_area_m2: 0.0016
    position_m: [0.40, 0.0, -0.15]
components:
  # CHOICE: masses and stations of a plausible internal layout adding to 50 kg fixed with the
  # fixed battery pack (10 kg) and the ballast (2.5 kg) below (+10 kg moving pack = 60 kg).
  # Stations are metres aft of the nose tip; z is positive down.
  - name: pressure hull, nose and tail fairings
    mass_kg: 19.0
    position_m: [0.75, 0.0, 0.0]
    box_m: [1.40, 0.25, 0.25]
  - name: buoyancy engine (18 cm piston, pump, oil, valve)
    mass_kg: 8.0
    position_m: [0.22, 0.0, 0.0]
    box_m: [0.25, 0.18, 0.18]
  - name: moving-mass drive (ball screw, motor)
    mass_kg: 3.0
    position_m: [0.98, 0.0, 0.0]
  - name: control board and electronics
    mass_kg: 2.0
    position_m: [1.05, 0.0, -0.02]
  - name: CTD and sensors
    mass_kg: 1.5
    position_m: [0.40, 0.0, -0.03]
  - name: wings
    mass_kg: 2.0
    position_m: [1.09, 0.0, 0.0]
  - name: tail fins, rudder and servo
    mass_kg: 0.5
    position_m: [1.40, 0.0, -0.10]
  - name: thruster (Tecnadyne Model 300 class)
    mass_kg: 1.5
    position_m: [1.52, 0.0, 0.0]
battery:
  # Paper: 400 cells of 3.7 V, 3200 mAh (17 MJ; the text's "3200 mWh" is read as mAh, the only
  # reading that gives its 17 MJ), "up to 20 kg of battery", of which the 10 kg moving mass is a
  # lithium-ion pack. CHOICE: 50 g a cell (an 18650 of 3.2 Ah weighs 47-48 g, plus its share of
  # the pack's frame and wiring), so the 400 cells weigh the paper's 20 kg: 200 in the moving
  # pack (10 kg), the other 200 in a fixed pack (10 kg) ahead of it, 4 cm below the axis.
  cells: 400
  cell_voltage_v: 3.7
  cell_capacity_ah: 3.2
  cell_mass_kg: 0.05
  packs:
    - name: fixed pack
      position_m: [0.50, 0.0, 0.04]
      box_m: [0.25, 0.16, 0.12]
    - name: moving pack
      cells: 200
      moving: true
hotel:
  # CHOICE: 0.5 W in every phase, close to the 0.46 W the paper's 23.2 days imply beside its
  # 3935 J per 490.5 s cycle (docs/actuators-control.md, "Hotel load"); the built-in default.
  power_w: 0.5
ballast:
  # CHOICE: 2.5 kg of trim lead placed where it puts the CG under the CB with the battery at
  # mid-travel (station 0.869 m) and 4 cm below the axis: CG 10 mm below the CB.
  # `glidekit trim` sizes and places it for another sea or another design.
  mass_kg: 2.5
  position_m: [0.869, 0.0, 0.04]
moving_mass:
  # Paper: 10 kg lithium-ion pack (battery.packs: moving pack), 15 cm total travel. CHOICE:
  # centred at station 0.80 m, 25 mm below the axis, pitch only (heading by the rudder).
  travel_m: 0.15
  station_m: 0.80
  z_m: 0.025
buoyancy_engine:
  # Paper: +/-600 cc ("total 1200 cc"), 18 cm piston (the piston is in the nose).
  range_m3: 0.0006
  position_m: [0.12, 0.0, 0.0]
thruster:
  position_m: [1.534, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
hydro:
  # Prestero's geometry method; the axial drag is the drag build-up (ITTC-1957 friction at the
  # local Reynolds number, Hoerner form factor, profile and induced drag of the wings and
  # tail fins, the appendages above; docs/hydrodynamics.md, "Drag build-up"). CHOICE: span
  # efficiency 0.8, as Merckelbach et al. (2019) use for Slocum.
  model: prestero
  span_efficiency: 0.8

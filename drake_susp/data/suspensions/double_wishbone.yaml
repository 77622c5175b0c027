# Double wishbone (SLA) corner on Chrono's generic DoubleWishbone hardpoints.
# Hardpoints, masses, inertias and the spring and shock data are copied from
# Project Chrono, data/vehicle/generic/suspension/DoubleWishbone.json
# (commit 7689fbc02d12c5419fa6acad8791100fd89979dd).
# Copyright (c) 2016, Project Chrono Development Team. BSD-3-Clause licence,
# full text in drake_susp/data/LICENSE_chrono.txt.
name: double_wishbone
template: independent
description: >
  Double wishbone: upper and lower control arms (RS arms, revolute on their
  two chassis bushings, ball joint at the upright), tie rod (SS rod on the
  steering rack); spring and shock from the chassis to the lower arm.
source:
  citation: >
    Project Chrono, generic DoubleWishbone suspension (BSD-3-Clause),
    data/vehicle/generic/suspension/DoubleWishbone.json.
  choices: >
    Spindle (14.705 kg) lumped rigidly with the upright (19.450 kg): the
    wheel spin is removed; the wheel centre is the spindle COM.  Chrono's
    arm inertias are principal moments in the arm's centroidal frame (x from
    the front to the back bushing, z normal to the arm plane); here they are
    given in the RS-arm frame (x along the hinge, z toward the apex, y
    normal), i.e. Chrono's [Ixx, Iyy, Izz] become [Ixx, Izz, Iyy].  Chrono's
    arm moments violate the triangle inequality (0.03 + 0.03 < 0.06276,
    0.4 + 0.4 < 0.8938); the normal moment is kept and the two in-plane
    moments raised to half of it (a flat plate).  Chrono's
    tie rod is a massless distance constraint; here it is an SS rod of
    0.5 kg (slender rod).  Loaded radius 309.9 mm, the unloaded radius of
    Chrono's generic Fiala tyre (rigid tyre).  Camber and toe 0 deg as in
    the file.  Bushings: our choice (see docs/kinematics.md).
units: {length: m, inertia: kg*m^2}
axes: {x: forward, y: left, z: up}
side: left
mobility: 1
hardpoints:
  wheel_center:        [-0.040, 1.100, -0.026]
  uca_chassis_front:   [0.160, 0.539, 0.243]
  uca_chassis_back:    [-0.339, 0.587, 0.249]
  uca_upright:         [-0.088, 0.808, 0.243]
  lca_chassis_front:   [0.199, 0.479, -0.206]
  lca_chassis_back:    [-0.279, 0.539, -0.200]
  lca_upright:         [-0.040, 0.898, -0.265]
  tierod_chassis:      [-0.279, 0.479, -0.026]
  tierod_upright:      [-0.220, 0.898, -0.026]
  spring_chassis:      [-0.064, 0.659, 0.094]
  spring_arm:          [-0.040, 0.718, -0.206]
  shock_chassis:       [-0.088, 0.599, 0.393]
guided_body:
  name: upright
  origin: wheel_center
  wheels:
    - side: left
      wheel_center: wheel_center
      spin_axis: [0.0, 1.0, 0.0]
      loaded_radius: 0.3099
  kingpin: {lower: lca_upright, upper: uca_upright}
  mass_elements:
    - {name: spindle, mass: 14.705, com: wheel_center,
       inertia: [0.04117, 0.07352, 0.04117, 0.0, 0.0, 0.0]}
    - {name: upright, mass: 19.450, com: [-0.040, 0.880, -0.026],
       inertia: [0.1656, 0.1934, 0.04367, 0.0, 0.0, 0.0]}
links:
  - name: upper_control_arm
    type: RS
    chassis: [uca_chassis_front, uca_chassis_back]
    guided: uca_upright
    mass: 5.813
    com: [-0.196, 0.645, 0.245]
    inertia: {frame: rod, moments: [0.03138, 0.06276, 0.03138]}
  - name: lower_control_arm
    type: RS
    chassis: [lca_chassis_front, lca_chassis_back]
    guided: lca_upright
    mass: 23.965
    com: [-0.040, 0.639, -0.224]
    inertia: {frame: rod, moments: [0.4469, 0.8938, 0.4469]}
  - name: tierod
    type: SS
    chassis: tierod_chassis
    guided: tierod_upright
    steer: true
    mass: 0.5
    inertia: {frame: rod, moments: [0.0072, 0.0072, 0.00001]}
force_elements:
  - {name: spring, type: spring, chassis: spring_chassis, body: lower_control_arm,
     point: spring_arm, stiffness: 369149.0, free_length: 0.339}
  - {name: shock, type: damper, chassis: shock_chassis, body: lower_control_arm,
     point: spring_arm, damping: 22459.0}
steering:
  rack_direction: [0.0, 1.0, 0.0]
load_cases:
  # Chosen: a rear corner of Chrono's generic vehicle (Vehicle_DoubleWishbones_ARB.json,
  # where this suspension is the rear axle).  Generic chassis 2086.52 kg with
  # its COM 0.056 m ahead of mid-wheelbase, axles at +-1.25 m: 1090 kg sprung
  # on the rear axle, 545 kg per corner; plus the upright and spindle (34.2 kg),
  # the wheel (18 kg) and a share of the arms: about 600 kg.  Chrono's own
  # spring preload (free length 0.339 m) carries 5959 N = 608 kg at design.
  # The one static corner load: load cases, compliance and the quarter-car
  # rig (sprung mass = 600 kg less the linkage's 64.4 kg) use it.
  corner_mass: 600.0          # kg at the contact patch for 1 g
  lateral_g: 0.8
  longitudinal_g: 0.8
  support: [spring]           # the coil spring carries the load (preloaded to design)
# Vehicle data (Chrono's generic vehicle, Vehicle_DoubleWishbones_ARB.json,
# where this suspension is the driven rear axle): wheelbase 2.5 m; CG height
# 0.759 m = chassis COM z 0.213 m + suspension location 0.21 m + wheel
# centre 0.026 m + tyre radius 0.3099 m.  Brake balance 0.65 front, brakes at
# the wheel (outboard), rear drive through half shafts (inboard): our choices.
# Tyre: Chrono's generic Fiala vertical stiffness 310000 N/m, the one tyre of
# this corner (K&C ride rate and the quarter-car rig).
vehicle:
  axle: rear
  wheelbase: 2.5
  cg_height: 0.759
  brake_front_share: 0.65
  drive_front_share: 0.0
  brakes: outboard
  drive: inboard
  tyre_vertical_stiffness: 310000.0   # N/m: K&C ride rate and the quarter-car rig
  tyre_vertical_damping: 100.0        # N*s/m: the quarter-car rig (chosen: light)
# Bushings (our choice, typical of a passenger-car SLA; Chrono's file has
# none): the four control-arm chassis bushings, in the arm frame (x along the
# hinge = the bushing axis, z toward the ball joint): axial 1.5 kN/mm, radial
# 6 kN/mm; torsion about the axis 60 N*m/rad (the hinge), conical 600
# N*m/rad.  The rear lower bushing (x: axial) is the softer "hydro" bushing
# of a comfort-tuned arm: radial 3 kN/mm.  Ball joints and tie-rod ends rigid.
bushings:
  - {name: uca_front_bushing, link: upper_control_arm, point: uca_chassis_front, frame: link,
     translational_stiffness: [1500000.0, 6000000.0, 6000000.0], rotational_stiffness: [60.0, 600.0, 600.0]}
  - {name: uca_back_bushing, link: upper_control_arm, point: uca_chassis_back, frame: link,
     translational_stiffness: [1500000.0, 6000000.0, 6000000.0], rotational_stiffness: [60.0, 600.0, 600.0]}
  - {name: lca_front_bushing, link: lower_control_arm, point: lca_chassis_front, frame: link,
     translational_stiffness: [1500000.0, 6000000.0, 6000000.0], rotational_stiffness: [60.0, 600.0, 600.0]}
  - {name: lca_back_bushing, link: lower_control_arm, point: lca_chassis_back, frame: link,
     translational_stiffness: [1500000.0, 3000000.0, 3000000.0], rotational_stiffness: [60.0, 600.0, 600.0]}

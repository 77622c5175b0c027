# Five-rod (5 x SS) rear suspension on Chrono's generic multi-link hardpoints.
# Hardpoints, spindle/upright/arm masses and the spring and shock data are
# copied from Project Chrono, data/vehicle/generic/suspension/MultiLink.json
# (commit 7689fbc02d12c5419fa6acad8791100fd89979dd).
# Copyright (c) 2016, Project Chrono Development Team. BSD-3-Clause licence,
# full text in drake_susp/data/LICENSE_chrono.txt.
name: five_link
template: independent
description: >
  Five-link suspension built as five spherical-spherical rods between the
  chassis and the wheel carrier: upper arm front and back rods (sharing the
  upper upright point), lateral link, trailing link (carrying the spring and
  shock) and tie rod.
source:
  citation: >
    Project Chrono, generic MultiLink suspension (BSD-3-Clause); rod model of
    S. E. Lamat, "Studies and Simulation of Five Link Suspension Systems",
    Universiti Teknologi PETRONAS, 2010 (section 2.1, eq. 5).
  choices: >
    Chrono's upper A-arm (4.744 kg) is split into two rods of 2.372 kg each,
    with slender-rod inertia m*L^2/12 about the transverse axes.  The lateral
    and trailing links keep Chrono's masses, COMs and principal moments, the
    smallest moment along the rod.  The tie rod has no mass in Chrono, so it
    uses Lamat's rod: 2 kg and [14597 -16 16; -16 1091 1133; 16 1133 15037]
    g.cm^2 (given for a rod along (0, 223, 18) mm), rotated onto the tie-rod
    axis.  The spindle (1.103 kg) is rigidly lumped with the upright
    (3.201 kg): the wheel spin is removed.  The wheel centre is the spindle
    COM.  Loaded radius: the unloaded radius of Chrono's generic Fiala tyre,
    0.3099 m (rigid tyre).  The sedan and audi variants are not shipped.
units: {length: m, inertia: kg*m^2}
axes: {x: forward, y: left, z: up}
side: left
mobility: 1
hardpoints:
  wheel_center:          [0.000, 0.950, 0.000]
  upper_front_chassis:   [0.060, 0.547, 0.082]
  upper_back_chassis:    [-0.157, 0.508, 0.062]
  upper_upright:         [0.056, 0.864, 0.151]
  lateral_chassis:       [0.036, 0.338, -0.133]
  lateral_upright:       [0.029, 0.842, -0.093]
  trailing_chassis:      [0.723, 0.599, -0.072]
  trailing_upright:      [-0.000, 0.864, -0.156]
  tierod_chassis:        [-0.257, 0.320, -0.116]
  tierod_upright:        [-0.144, 0.862, -0.056]
  spring_chassis:        [0.181, 0.641, 0.110]
  spring_link:           [0.181, 0.669, -0.164]
  shock_chassis:         [0.171, 0.628, 0.315]
  shock_link:            [0.181, 0.669, -0.162]
guided_body:
  name: upright
  origin: wheel_center
  wheels:
    - side: left
      wheel_center: wheel_center
      spin_axis: [0.0, 1.0, 0.0]
      loaded_radius: 0.3099
  mass_elements:
    - {name: spindle, mass: 1.103, com: [0.000, 0.950, 0.000],
       inertia: [0.000478, 0.000478, 0.000496, 0.0, 0.0, 0.0]}
    - {name: upright, mass: 3.201, com: [0.000, 0.910, 0.000],
       inertia: [0.0250, 0.00653, 0.0284, 0.0, 0.0, 0.0]}
links:
  - name: upper_front_rod
    type: SS
    chassis: upper_front_chassis
    guided: upper_upright
    mass: 2.372
    inertia: {frame: rod, moments: [0.0208, 0.0208, 0.0001]}
  - name: upper_back_rod
    type: SS
    chassis: upper_back_chassis
    guided: upper_upright
    mass: 2.372
    inertia: {frame: rod, moments: [0.0356, 0.0356, 0.0001]}
  - name: lateral_link
    type: SS
    chassis: lateral_chassis
    guided: lateral_upright
    mass: 1.910
    com: [0.033, 0.590, -0.113]
    inertia: {frame: rod, moments: [0.0543, 0.0541, 0.000279]}
  - name: trailing_link
    type: SS
    chassis: trailing_chassis
    guided: trailing_upright
    mass: 15.204
    com: [0.279, 0.693, -0.132]
    inertia: {frame: rod, moments: [0.527, 0.567, 0.0762]}
  - name: tierod
    type: SS
    chassis: tierod_chassis
    guided: tierod_upright
    steer: true
    mass: 2.0
    inertia: {frame: reference_direction, reference_direction: [0.0, 223.0, 18.0],
              units: g*cm^2,
              tensor: [14597, 1091, 15037, -16, 16, 1133]}
force_elements:
  - {name: spring, type: spring, chassis: spring_chassis, body: trailing_link,
     point: spring_link, stiffness: 120000.0, free_length: 0.339}
  - {name: shock, type: damper, chassis: shock_chassis, body: trailing_link,
     point: shock_link, damping: 12000.0}
steering:
  rack_direction: [0.0, 1.0, 0.0]
load_cases:
  # Chosen: a rear corner of a 1.4 t saloon (Lamat gives no masses).  The one
  # static corner load of this corner: the load cases, the compliance rig and
  # the quarter-car rig (sprung mass = 350 kg less the linkage's 28.2 kg) use
  # it.  Chrono's spring free length (0.339 m) would carry 531 kg at design;
  # the rigs preload the spring (free length 316.7 mm) for this load instead.
  corner_mass: 350.0          # kg at the contact patch for 1 g
  lateral_g: 0.8
  longitudinal_g: 0.8
  support: [spring]
# Vehicle data (Chrono's generic vehicle, Vehicle_MultiLinks.json; this
# corner taken as the driven rear axle): wheelbase 2.5 m, CG height 0.759 m
# (chassis COM z 0.213 m + suspension location 0.21 m + tyre radius
# 0.3099 m + wheel centre 0.026 m of the double wishbone corner); brake
# balance 0.65 front, outboard brakes, rear drive through half shafts
# (inboard): our choices.  Tyre: Chrono's generic Fiala, 310000 N/m, the one
# tyre of this corner (K&C ride rate and the quarter-car rig).
vehicle:
  axle: rear
  wheelbase: 2.5
  cg_height: 0.759
  brake_front_share: 0.65
  drive_front_share: 0.0
  brakes: outboard
  drive: inboard
  tyre_vertical_stiffness: 310000.0   # N/m: K&C ride rate and the quarter-car rig
  tyre_vertical_damping: 100.0        # N*s/m: the quarter-car rig (chosen: light, zeta ~1 % on the wheel hop)
# Bushings (Chrono's file has none; our choice, typical of a rear
# multi-link): rubber bushings at the chassis ends of four rods, in the rod
# frame (z along the rod, chassis to upright): along the rod 8 kN/mm for the
# camber-controlling upper and lateral rods and 1.5 kN/mm for the trailing
# link (ride comfort), 2 kN/mm across; conical 300 N*m/rad, torsion about
# the rod 30 N*m/rad, except the trailing link: it carries the spring 70 mm
# off its axis, which a 30 N*m/rad bushing would let twist the link instead
# of loading the wheel (Chrono mounts it on a universal joint); its chassis
# mount resists that twist with 20 kN*m/rad.  The toe link (tie rod) and the
# upright ends rigid.
bushings:
  - {name: upper_front_bushing, link: upper_front_rod, point: upper_front_chassis, frame: link,
     translational_stiffness: [2000000.0, 2000000.0, 8000000.0],
     rotational_stiffness: [300.0, 300.0, 30.0]}
  - {name: upper_back_bushing, link: upper_back_rod, point: upper_back_chassis, frame: link,
     translational_stiffness: [2000000.0, 2000000.0, 8000000.0],
     rotational_stiffness: [300.0, 300.0, 30.0]}
  - {name: lateral_bushing, link: lateral_link, point: lateral_chassis, frame: link,
     translational_stiffness: [2000000.0, 2000000.0, 8000000.0],
     rotational_stiffness: [300.0, 300.0, 30.0]}
  - {name: trailing_bushing, link: trailing_link, point: trailing_chassis, frame: link,
     translational_stiffness: [2000000.0, 2000000.0, 1500000.0],
     rotational_stiffness: [300.0, 300.0, 20000.0]}

# MacPherson strut, Peugeot 405 GLX front right corner.
name: macpherson_405
template: independent
description: >
  MacPherson strut of Fallah, Mahzoon and Eghtesad with the Peugeot 405 GLX
  hardpoints of their Section 6 (A1, C1, D, E, j1, P1, B0, G1, B1, H1, C0).
source:
  citation: >
    M. S. Fallah, M. Mahzoon, M. Eghtesad, "Kinematical and dynamical
    analysis of MacPherson suspension using displacement matrix method",
    Iranian Journal of Science & Technology, Trans. B, 32(B4), 325-339, 2008.
  choices: >
    Paper axes are x rearward, y outboard (right-hand corner), z up; the
    loader turns them into ISO 8855.  The paper's damping constant is garbled
    ("12 N.s/mm" in the extracted text); we use 1.2 N.s/mm.  The paper gives
    no masses: the masses and inertias below are plausible values for a
    1.1 t front-drive car (Reimpell, "The Automotive Chassis", ch. 3 and 5)
    and do not affect the kinematics.  The paper gives no spin axis: the
    design spin axis is taken as the outboard lateral axis, so camber and toe
    are changes from design.  The ground plane is the paper's z = 0, i.e. a
    loaded radius of 279.66 mm.  The resisting torque at C0 (r_k = 90
    N.mm/rad) is a torsional spring on the top mount, proportional to the
    strut's angular displacement from its design direction.
units: {length: mm, inertia: kg*m^2}
axes: {x: rearward, y: outboard, z: up}
side: right
mobility: 1
hardpoints:
  wheel_center:        [509.23, 748.94, 279.66]    # P1
  lca_upright:         [503.46, 687.25, 191.5]     # A1, lower ball joint
  lca_chassis_front:   [501.17, 379.0, 243.67]     # E
  lca_chassis_back:    [789.02, 379.5, 259.37]     # D
  tierod_chassis:      [670.85, 312.5, 341.0]      # B0
  tierod_upright:      [639.178, 664.471, 292.165] # B1
  strut_upright:       [525.478, 583.66, 403.968]  # C1, on the strut axis
  strut_upright_upper: [527.327, 580.3961, 500.0]  # j1, on the strut axis
  strut_chassis:       [534.42, 567.875, 868.4]    # C0, top mount
  spring_upright:      [529.217, 609.579, 605.701] # G1, lower spring seat
  spring_chassis:      [530.0, 575.0, 850.0]       # H1, upper spring seat
guided_body:
  name: upright
  origin: wheel_center
  wheels:
    - side: right
      wheel_center: wheel_center
      spin_axis: [0.0, 1.0, 0.0]      # outboard, in file axes
      loaded_radius: 279.66
  kingpin: {lower: lca_upright, upper: strut_chassis}
  track_alteration_point: lca_upright
  mass_elements:
    - {name: knuckle_and_strut_tube, mass: 18.0, com: [515.0, 660.0, 380.0],
       inertia: [0.55, 0.50, 0.12, 0.0, 0.0, 0.0]}
    - {name: wheel_and_tyre, mass: 16.0, com: wheel_center,
       inertia: [0.55, 0.95, 0.55, 0.0, 0.0, 0.0]}
links:
  - name: lower_control_arm
    type: RS
    chassis: [lca_chassis_front, lca_chassis_back]
    guided: lca_upright
    mass: 3.2
    inertia: [0.040, 0.030, 0.068, 0.0, 0.0, 0.0]
  - name: tierod
    type: SS
    chassis: tierod_chassis
    guided: tierod_upright
    steer: true
    mass: 0.8
    inertia: {frame: rod, moments: [0.009, 0.009, 0.00004]}
  - name: strut
    type: SC
    chassis: strut_chassis
    guided: [strut_upright, strut_upright_upper]
    top_mount: universal
    mass: 1.5
    inertia: {frame: rod, moments: [0.012, 0.012, 0.0004]}
force_elements:
  - {name: spring, type: spring, chassis: spring_chassis, body: upright,
     point: spring_upright, stiffness: 15.6, free_length: 245.0}
  - {name: damper, type: damper, chassis: strut_chassis, body: upright,
     point: strut_upright, damping: 1.2}
  - {name: top_mount_torque, type: torsional_spring, link: strut, stiffness: 90.0}
steering:
  rack_direction: [0.0, 1.0, 0.0]
load_cases:
  # Static wheel load of a Peugeot 405 front corner (about 1.1 t kerb, 62 %
  # on the front axle, plus two occupants): chosen, the paper gives none.
  # The one static corner load: load cases, compliance and the quarter-car
  # rigs (sprung mass = 370 kg less the linkage's 39.5 kg; Fallah's rig) use it.
  corner_mass: 370.0          # kg at the contact patch for 1 g
  lateral_g: 0.8
  longitudinal_g: 0.8
  support: [spring]           # the coil spring carries the load (preloaded to design)
# Vehicle data (not in the paper; our choices for a Peugeot 405, front-wheel
# drive): wheelbase 2669 mm (manufacturer's figure), CG height 550 mm,
# brake balance 0.70 front, outboard disc brakes, drive through half shafts
# (inboard), tyre vertical stiffness 200 N/mm (195/65 R15 class), the one tyre
# of this corner (K&C ride rate and the quarter-car rigs).
vehicle:
  axle: front
  wheelbase: 2669.0
  cg_height: 550.0
  brake_front_share: 0.70
  drive_front_share: 1.0
  brakes: outboard
  drive: inboard
  tyre_vertical_stiffness: 200.0      # N/mm: K&C ride rate and the quarter-car rig
  tyre_vertical_damping: 0.1          # N*s/mm = 100 N*s/m: the quarter-car rig (chosen: light)
# Bushings (not in the paper; our choice, typical of a small front-drive
# car): the lower-arm chassis bushings in the arm frame (x along the hinge
# E-D = the bushing axis, z toward the ball joint A1).  Front bushing E
# takes the lateral load: axial 1.5 kN/mm, radial 8 kN/mm; rear bushing D
# is the softer longitudinal-compliance bushing: axial 1 kN/mm, radial
# 2.5 kN/mm.  Torsion 50 N*m/rad, conical 500 N*m/rad (in N*mm/rad below).
# Ball joint, tie-rod ends and the strut rigid; the top mount keeps the
# paper's torsional spring.
bushings:
  - {name: lca_front_bushing, link: lower_control_arm, point: lca_chassis_front, frame: link,
     translational_stiffness: [1500.0, 8000.0, 8000.0],
     rotational_stiffness: [50000.0, 500000.0, 500000.0]}
  - {name: lca_back_bushing, link: lower_control_arm, point: lca_chassis_back, frame: link,
     translational_stiffness: [1000.0, 2500.0, 2500.0],
     rotational_stiffness: [50000.0, 500000.0, 500000.0]}

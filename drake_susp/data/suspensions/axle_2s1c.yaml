# 2S1C rigid rear axle of Alexandru (two spherical-spherical bars and one
# triangular arm, "guidance on sphere" x2 + "guidance on circle").
name: axle_2s1c
template: rigid_axle
description: >
  Rigid axle guided by two SS bars M0s/d - Ms/d and a triangular arm hinged
  at N0' and N0'' with its apex N ball-jointed to the axle.  Two mobilities:
  heave Z_P and roll phi_X.
source:
  citation: >
    C. Alexandru, "A modular approach to the kinematics of the vehicle axle
    suspension linkages", section 3 (2S1C linkage).
  choices: >
    The paper's axes are X rearward, Y lateral, Z up, with the left (s) points
    at +Y, so the file axes are {x: rearward, y: left, z: up} (a left-handed
    set; the loader converts to ISO 8855 and every output is in ISO axes, so
    dX_P and phi_Z change sign with respect to the paper's X axis).  The
    paper gives no wheel centres: they lie on the axle's lateral line through
    P at a half-track b = 80 mm / sin(6.676 deg) = 688.1 mm, so that +-80 mm
    of opposite wheel travel at constant Z_P is a roll of +-6.676 deg, as in
    the paper.  Loaded radius 300 mm.  Masses are not given: axle tube with
    hubs 40 kg, each wheel 15 kg, bars 2.5 kg, triangular arm 5 kg (typical
    rigid-axle values, Reimpell "The Automotive Chassis", ch. 1).
units: {length: mm, inertia: kg*m^2}
axes: {x: rearward, y: left, z: up}
side: left
mobility: 2
hardpoints:
  axle_center:          [2596.0, 0.0, 111.0]     # P
  bar_left_chassis:     [2014.5, 536.0, 40.0]    # M0s
  bar_left_axle:        [2523.5, 536.0, 40.0]    # Ms
  bar_right_chassis:    [2014.5, -536.0, 40.0]   # M0d
  bar_right_axle:       [2523.5, -536.0, 40.0]   # Md
  arm_chassis_left:     [2362.0, 100.0, 168.0]   # N0'
  arm_chassis_right:    [2362.0, -100.0, 168.0]  # N0''
  arm_axle:             [2629.0, 0.0, 168.0]     # N
  wheel_center_left:    [2596.0, 688.1, 111.0]
  wheel_center_right:   [2596.0, -688.1, 111.0]
guided_body:
  name: axle
  origin: axle_center
  wheels:
    - {side: left, wheel_center: wheel_center_left, spin_axis: [0.0, 1.0, 0.0],
       loaded_radius: 300.0}
    - {side: right, wheel_center: wheel_center_right, spin_axis: [0.0, -1.0, 0.0],
       loaded_radius: 300.0}
  mass_elements:
    - {name: axle_tube, mass: 40.0, com: axle_center,
       inertia: [6.5, 0.3, 6.5, 0.0, 0.0, 0.0]}
    - {name: wheel_left, mass: 15.0, com: wheel_center_left,
       inertia: [0.55, 0.95, 0.55, 0.0, 0.0, 0.0]}
    - {name: wheel_right, mass: 15.0, com: wheel_center_right,
       inertia: [0.55, 0.95, 0.55, 0.0, 0.0, 0.0]}
links:
  - name: bar_left
    type: SS
    chassis: bar_left_chassis
    guided: bar_left_axle
    mass: 2.5
    inertia: {frame: rod, moments: [0.054, 0.054, 0.0005]}
  - name: bar_right
    type: SS
    chassis: bar_right_chassis
    guided: bar_right_axle
    mass: 2.5
    inertia: {frame: rod, moments: [0.054, 0.054, 0.0005]}
  - name: triangular_arm
    type: RS
    chassis: [arm_chassis_left, arm_chassis_right]
    guided: arm_axle
    mass: 5.0
    inertia: [0.02, 0.05, 0.07, 0.0, 0.0, 0.0]
load_cases:
  # Chosen (Alexandru gives no spring seats): each wheel carries 300 kg; two
  # vertical coil springs sit on the axle tube at +-600 mm, 300 mm long.
  corner_mass: 300.0          # kg per wheel
  lateral_g: 0.8
  longitudinal_g: 0.8
  support:
    - {name: spring_left, chassis: [2596.0, 600.0, 411.0], guided: [2596.0, 600.0, 111.0]}
    - {name: spring_right, chassis: [2596.0, -600.0, 411.0], guided: [2596.0, -600.0, 111.0]}

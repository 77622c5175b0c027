# Alexandru's rear-axle ride model on the axle_2s1c linkage
# (drake_susp.dynamics.rear_axle).  SI, ISO 8855 axes (x forward, y left,
# z up), the same world frame as axle_2s1c.yaml (front axle at x = 0, the
# rear axle centre P at x = -2.596 m, ground at z = -0.189 m).
# The seed gives no masses, stiffnesses or geometry for these elements;
# chosen values for a ~1.2 t compact car (Reimpell, "The Automotive
# Chassis", ch. 1 and 5; Gillespie, "Fundamentals of Vehicle Dynamics",
# ch. 5):
#   - sprung body 1150 kg, CG at 40 % of the wheelbase behind the front
#     axle and 0.55 m above ground; inertias about the CG: roll 400, pitch
#     1600, yaw 1800 kg*m^2;
#   - C0, the body's spherical joint to ground: on the front axle's
#     centre line at 80 mm above ground (a front roll-centre height), the
#     "double conjugate point" of the seed placed where the front
#     suspension's roll and pitch axes cross;
#   - the body's yaw about C0 is restrained by a torsional spring standing
#     for the front tyres' lateral stiffness (2 x 100 kN/m at 2.6 m:
#     ~1.4 MN*m/rad); the seed's tyres have lateral springs, ours are radial;
#   - coil springs on the axle tube 0.50 m either side of the centre line,
#     0.35 m long at design; 30 N/mm by default (the study sweeps 20-50);
#   - dampers beside them, 1800 N*s/m (about 0.3 of critical on a 225 kg
#     corner at 30 N/mm);
#   - bump stops ("bumpers") on the spring lines: 50 mm clearance, 200 N/mm
#     progressive (5e7 N/m^3);
#   - tyres 200 kN/m, 100 N*s/m radial.
suspension: axle_2s1c
units: {length: m, mass: kg, stiffness: N/m, damping: N*s/m}
body:
  mass: 1150.0
  com: [-1.0384, 0.0, 0.361]
  inertia: [400.0, 1600.0, 1800.0]
  spherical_joint: [0.0, 0.0, -0.109]
  yaw_stiffness: 1.4e6
  seat_point: [-1.9, 0.35, 0.35]
springs:
  - {side: left,  body_point: [-2.596, 0.50, 0.511], axle_point: [-2.596, 0.50, 0.161]}
  - {side: right, body_point: [-2.596, -0.50, 0.511], axle_point: [-2.596, -0.50, 0.161]}
spring_stiffness: 30000.0
dampers:
  - {side: left,  body_point: [-2.676, 0.55, 0.561], axle_point: [-2.676, 0.55, 0.111]}
  - {side: right, body_point: [-2.676, -0.55, 0.561], axle_point: [-2.676, -0.55, 0.111]}
damping: 1800.0
bump_stop: {clearance: 0.050, stiffness: 200000.0, progressive: 5.0e7}
tyre: {radial_stiffness: 200000.0, radial_damping: 100.0}

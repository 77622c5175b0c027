# Kunchev & Pavlov Fig. 3: front transverse arms, rear dependent rigid beam.
# q = (z0, phi0, psi0, phi1, phi2, phi3, z3), 7 DOF (paper eq. 75 and the
# III cells of the combined matrices put phi3 sixth and z3 seventh).
scheme: kunchev_fig3
units: SI
extends: kunchev_base.yaml
description: >
  Fig. 3 car: rear rigid beam axle. For this scheme bkb is the half track,
  Lcb and Lsb are distances of the spring seats and anti-roll bar links from
  the centre plane (paper's list of names).
parameters:
  mgr: {value: 90.0, source: "typical value: beam axle with two wheels, heavier than 2 x mp (reimpell)"}
  Jgrx: {value: 35.0, source: "derived: 90 kg at a roll radius of gyration of about 0.62 m"}
  Jgry: {value: 2.0, source: "typical value: beam and wheels about the lateral axis"}
  bkb: {value: 0.74, source: "derived: half of the 1.48 m rear track"}
  Lcb: {value: 0.50, source: "typical value: spring seats 1.00 m apart"}
  Lsb: {value: 0.45, source: "typical value: anti-roll bar links 0.90 m apart"}
  crb: {value: 23000.0, source: "derived: 1.5 Hz rear ride frequency, spring acts directly on the axle"}
  betarb: {value: 1300.0, source: "derived: damping ratio 0.3 of the rear corner, damper on the axle"}
  csb: {value: 6000.0, source: "derived: about 4.4 kN/m per wheel in roll, 2*csb*(Lsb/bkb)^2 (links 0.90 m apart, wheels 1.48 m apart), roll stiffness biased to the front"}

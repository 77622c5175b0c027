# Kunchev & Pavlov Fig. 1: front transverse arms, rear longitudinal (trailing)
# arms. q = (z0, phi0, psi0, phi1, phi2, psi3, psi4), 7 DOF.
scheme: kunchev_fig1
units: SI
extends: kunchev_base.yaml
description: >
  Fig. 1 car: front transverse arms, rear trailing arms. Same vehicle as the
  base set; the trailing arms pivot 0.45 m ahead of the rear axle.
parameters:
  Lb: {value: 1.10, source: "derived: trailing arm pivots 0.45 m ahead of the rear axle (axle 1.55 m behind CG)"}
  Lkb: {value: 0.45, source: "typical value: trailing arm length (reimpell)"}
  bb: {value: 0.55, source: "typical value: trailing arm pivot 0.55 m from the centre plane"}
  bkb: {value: 0.19, source: "derived: bb + bkb = 0.74 m, half of the rear track"}
  Lmpb: {value: 0.40, source: "derived: unsprung CG near the wheel, 0.89 of the arm length"}
  Lcb: {value: 0.35, source: "typical value: motion ratio Lcb/Lkb = 0.78"}
  Lsb: {value: 0.30, source: "typical value"}

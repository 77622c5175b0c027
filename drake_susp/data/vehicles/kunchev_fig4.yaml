# Kunchev & Pavlov Fig. 4: Fig. 1 plus a power unit on four mounts.
# q = (z0, phi0, psi0, phi1, phi2, psi3, psi4, zd, phid, psid), 10 DOF.
scheme: kunchev_fig4
units: SI
extends: kunchev_fig1.yaml
description: >
  Fig. 1 car with the power unit (engine + gearbox) as a separate mass on
  four elastic mounts. The sprung mass and its inertias are reduced by the
  power unit so the vehicle total is unchanged.
parameters:
  m0: {value: 990.0, source: "derived: 1140 kg sprung mass less the 150 kg power unit"}
  J0x: {value: 420.0, source: "derived: base roll inertia less the power unit share"}
  J0y: {value: 1600.0, source: "derived: base pitch inertia less about md*Ld^2"}
  md: {value: 150.0, source: "typical value: 1.6-2.0 l engine with transaxle (reimpell)"}
  Jd: {value: 8.0, source: "typical value: power unit about x and y through its CG"}
  Hd: {value: -0.05, source: "typical value: power unit CG slightly below the sprung CG"}
  Ld: {value: 1.10, source: "typical value: power unit CG just ahead of the front axle line"}
  ld: {value: 0.20, source: "typical value: mounts 0.40 m apart along x"}
  bd: {value: 0.30, source: "typical value: mounts 0.60 m apart along y"}
  hde: {value: 0.10, source: "model only: mount line of action length"}
  cde: {value: 200000.0, source: "typical value: rubber engine mount about 200 N/mm, power unit bounce about 11.6 Hz (reimpell)"}
  betade: {value: 400.0, source: "derived: loss factor about 0.15 at the bounce frequency"}

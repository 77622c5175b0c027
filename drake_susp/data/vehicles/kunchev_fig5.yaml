# Kunchev & Pavlov Fig. 5: Fig. 1 plus seat masses (seat + occupant) on elastic
# supports. q = (z0, phi0, psi0, phi1, phi2, psi3, psi4, zd1, zd2, zd3), 10 DOF;
# each further seat (md4, Jd4, bd4, Hd4, cd4, betad4 + layout entries) adds one
# row and column.
scheme: kunchev_fig5
units: SI
extends: kunchev_fig1.yaml
description: >
  Fig. 1 car with three occupied seats as separate masses: the paper's
  seat 1 at (Ldf, +bd1), seat 2 at (Ldf, -bd2), seat 3 at (-Ldb, -bd3)
  (signs read from the M5 entries: y is to the left).
layout:
  seat_rows: [front, front, rear]
  seat_sides: [left, right, right]
parameters:
  m0: {value: 900.0, source: "derived: 1140 kg sprung mass less the three 80 kg seats"}
  J0x: {value: 383.0, source: "derived: base roll inertia 430 less the seats about the sprung CG, sum of Jd_i + md_i*(bd_i^2 + Hd_i^2) = 16.2 + 16.2 + 15.0 = 47 kg*m^2"}
  J0y: {value: 1736.0, source: "derived: base pitch inertia 1800 less the seats about the sprung CG, sum of Jd_i + md_i*(x_i^2 + Hd_i^2) = 7.0 + 7.0 + 50.2 = 64 kg*m^2"}
  Ldf: {value: 0.15, source: "typical value: front seat CG 0.15 m ahead of the sprung CG"}
  Ldb: {value: 0.75, source: "typical value: rear seat 0.90 m behind the front seats"}
  hds: {value: 0.10, source: "model only: seat spring line of action length"}
  md1: {value: 80.0, source: "typical value: seat 15 kg + 65 kg effective occupant mass on the cushion"}
  md2: {value: 80.0, source: "typical value"}
  md3: {value: 80.0, source: "typical value"}
  Jd1: {value: 5.0, source: "typical value: seated occupant about x and y through the CG"}
  Jd2: {value: 5.0, source: "typical value"}
  Jd3: {value: 5.0, source: "typical value"}
  bd1: {value: 0.37, source: "typical value: seat centre 0.37 m from the centre plane"}
  bd2: {value: 0.37, source: "typical value"}
  bd3: {value: 0.35, source: "typical value"}
  Hd1: {value: 0.05, source: "typical value: seat mass CG 0.05 m above the sprung CG"}
  Hd2: {value: 0.05, source: "typical value"}
  Hd3: {value: 0.05, source: "typical value"}
  cd1: {value: 50000.0, source: "derived: seat-occupant vertical frequency about 4 Hz"}
  cd2: {value: 50000.0, source: "derived: about 4 Hz"}
  cd3: {value: 50000.0, source: "derived: about 4 Hz"}
  betad1: {value: 1200.0, source: "derived: damping ratio about 0.3"}
  betad2: {value: 1200.0, source: "derived: damping ratio about 0.3"}
  betad3: {value: 1200.0, source: "derived: damping ratio about 0.3"}

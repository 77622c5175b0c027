# Shared parameter set of a mid-size front-engine passenger car (about 1300 kg
# kerb + driver) for the Kunchev & Pavlov arm-suspension models. The paper
# gives no numbers: every value here is a TYPICAL VALUE chosen by us, within the
# ranges the cited textbooks discuss for passenger cars, or DERIVED from them
# as stated. They are not measurements of a particular car.
# Axes: ISO 8855 body axes, x forward, y left, z up, origin at the sprung CG.
units: SI
description: >
  Mid-size passenger car, 1300 kg total (1140 kg sprung + 4 x 40 kg
  unsprung), wheelbase 2.60 m, 60/40 front/rear weight split, front track
  1.50 m, rear track 1.48 m. Target ride frequencies about 1.3 Hz front and
  1.5 Hz rear, damping ratio about 0.3 at the wheel.
sources:
  gillespie: "T. D. Gillespie, Fundamentals of Vehicle Dynamics, SAE, 1992 (ch. 5 Ride: ride frequencies 1-1.5 Hz, tyre vertical rates, wheel hop 10-12 Hz, damping ratio 0.2-0.4)"
  reimpell: "J. Reimpell, H. Stoll, J. W. Betzler, The Automotive Chassis, 2nd ed., Butterworth-Heinemann, 2001 (spring and bushing rates, unsprung masses, engine mounts)"
  milliken: "W. F. Milliken, D. L. Milliken, Race Car Vehicle Dynamics, SAE, 1995 (ch. 16-17: radii of gyration, wheel rates, motion ratios)"
  kunchev: "L. Kunchev, N. Pavlov, Mechanical mathematical models describing the dynamic behavior of vehicle with arm suspension (symbol definitions)"
  iso: "standard value"
parameters:
  g: {value: 9.80665, source: "iso: standard gravity"}
  m0: {value: 1140.0, source: "typical value: 1300 kg car less 4 x 40 kg unsprung (gillespie)"}
  mp: {value: 40.0, source: "typical value: wheel, tyre, hub, brake and share of arm (reimpell)"}
  J0x: {value: 430.0, source: "typical value: roll radius of gyration about 0.61 m (milliken)"}
  J0y: {value: 1800.0, source: "typical value: pitch radius of gyration about 1.26 m, close to half the wheelbase (gillespie, milliken)"}
  J0z: {value: 2000.0, source: "typical value: yaw radius of gyration about 1.32 m (milliken)"}
  Jpxf: {value: 1.2, source: "typical value: wheel assembly about a horizontal diameter (milliken)"}
  Jpyf: {value: 1.2, source: "typical value: wheel assembly spin axis (milliken)"}
  Jpzf: {value: 1.2, source: "typical value: wheel assembly about a vertical diameter (milliken)"}
  Jpxb: {value: 1.0, source: "typical value (milliken)"}
  Jpyb: {value: 1.0, source: "typical value (milliken)"}
  Jpzb: {value: 1.0, source: "typical value (milliken)"}
  Lf: {value: 1.05, source: "derived: wheelbase 2.60 m with 60 % of the sprung weight on the front axle"}
  Lb: {value: 1.55, source: "derived: rear axle 1.55 m behind the CG (transverse rear arms pivot on the axle line)"}
  bf: {value: 0.35, source: "typical value: inner pivot 0.35 m from the centre plane"}
  bkf: {value: 0.40, source: "derived: bf + bkf = 0.75 m = half of the 1.50 m front track"}
  Lmpf: {value: 0.34, source: "derived: unsprung CG at 85 % of the arm length (mass concentrated at the wheel)"}
  Lcf: {value: 0.30, source: "typical value: spring seat at 0.75 of the arm length, motion ratio 0.75 (milliken)"}
  Lsf: {value: 0.25, source: "typical value: anti-roll bar drop link at 0.625 of the arm length"}
  bb: {value: 0.35, source: "typical value: rear inner pivot 0.35 m from the centre plane"}
  bkb: {value: 0.39, source: "derived: bb + bkb = 0.74 m = half of the 1.48 m rear track"}
  Lmpb: {value: 0.33, source: "derived: unsprung CG at 85 % of the arm length"}
  Lcb: {value: 0.30, source: "typical value: motion ratio 0.77"}
  Lsb: {value: 0.25, source: "typical value"}
  Rkf: {value: 0.30, source: "typical value: loaded radius of a 195/65 R15 tyre"}
  Rkb: {value: 0.30, source: "typical value: loaded radius of a 195/65 R15 tyre"}
  H: {value: 0.25, source: "typical value: arm pivots about 0.3 m above ground, sprung CG about 0.55 m (gillespie)"}
  hcf: {value: 0.35, source: "typical value: installed spring length (model only: preload geometric stiffness)"}
  hcb: {value: 0.30, source: "typical value: installed spring length (model only)"}
  Lgz: {value: 10.0, source: "model only: long vertical tyre spring line so the tyre force stays (nearly) vertical when the contact moves sideways; its preload adds only preload/Lgz of transverse stiffness; the vertical preload at depth Rk below the arm axis still gives -T*Rk per arm"}
  Lgy: {value: 0.30, source: "model only: length of the lateral tyre spring line"}
  cgz: {value: 200000.0, source: "typical value: passenger tyre vertical rate about 200 N/mm (gillespie)"}
  cgy: {value: 120000.0, source: "typical value: passenger tyre lateral carcass rate about 120 N/mm (reimpell)"}
  crf: {value: 45000.0, source: "derived: 1.3 Hz front ride frequency on 340 kg corner mass, wheel rate 25.6 kN/m / motion ratio 0.75^2 (gillespie); these ride frequencies hold for K_elastic, the paper stiffness: the tyre-preload geometric stiffness -T*Rk on the arms (no lateral tyre stiffness, Figs. 1-5) lowers the bounce mode to about 1.09 Hz (report: f_n vs f_n elastic)"}
  crb: {value: 37500.0, source: "derived: 1.5 Hz rear ride frequency on 230 kg corner mass, wheel rate 22.7 kN/m / motion ratio ~0.77^2 (gillespie)"}
  csf: {value: 15000.0, source: "derived: anti-roll bar adds about 12 kN/m per wheel in roll (milliken)"}
  csb: {value: 8000.0, source: "derived: about 6 kN/m per wheel in roll, roll stiffness biased to the front (milliken)"}
  betarf: {value: 3000.0, source: "derived: damping ratio 0.3 of the front corner, 1.67 kN*s/m at the wheel / 0.75^2 (gillespie)"}
  betarb: {value: 2200.0, source: "derived: damping ratio 0.3 of the rear corner (gillespie)"}
  ct: {value: 2.0e+6, source: "typical value: rubber-metal control-arm bushing radial rate about 2 kN/mm (reimpell)"}

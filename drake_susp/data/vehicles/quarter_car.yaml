# Generic two-mass quarter car: the base model of the Lamat five-link seed
# (which gives no numbers for it). q = (z_s, z_u), absolute heights, up
# positive, measured from the design (static equilibrium) pose.
scheme: quarter_car
units: SI
description: >
  Front corner of the mid-size car of kunchev_base.yaml: 1.3 Hz ride,
  about 11 Hz wheel hop, damping ratio about 0.3.
sources:
  gillespie: "T. D. Gillespie, Fundamentals of Vehicle Dynamics, SAE, 1992 (ch. 5 Ride)"
  wong: "J. Y. Wong, Theory of Ground Vehicles, 4th ed., Wiley, 2008 (quarter car model)"
  iso: "standard value"
parameters:
  g: {value: 9.80665, source: "iso: standard gravity"}
  m_s: {value: 340.0, source: "derived: front corner share of a 1140 kg sprung mass, 60 % front"}
  m_u: {value: 40.0, source: "typical value: wheel, tyre, hub, brake, part of the arm (gillespie)"}
  k_s: {value: 25600.0, source: "derived: wheel rate for a 1.3 Hz ride frequency with a 200 kN/m tyre (gillespie)"}
  c_s: {value: 1700.0, source: "derived: damping ratio about 0.3 of the sprung mode (gillespie)"}
  k_t: {value: 200000.0, source: "typical value: passenger tyre vertical rate (gillespie)"}
  c_t: {value: 150.0, source: "typical value: small tyre structural damping (wong)"}
  L_s: {value: 0.35, source: "model only: spring line of action length"}
  L_t: {value: 0.30, source: "model only: tyre line of action length"}

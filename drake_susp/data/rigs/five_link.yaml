# Quarter-car rig data for the five_link suspension (drake_susp.dynamics.quarter_car).
# Chosen values (Lamat gives no masses or tyre data): a 400 kg sprung corner
# (rear corner of a ~1.7 t mid-size car) and a 205/55 R16-class tyre.
suspension: five_link
units: {length: m, mass: kg, stiffness: N/m, damping: N*s/m}
corner_mass: 400.0
tyre:
  radial_stiffness: 250000.0
  radial_damping: 100.0

# Quarter-car rig data for the double_wishbone suspension (Chrono generic
# front corner).  Chosen corner mass: 500 kg (the Chrono generic vehicle is
# a ~2 t SUV-class car; its 369 kN/m spring at the lower arm gives a wheel
# rate that suits it); tyre: the data file's vertical stiffness, 310 kN/m.
suspension: double_wishbone
units: {length: m, mass: kg, stiffness: N/m, damping: N*s/m}
corner_mass: 500.0
tyre:
  radial_stiffness: 310000.0
  radial_damping: 100.0

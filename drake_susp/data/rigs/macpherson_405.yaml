# Quarter-car rig data for the Peugeot 405 GLX MacPherson front corner.
# Chosen values (Fallah gives none): a 1.1 t car with 62 % on the front
# axle less the unsprung masses gives ~300 kg sprung per front corner; a
# 185/65 R14 tyre, 200 kN/m radial.
suspension: macpherson_405
units: {length: m, mass: kg, stiffness: N/m, damping: N*s/m}
corner_mass: 300.0
tyre:
  radial_stiffness: 200000.0
  radial_damping: 100.0

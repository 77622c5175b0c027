# Quarter-car rig data for Lamat's design variation of five_link: the same
# corner and tyre as five_link.yaml, so only the hardpoint moves.
suspension: five_link_lamat_variant
units: {length: m, mass: kg, stiffness: N/m, damping: N*s/m}
corner_mass: 400.0
tyre:
  radial_stiffness: 250000.0
  radial_damping: 100.0

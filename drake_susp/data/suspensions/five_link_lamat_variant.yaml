# Lamat's design-variation experiment on the five-link model: Frame1 moves
# from [-64 413 327] to [-94 433 337] mm, i.e. the first rod's chassis point
# moves by (-30, +20, +10) mm.  The rod is re-pointed and its length follows
# from the new point, so the carrier's design pose is unchanged.
# Base data: five_link.yaml (Project Chrono, BSD-3-Clause, see
# drake_susp/data/LICENSE_chrono.txt).
name: five_link_lamat_variant
extends: five_link
description: >
  five_link with the upper-arm front rod's chassis point moved by
  (-30, +20, +10) mm (Lamat, section 4, design variation).
source:
  citation: >
    S. E. Lamat, "Studies and Simulation of Five Link Suspension Systems",
    Universiti Teknologi PETRONAS, 2010.
  choices: >
    Lamat's axes for the offset are taken as the model's (ISO) axes.
units: {length: mm}
axes: {x: forward, y: left, z: up}
hardpoint_offsets:
  upper_front_chassis: [-30.0, 20.0, 10.0]

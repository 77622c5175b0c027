# Kunchev & Pavlov Fig. 6: Fig. 2 plus rubber-metal bushings at the arm pivots
# (vertical z1..z4 and lateral y1..y4 pivot displacements) and body lateral
# and yaw motion. q = (z0, phi0, psi0, phi1, phi2, phi3, phi4, y0, theta0,
# z1, z2, z3, z4, y1, y2, y3, y4), 17 DOF.
scheme: kunchev_fig6
units: SI
extends: kunchev_base.yaml
description: Fig. 2 car with elastic arm bushings and lateral tyre compliance.
parameters: {}

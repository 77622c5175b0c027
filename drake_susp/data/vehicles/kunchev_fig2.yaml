# Kunchev & Pavlov Fig. 2: front and rear transverse arms.
# q = (z0, phi0, psi0, phi1, phi2, phi3, phi4), 7 DOF.
scheme: kunchev_fig2
units: SI
extends: kunchev_base.yaml
description: Fig. 2 car, transverse arms front and rear (base set unchanged).
parameters: {}

"""The tyre of dynamics Diagrams: TyreParams, thin_disc_contact,
TyreForceSystem and the rest of :mod:`drake_susp.vehicle.tyre`, re-exported
here (the module lives in ``vehicle`` because the vehicle plants use the
same tyre: one model for every plant). See docs/dynamics.md.
"""

from drake_susp.vehicle.tyre import *  # noqa: F401,F403 (curated re-export)
from drake_susp.vehicle.tyre import __all__  # noqa: F401

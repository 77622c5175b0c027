"""The tyre model for dynamics Diagrams (re-exported from
drake_susp.vehicle.tyre, which the vehicle plants use too: one model).

See :mod:`drake_susp.vehicle.tyre` and docs/dynamics.md.
"""

from drake_susp.vehicle.tyre import (
    TyreContact,
    TyreForceSystem,
    TyreForceSystem_,
    TyreParams,
    TyreWheel,
    thin_disc_contact,
    tyre_radial_force,
    tyre_wrench,
)

__all__ = [
    "TyreParams",
    "TyreWheel",
    "TyreContact",
    "thin_disc_contact",
    "tyre_radial_force",
    "tyre_wrench",
    "TyreForceSystem",
    "TyreForceSystem_",
]

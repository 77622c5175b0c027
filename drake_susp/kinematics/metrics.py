"""Kinematics-and-compliance (K&C) metrics as pure numpy formulas.

Everything here follows docs/conventions.md:

* **Units**: SI only -- metres, radians, newtons, kilograms, hertz.
* **Frame**: ISO 8855 vehicle axes, X forward, Y left, Z up.  All points and
  vectors passed in must already be in this frame.
* **Side**: ``sigma`` is +1 for a left wheel and -1 for a right wheel;
  "outboard" is ``+sigma*Y``.
* **Notation**: ``W`` wheel centre, ``a_hat`` unit spin axis pointing
  *outboard*, ``z_g`` ground height, ``L``/``U`` lower/upper points of the
  steer axis, ``e_hat = (U-L)/|U-L|`` pointing *up*, ``C`` contact point,
  ``G`` steer-axis ground point.

Sign conventions (all verified by ``tests/test_metrics.py``):

* camber  > 0 : top of the wheel leans outboard (both sides);
* toe     > 0 : toe-in, the front of the wheel turns toward the centre plane
  (both sides; OptimumK's toe-out-positive is *not* used);
* caster  > 0 : top of the steer axis rearward;
* KPI     > 0 : top of the steer axis inboard;
* scrub   > 0 : ``G`` inboard of ``C``;
* trail   > 0 : ``G`` ahead of ``C``;
* wheel travel ``s`` > 0 in bump (wheel centre up relative to the body).

Vectorisation: every point/vector argument may be shaped ``(3,)`` or
``(N, 3)`` (broadcasting against each other), ``sigma`` may be a scalar or
``(N,)``.  Scalar metrics come back as a numpy scalar for ``(3,)`` inputs and
as ``(N,)`` arrays otherwise; vector results are ``(3,)`` or ``(N, 3)``.
Degenerate geometry (e.g. a spin axis parallel to Z, a steer axis parallel to
the ground, a screw axis parallel to the section plane) yields ``nan`` rather
than raising.
"""

import numpy as np
from pydrake.math import RollPitchYaw, RotationMatrix

from drake_susp.core.errors import UsageError

__all__ = [
    # wheel-plane geometry
    "downward_in_plane",
    "contact_point",
    "heading",
    "horizontal_spin_axis",
    # angles
    "camber",
    "toe",
    "caster",
    "kingpin_inclination",
    # steer-axis offsets
    "steer_axis_ground_point",
    "scrub_radius",
    "mechanical_trail",
    "kingpin_offset_at_wheel_centre",
    # gradients against wheel travel
    "camber_rate",
    "toe_rate",
    "caster_rate",
    "kingpin_inclination_rate",
    # instantaneous screw axis, instant centres, roll centre
    "screw_axis",
    "front_view_instant_centre",
    "side_view_instant_centre",
    "roll_centre_height",
    "roll_centre_height_symmetric",
    # rotations
    "rotation_from_rpy",
    "rpy_from_rotation",
    "rpy_rates",
    # rates, frequencies, anti-geometry
    "wheel_rate",
    "ride_rate",
    "ride_frequency",
    "hop_frequency",
    "roll_stiffness",
    "anti_geometry_angle",
    "anti_dive_percent",
    "anti_squat_percent",
]

_Z = np.array([0.0, 0.0, 1.0])


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------
def _vec(x, name="vector"):
    x = np.asarray(x, dtype=float)
    if x.ndim not in (1, 2) or x.shape[-1] != 3:
        raise UsageError(f"{name} must be shaped (3,) or (N, 3), got {x.shape}")
    return x


def _scalar_out(x):
    """0-d arrays -> numpy scalar; everything else unchanged."""
    x = np.asarray(x, dtype=float)
    return x[()] if x.ndim == 0 else x


def _sigma(sigma):
    s = np.asarray(sigma, dtype=float)
    if not np.all(np.abs(s) == 1.0):
        raise UsageError("sigma must be +1 (left wheel) or -1 (right wheel)")
    return s


def _dot(a, b):
    return np.sum(a * b, axis=-1)


def _norm(a):
    return np.linalg.norm(a, axis=-1)


def _unit(a):
    with np.errstate(invalid="ignore", divide="ignore"):
        return a / _norm(a)[..., None]


# --------------------------------------------------------------------------
# wheel-plane geometry
# --------------------------------------------------------------------------
def downward_in_plane(a_hat):
    """Unit downward direction in the wheel plane, ``d = -(z - (z.a)a)/|.|``.

    ``a_hat``: unit spin axis (outboard), ISO axes.  Returns the unit vector
    in the wheel mid-plane, perpendicular to ``a_hat``, with negative Z
    component (from the wheel centre toward the contact patch).  ``nan`` if
    ``a_hat`` is vertical.
    """
    a = _vec(a_hat, "a_hat")
    p = _Z - _dot(a, _Z)[..., None] * a
    return -_unit(p)


def contact_point(W, a_hat, z_g):
    """Rigid-tyre contact point ``C = W + t*d``, ``t = (z_g - W_z)/d_z`` [m].

    ``W``: wheel centre [m]; ``a_hat``: unit spin axis (outboard);
    ``z_g``: ground height [m] (scalar or ``(N,)``).  ``C`` lies on the ground
    plane ``z = z_g`` in the wheel mid-plane directly "below" ``W``; ``t`` is
    the loaded radius.
    """
    W = _vec(W, "W")
    d = downward_in_plane(a_hat)
    t = (np.asarray(z_g, dtype=float) - W[..., 2]) / d[..., 2]
    return W + np.asarray(t)[..., None] * d


def heading(a_hat, sigma):
    """Unit rolling (heading) direction ``h = sigma*(a x z)/|a x z|``.

    Horizontal, points forward (+X) for an unsteered wheel on either side.
    """
    a = _vec(a_hat, "a_hat")
    s = _sigma(sigma)
    return np.asarray(s)[..., None] * _unit(np.cross(a, _Z))


def horizontal_spin_axis(a_hat):
    """Ground-plane projection of the spin axis, ``(a_x, a_y, 0)/|.|``.

    Points outboard; used to measure lateral offsets (scrub, kingpin offset).
    """
    a = _vec(a_hat, "a_hat").copy()
    a[..., 2] = 0.0
    return _unit(a)


# --------------------------------------------------------------------------
# angles
# --------------------------------------------------------------------------
def camber(a_hat):
    """Camber angle ``gamma = -asin(a_z)`` [rad], positive top outboard.

    Evaluated as ``-atan2(a_z, |(a_x, a_y)|)``, identical for a unit vector
    and robust to small normalisation errors.  Same sign meaning on both
    sides because ``a_hat`` points outboard on both sides.
    """
    a = _vec(a_hat, "a_hat")
    return _scalar_out(-np.arctan2(a[..., 2], np.hypot(a[..., 0], a[..., 1])))


def toe(a_hat, sigma):
    """Toe angle ``delta = atan2(a_x, sigma*a_y)`` [rad], positive toe-in.

    Toe-in: the front of the wheel turns toward the vehicle centre plane.
    """
    a = _vec(a_hat, "a_hat")
    s = _sigma(sigma)
    return _scalar_out(np.arctan2(a[..., 0], s * a[..., 1]))


def caster(e_hat):
    """Caster angle ``tau = atan2(-e_x, e_z)`` [rad], positive top rearward.

    ``e_hat``: steer-axis direction ``(U-L)/|U-L|`` pointing up.  Side-view
    angle; side independent.
    """
    e = _vec(e_hat, "e_hat")
    return _scalar_out(np.arctan2(-e[..., 0], e[..., 2]))


def kingpin_inclination(e_hat, sigma):
    """Kingpin (steer-axis) inclination ``lambda = atan2(-sigma*e_y, e_z)``
    [rad], positive with the top of the axis inboard.  Front-view angle."""
    e = _vec(e_hat, "e_hat")
    s = _sigma(sigma)
    return _scalar_out(np.arctan2(-s * e[..., 1], e[..., 2]))


# --------------------------------------------------------------------------
# steer-axis offsets
# --------------------------------------------------------------------------
def _axis_at_height(L, e_hat, z):
    L = _vec(L, "L")
    e = _vec(e_hat, "e_hat")
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (np.asarray(z, dtype=float) - L[..., 2]) / e[..., 2]
    return L + np.asarray(t)[..., None] * e


def steer_axis_ground_point(L, e_hat, z_g):
    """Where the steer axis meets the ground: ``G = L + e*(z_g - L_z)/e_z`` [m].

    ``L``: a point of the steer axis (lower point) [m]; ``e_hat``: unit axis
    direction (up); ``z_g``: ground height [m].
    """
    return _axis_at_height(L, e_hat, z_g)


def scrub_radius(C, G, a_hat):
    """Scrub radius ``r_s = (C - G).a_g`` [m], positive when ``G`` is inboard
    of ``C`` (``a_g`` = horizontal spin axis, outboard)."""
    C = _vec(C, "C")
    G = _vec(G, "G")
    return _scalar_out(_dot(C - G, horizontal_spin_axis(a_hat)))


def mechanical_trail(G, C, a_hat, sigma):
    """Mechanical (caster) trail ``n = (G - C).h`` [m], positive when ``G`` is
    ahead of ``C`` along the wheel heading ``h``."""
    C = _vec(C, "C")
    G = _vec(G, "G")
    return _scalar_out(_dot(G - C, heading(a_hat, sigma)))


def kingpin_offset_at_wheel_centre(W, L, e_hat, a_hat):
    """Kingpin offset at wheel-centre height, ``(W - P).a_g`` [m], with
    ``P = L + e*(W_z - L_z)/e_z`` the steer-axis point at the height of ``W``.
    Positive when the steer axis is inboard of the wheel centre."""
    W = _vec(W, "W")
    P = _axis_at_height(L, e_hat, W[..., 2])
    return _scalar_out(_dot(W - P, horizontal_spin_axis(a_hat)))


# --------------------------------------------------------------------------
# gradients against wheel travel s (chain rule on the angle formulas)
# --------------------------------------------------------------------------
def camber_rate(a_hat, da_ds):
    """Camber gain ``d(gamma)/ds`` [rad/m] from ``a_hat`` and ``d(a_hat)/ds``.

    ``da_ds`` [1/m] is the derivative of the spin axis with respect to wheel
    travel ``s`` (bump positive).  Exact derivative of :func:`camber`, i.e.
    of ``-asin(a_z/|a|)``; the radial part of ``da_ds`` (if any) is ignored.
    """
    a = _vec(a_hat, "a_hat")
    da = _vec(da_ds, "da_ds")
    rho2 = a[..., 0] ** 2 + a[..., 1] ** 2
    n2 = rho2 + a[..., 2] ** 2
    num = da[..., 2] * rho2 - a[..., 2] * (a[..., 0] * da[..., 0] + a[..., 1] * da[..., 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        return _scalar_out(-num / (n2 * np.sqrt(rho2)))


def toe_rate(a_hat, da_ds, sigma):
    """Bump steer ``d(delta)/ds`` [rad/m], toe-in positive, from ``a_hat`` and
    ``d(a_hat)/ds`` (travel ``s`` bump positive)."""
    a = _vec(a_hat, "a_hat")
    da = _vec(da_ds, "da_ds")
    s = _sigma(sigma)
    # delta = atan2(a_x, s*a_y):  d = (s*a_y*da_x - a_x*s*da_y)/(a_x^2 + a_y^2)
    with np.errstate(invalid="ignore", divide="ignore"):
        r = s * (a[..., 1] * da[..., 0] - a[..., 0] * da[..., 1]) / (
            a[..., 0] ** 2 + a[..., 1] ** 2)
    return _scalar_out(r)


def caster_rate(e_hat, de_ds):
    """Caster change ``d(tau)/ds`` [rad/m] from ``e_hat`` and ``d(e_hat)/ds``."""
    e = _vec(e_hat, "e_hat")
    de = _vec(de_ds, "de_ds")
    # tau = atan2(-e_x, e_z):  d = (e_x*de_z - e_z*de_x)/(e_x^2 + e_z^2)
    with np.errstate(invalid="ignore", divide="ignore"):
        r = (e[..., 0] * de[..., 2] - e[..., 2] * de[..., 0]) / (
            e[..., 0] ** 2 + e[..., 2] ** 2)
    return _scalar_out(r)


def kingpin_inclination_rate(e_hat, de_ds, sigma):
    """KPI change ``d(lambda)/ds`` [rad/m] from ``e_hat`` and ``d(e_hat)/ds``."""
    e = _vec(e_hat, "e_hat")
    de = _vec(de_ds, "de_ds")
    s = _sigma(sigma)
    # lambda = atan2(-s*e_y, e_z): d = s*(e_y*de_z - e_z*de_y)/(e_y^2 + e_z^2)
    with np.errstate(invalid="ignore", divide="ignore"):
        r = s * (e[..., 1] * de[..., 2] - e[..., 2] * de[..., 1]) / (
            e[..., 1] ** 2 + e[..., 2] ** 2)
    return _scalar_out(r)


# --------------------------------------------------------------------------
# instantaneous screw axis
# --------------------------------------------------------------------------
def screw_axis(omega, v_P, P, omega_tol=1e-12):
    """Instantaneous screw axis of a rigid-body twist.

    Parameters
    ----------
    omega : (3,) or (N, 3)
        Angular velocity of the body (any consistent rate unit, e.g. rad/s or
        rad per metre of wheel travel).
    v_P : (3,) or (N, 3)
        Velocity of the body point currently at ``P`` (same time base).
    P : (3,) or (N, 3)
        Reference point [m].
    omega_tol : float
        ``|omega| <= omega_tol`` is treated as a pure translation.

    Returns
    -------
    point : point of the axis closest to ``P``,
        ``P + (omega x v_P)/|omega|^2`` [m].  ``nan`` for a pure translation.
    direction : unit vector ``omega/|omega|`` (sense of the rotation by the
        right-hand rule).  For a pure translation, ``v_P/|v_P|``; ``nan`` for
        a zero twist.
    pitch : ``omega.v_P/|omega|^2`` [m/rad], translation along the axis per
        radian of rotation about it (positive = right-handed screw).  ``inf``
        for a pure translation, ``nan`` for a zero twist.
    """
    w = _vec(omega, "omega")
    v = _vec(v_P, "v_P")
    P = _vec(P, "P")
    w, v, P = np.broadcast_arrays(w, v, P)
    w2 = _dot(w, w)
    rot = np.sqrt(w2) > omega_tol
    with np.errstate(invalid="ignore", divide="ignore"):
        point = P + np.cross(w, v) / w2[..., None]
        direction = w / np.sqrt(w2)[..., None]
        pitch = _dot(w, v) / w2
    vdir = _unit(v)
    point = np.where(rot[..., None], point, np.nan)
    direction = np.where(rot[..., None], direction, vdir)
    vnz = _norm(v) > 0
    pitch = np.where(rot, pitch, np.where(vnz, np.inf, np.nan))
    return point, direction, _scalar_out(pitch)


def _axis_meets_plane(omega, v_W, W, k, tol):
    point, u, _ = screw_axis(omega, v_W, W)
    W = np.broadcast_to(_vec(W, "W"), point.shape)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (W[..., k] - point[..., k]) / u[..., k]
    ok = np.abs(u[..., k]) > tol
    X = point + t[..., None] * u
    X[..., k] = W[..., k]                     # exact, no round-off
    return np.where(ok[..., None] & np.isfinite(point), X, np.nan)


def front_view_instant_centre(omega, v_W, W, tol=1e-12):
    """Front-view instant centre (FVIC) [m]: where the carrier's screw axis
    meets the transverse plane ``x = W_x``.

    ``omega``/``v_W``: twist of the wheel carrier relative to the body
    (steering locked), with ``v_W`` the velocity of the carrier point at the
    wheel centre ``W``.  Returns the full 3-vector (its ``x`` equals ``W_x``);
    ``nan`` when the axis is parallel to the plane (``|u_x| <= tol``) or the
    motion is a pure translation.
    """
    return _axis_meets_plane(omega, v_W, W, 0, tol)


def side_view_instant_centre(omega, v_W, W, tol=1e-12):
    """Side-view instant centre (SVIC) [m]: where the carrier's screw axis
    meets the longitudinal plane ``y = W_y``.  See
    :func:`front_view_instant_centre`; ``nan`` when ``|u_y| <= tol``."""
    return _axis_meets_plane(omega, v_W, W, 1, tol)


def roll_centre_height(C, fvic, z_g):
    """Kinematic roll-centre height above ground [m] of a symmetric axle.

    The front-view line (YZ projection) from the contact point ``C`` through
    the FVIC is intersected with the vehicle centre plane ``y = 0``; for a
    left/right symmetric axle both sides' lines cross there.  Returns
    ``z(y=0) - z_g``; ``nan`` when the line is parallel to the centre plane
    or the FVIC is ``nan`` (parallel links: use the limit yourself).
    """
    C = _vec(C, "C")
    F = _vec(fvic, "fvic")
    with np.errstate(invalid="ignore", divide="ignore"):
        z0 = C[..., 2] + (F[..., 2] - C[..., 2]) * (0.0 - C[..., 1]) / (F[..., 1] - C[..., 1])
        h = z0 - np.asarray(z_g, dtype=float)
    h = np.where(np.isfinite(h), h, np.nan)
    return _scalar_out(h)


def roll_centre_height_symmetric(track, y_ic, z_ic):
    """Roll-centre height of a symmetric axle, ``h = (t/2)*z_IC/(t/2 - y_IC)``.

    ``track`` t [m]; ``y_ic`` [m]: lateral position of the FVIC measured from
    the vehicle centre plane, positive toward the *same* side as the wheel
    (i.e. ``sigma*FVIC_y``; an FVIC inboard of the wheel but on its own side
    has ``0 < y_ic < t/2``); ``z_ic`` [m]: FVIC height above the ground.
    The contact point is assumed at ``(y = t/2, z = 0)``.
    """
    t2 = 0.5 * np.asarray(track, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return _scalar_out(t2 * np.asarray(z_ic, dtype=float) / (t2 - np.asarray(y_ic, dtype=float)))


# --------------------------------------------------------------------------
# rotations
# --------------------------------------------------------------------------
def rotation_from_rpy(phi_x, phi_y, phi_z):
    """``R = Rz(phi_z) @ Ry(phi_y) @ Rx(phi_x)`` [angles in rad], by Drake's
    ``RollPitchYaw`` (roll about X, pitch about Y, yaw about Z, applied in
    that order about the *fixed* axes).  Returns ``(3, 3)`` or ``(N, 3, 3)``.
    """
    x, y, z = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (phi_x, phi_y, phi_z)))
    R = np.array([RollPitchYaw(*rpy).ToRotationMatrix().matrix()
                  for rpy in zip(x.ravel(), y.ravel(), z.ravel())])
    return R.reshape(x.shape + (3, 3))


def rpy_from_rotation(R):
    """Inverse of :func:`rotation_from_rpy`: ``(phi_x, phi_y, phi_z)`` [rad],
    by Drake's ``RollPitchYaw(RotationMatrix)``.

    ``R``: ``(3, 3)`` or ``(N, 3, 3)`` rotation matrices.  Ranges:
    ``phi_x, phi_z`` in (-pi, pi], ``phi_y`` in [-pi/2, pi/2]; at gimbal
    lock Drake's choice of the (not unique) angles.  About 4 us per matrix
    on this machine (0.4 ms for a 101-point sweep)."""
    R = np.asarray(R, dtype=float)
    if R.shape[-2:] != (3, 3) or R.ndim not in (2, 3):
        raise UsageError(f"R must be shaped (3, 3) or (N, 3, 3), got {R.shape}")
    rpy = np.array([RollPitchYaw(RotationMatrix(r)).vector() for r in R.reshape(-1, 3, 3)])
    rpy = rpy.reshape(R.shape[:-2] + (3,))
    return _scalar_out(rpy[..., 0]), _scalar_out(rpy[..., 1]), _scalar_out(rpy[..., 2])


def rpy_rates(R, omega):
    """d(phi_X, phi_Y, phi_Z)/dt [rad/s] (or per unit parameter) from the
    world angular velocity ``omega`` [rad/s], for rotations ``R`` (N, 3, 3)
    and ``omega`` (N, 3), by Drake's
    ``RollPitchYaw.CalcRpyDtFromAngularVelocityInParent``.  NaN at gimbal
    lock, where the rates are not defined."""
    out = np.full((len(R), 3), np.nan)
    for i, (r, w) in enumerate(zip(R, omega)):
        rpy = RollPitchYaw(RotationMatrix(r))
        if abs(np.cos(rpy.pitch_angle())) > 1e-9:
            out[i] = rpy.CalcRpyDtFromAngularVelocityInParent(w)
    return out


# --------------------------------------------------------------------------
# rates and frequencies
# --------------------------------------------------------------------------
def wheel_rate(k_s, MR, F_s, dMR_ds):
    """Wheel rate ``K_w = k_s*MR^2 + F_s*dMR/ds`` [N/m].

    ``k_s`` spring rate [N/m]; ``MR = dl_spring/ds`` motion ratio (spring
    length rate per unit wheel travel, dimensionless, usually negative since
    the spring shortens in bump); ``dMR_ds`` [1/m]; ``F_s`` [N] spring force
    **positive in tension** (``F_s = dV/dl``), so a compressed coil spring has
    ``F_s < 0``.  This pairing makes ``K_w = d^2V/ds^2`` exactly.  (The same
    formula also holds if both ``MR`` and ``F_s`` are taken in the
    compression sense, ``MR = -dl/ds`` and ``F_s`` compression positive; do
    not mix the two.)  The second term is the geometric stiffness.
    """
    k_s, MR, F_s, dMR_ds = (np.asarray(a, dtype=float) for a in (k_s, MR, F_s, dMR_ds))
    return _scalar_out(k_s * MR ** 2 + F_s * dMR_ds)


def ride_rate(K_w, K_t):
    """Ride rate ``K_r = K_w*K_t/(K_w + K_t)`` [N/m]: wheel rate ``K_w`` and
    tyre vertical rate ``K_t`` in series."""
    K_w, K_t = np.asarray(K_w, dtype=float), np.asarray(K_t, dtype=float)
    return _scalar_out(K_w * K_t / (K_w + K_t))


def ride_frequency(K_r, m_corner):
    """Ride (body) natural frequency ``f = sqrt(K_r/m_corner)/(2*pi)`` [Hz].
    ``K_r`` [N/m], ``m_corner`` sprung mass on the corner [kg]."""
    return _scalar_out(np.sqrt(np.asarray(K_r, dtype=float) / np.asarray(m_corner, dtype=float))
                       / (2 * np.pi))


def hop_frequency(K_w, K_t, m_u):
    """Wheel-hop frequency ``f = sqrt((K_w + K_t)/m_u)/(2*pi)`` [Hz].
    ``K_w``, ``K_t`` [N/m], unsprung mass ``m_u`` [kg]."""
    K = np.asarray(K_w, dtype=float) + np.asarray(K_t, dtype=float)
    return _scalar_out(np.sqrt(K / np.asarray(m_u, dtype=float)) / (2 * np.pi))


def roll_stiffness(track, K_w_opposite):
    """Roll stiffness of an axle from its springs, ``K_phi = (t^2/2)*K_w``
    [N*m/rad], with ``K_w`` the wheel rate in opposite (roll) wheel travel
    [N/m] and ``t`` the track [m]."""
    t = np.asarray(track, dtype=float)
    return _scalar_out(0.5 * t ** 2 * np.asarray(K_w_opposite, dtype=float))


def anti_geometry_angle(P, svic, axle):
    """Side-view angle ``theta`` [rad] of the line from ``P`` to the SVIC.

    ``P`` is ``C`` for anti-dive with outboard brakes and ``W`` for
    anti-squat of an independent rear suspension.  ``axle`` is ``"front"`` or
    ``"rear"``; ``theta`` is measured from the ground plane, positive when the
    line rises toward the vehicle's middle (rearward for the front axle,
    forward for the rear axle), so that positive ``theta`` gives positive
    anti-dive / anti-squat.  An SVIC on the far side gives ``|theta| > pi/2``
    (negative ``tan``, pro-dive/pro-squat).
    """
    P = _vec(P, "P")
    S = _vec(svic, "svic")
    if axle == "front":
        dx = P[..., 0] - S[..., 0]
    elif axle == "rear":
        dx = S[..., 0] - P[..., 0]
    else:
        raise UsageError("axle must be 'front' or 'rear'")
    return _scalar_out(np.arctan2(S[..., 2] - P[..., 2], dx))


def anti_dive_percent(beta_f, theta_f, wheelbase, cg_height):
    """Front anti-dive with outboard brakes, ``100*beta_f*tan(theta_f)*L/h`` [%].

    ``beta_f``: front share of the braking force (0..1); ``theta_f`` [rad]:
    side-view angle of the line from the front contact point ``C`` to the
    front SVIC (see :func:`anti_geometry_angle`); ``wheelbase`` L [m];
    ``cg_height`` h [m] above ground.
    """
    b, th, L, h = (np.asarray(a, dtype=float) for a in (beta_f, theta_f, wheelbase, cg_height))
    return _scalar_out(100.0 * b * np.tan(th) * L / h)


def anti_squat_percent(theta_r, wheelbase, cg_height):
    """Rear anti-squat of an independent suspension, ``100*tan(theta_r)*L/h``
    [%], with ``theta_r`` [rad] the side-view angle of the line from the rear
    wheel centre ``W`` to the rear SVIC (see :func:`anti_geometry_angle`)."""
    th, L, h = (np.asarray(a, dtype=float) for a in (theta_r, wheelbase, cg_height))
    return _scalar_out(100.0 * np.tan(th) * L / h)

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
from pydrake.math import RollPitchYaw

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
    "steer_axis_offsets",
    # gradients against wheel travel
    "camber_rate",
    "toe_rate",
    "wheel_angles_and_rates",
    "caster_rate",
    "kingpin_inclination_rate",
    # instantaneous screw axis, instant centres, roll centre
    "screw_axis",
    "front_view_instant_centre",
    "side_view_instant_centre",
    "point_velocity",
    "contact_point_rate",
    "contact_point_and_rate",
    "roll_centre_height",
    "centre_line_height",
    "roll_centre_height_symmetric",
    "swing_arm_lengths",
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
    "anti_tangent",
    "anti_percent",
    "pitch_centre",
]

_Z = np.array([0.0, 0.0, 1.0])


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------
def _num(x):
    """x as a float array, or as a complex one if it is complex (the
    formulas here are analytic, so a complex step through them gives exact
    first derivatives; see drake_susp.studies.sensitivity)."""
    if type(x) is np.ndarray and x.dtype in _NUM_DTYPES:     # the common case, cheaply
        return x
    x = np.asarray(x)
    return x if np.iscomplexobj(x) else x.astype(float, copy=False)


_NUM_DTYPES = (np.dtype(float), np.dtype(complex))
_FLOAT = np.dtype(float)


def atan2(y, x):
    """np.arctan2, carrying the first-order imaginary part of complex-step
    arguments (whose imaginary parts are infinitesimal)."""
    if type(y) is np.ndarray and type(x) is np.ndarray and y.dtype == x.dtype == _FLOAT:
        return np.arctan2(y, x)                      # the common case, cheaply
    if np.iscomplexobj(y) or np.iscomplexobj(x):
        y, x = np.asarray(y), np.asarray(x)
        y0, x0 = y.real, x.real
        return np.arctan2(y0, x0) + 1j * (x0 * y.imag - y0 * x.imag) / (x0 * x0 + y0 * y0)
    return np.arctan2(y, x)


def _hypot(x, y):
    if type(y) is np.ndarray and type(x) is np.ndarray and y.dtype == x.dtype == _FLOAT:
        return np.hypot(x, y)
    if np.iscomplexobj(x) or np.iscomplexobj(y):
        return np.sqrt(x * x + y * y)
    return np.hypot(x, y)


def _abs(x):
    """|x|, for a complex-step argument the analytic continuation x sign(Re x)."""
    return x * np.sign(x.real) if np.iscomplexobj(x) else np.abs(x)


def _cross(a, b):
    """a x b over the last axis (np.cross without its axis handling)."""
    shape = a.shape if a.shape == b.shape else np.broadcast_shapes(a.shape, b.shape)
    out = np.empty(shape, dtype=np.result_type(a, b))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def _broadcast(*arrays):
    """np.broadcast_arrays, skipped when the shapes already agree."""
    shape = arrays[0].shape
    if all(a.shape == shape for a in arrays[1:]):
        return arrays
    return np.broadcast_arrays(*arrays)


def _vec(x, name="vector"):
    if type(x) is not np.ndarray or x.dtype not in _NUM_DTYPES:    # (_num inlined)
        x = _num(x)
    if x.ndim not in (1, 2) or x.shape[-1] != 3:
        raise UsageError(f"{name} must be shaped (3,) or (N, 3), got {x.shape}")
    return x


def _scalar_out(x):
    """0-d arrays -> numpy scalar; everything else unchanged."""
    if type(x) is not np.ndarray or x.dtype not in _NUM_DTYPES:    # (_num inlined)
        x = _num(x)
    return x[()] if x.ndim == 0 else x


def _sigma(sigma):
    if isinstance(sigma, (int, float)) and sigma in (1, -1):   # the common case, cheaply
        return float(sigma)
    s = np.asarray(sigma, dtype=float)
    if not np.all(np.abs(s) == 1.0):
        raise UsageError("sigma must be +1 (left wheel) or -1 (right wheel)")
    return s


def _dot(a, b):
    # written out: numpy's reduction over a length-3 axis costs several times more
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def _norm(a):
    return np.sqrt(_dot(a, a))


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
    p = _Z - a[..., 2:] * a                          # z - (z.a) a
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
    t = (_num(z_g) - W[..., 2]) / d[..., 2]
    return W + np.asarray(t)[..., None] * d


def heading(a_hat, sigma):
    """Unit rolling (heading) direction ``h = sigma*(a x z)/|a x z|``.

    Horizontal, points forward (+X) for an unsteered wheel on either side.
    """
    a = _vec(a_hat, "a_hat")
    s = np.asarray(_sigma(sigma))[..., None]
    axz = np.zeros(a.shape, a.dtype)                 # a x z = (a_y, -a_x, 0)
    axz[..., 0], axz[..., 1] = a[..., 1], -a[..., 0]
    return s * _unit(axz)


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
    return _scalar_out(-atan2(a[..., 2], _hypot(a[..., 0], a[..., 1])))


def toe(a_hat, sigma):
    """Toe angle ``delta = atan2(a_x, sigma*a_y)`` [rad], positive toe-in.

    Toe-in: the front of the wheel turns toward the vehicle centre plane.
    """
    a = _vec(a_hat, "a_hat")
    s = _sigma(sigma)
    return _scalar_out(atan2(a[..., 0], s * a[..., 1]))


def caster(e_hat):
    """Caster angle ``tau = atan2(-e_x, e_z)`` [rad], positive top rearward.

    ``e_hat``: steer-axis direction ``(U-L)/|U-L|`` pointing up.  Side-view
    angle; side independent.
    """
    e = _vec(e_hat, "e_hat")
    return _scalar_out(atan2(-e[..., 0], e[..., 2]))


def kingpin_inclination(e_hat, sigma):
    """Kingpin (steer-axis) inclination ``lambda = atan2(-sigma*e_y, e_z)``
    [rad], positive with the top of the axis inboard.  Front-view angle."""
    e = _vec(e_hat, "e_hat")
    s = _sigma(sigma)
    return _scalar_out(atan2(-s * e[..., 1], e[..., 2]))


# --------------------------------------------------------------------------
# steer-axis offsets
# --------------------------------------------------------------------------
def _axis_at_height(L, e_hat, z):
    L = _vec(L, "L")
    e = _vec(e_hat, "e_hat")
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (_num(z) - L[..., 2]) / e[..., 2]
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


def steer_axis_offsets(W, C, L, e_hat, a_hat, sigma, z_g):
    """(G, scrub radius, mechanical trail, kingpin offset) [m] at once:
    :func:`steer_axis_ground_point`, :func:`scrub_radius`,
    :func:`mechanical_trail` and :func:`kingpin_offset_at_wheel_centre`
    sharing the horizontal spin axis ``a_g`` (the heading is
    ``sigma*(a_g,y, -a_g,x, 0)``)."""
    W, C = _vec(W, "W"), _vec(C, "C")
    a_g = horizontal_spin_axis(a_hat)
    G = _axis_at_height(L, e_hat, z_g)
    P = _axis_at_height(L, e_hat, W[..., 2])
    CG = C - G
    trail = -np.asarray(_sigma(sigma)) * (CG[..., 0] * a_g[..., 1] - CG[..., 1] * a_g[..., 0])
    return G, _scalar_out(_dot(CG, a_g)), _scalar_out(trail), _scalar_out(_dot(W - P, a_g))


# --------------------------------------------------------------------------
# gradients against wheel travel s (chain rule on the angle formulas)
# --------------------------------------------------------------------------
def camber_rate(a_hat, da_ds):
    """Camber gain ``d(gamma)/ds`` [rad/m] from ``a_hat`` and ``d(a_hat)/ds``.

    ``da_ds`` [1/m] is the derivative of the spin axis with respect to wheel
    travel ``s`` (bump positive).  Exact derivative of :func:`camber`, i.e.
    of ``-asin(a_z/|a|)``; the radial part of ``da_ds`` (if any) is ignored.
    """
    return wheel_angles_and_rates(a_hat, da_ds, 1.0)[2]


def toe_rate(a_hat, da_ds, sigma):
    """Bump steer ``d(delta)/ds`` [rad/m], toe-in positive, from ``a_hat`` and
    ``d(a_hat)/ds`` (travel ``s`` bump positive)."""
    return wheel_angles_and_rates(a_hat, da_ds, sigma)[3]


def wheel_angles_and_rates(a_hat, da_ds, sigma):
    """(camber, toe, camber rate, toe rate) [rad, rad, rad/m, rad/m] at once:
    :func:`camber`, :func:`toe` and their exact derivatives along ``da_ds``,
    the two rates sharing the spin axis' horizontal length."""
    a = _vec(a_hat, "a_hat")
    da = _vec(da_ds, "da_ds")
    s = _sigma(sigma)
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    rho2 = a0 ** 2 + a1 ** 2
    with np.errstate(invalid="ignore", divide="ignore"):
        # gamma = -asin(a_z/|a|); delta = atan2(a_x, s*a_y)
        gain = -(da[..., 2] * rho2 - a2 * (a0 * da[..., 0] + a1 * da[..., 1])) / (
            (rho2 + a2 ** 2) * np.sqrt(rho2))
        steer = s * (a1 * da[..., 0] - a0 * da[..., 1]) / rho2
    return camber(a), toe(a, s), _scalar_out(gain), _scalar_out(steer)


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
    w, v, P = _broadcast(w, v, P)
    w2 = _dot(w, w)
    n = np.sqrt(w2)
    rot = n.real > omega_tol
    with np.errstate(invalid="ignore", divide="ignore"):
        point = P + _cross(w, v) / w2[..., None]
        direction = w / n[..., None]
        pitch = _dot(w, v) / w2
    if rot.all():                                  # no pure translation: skip the masks
        return point, direction, _scalar_out(pitch)
    vdir = _unit(v)
    point = np.where(rot[..., None], point, np.nan)
    direction = np.where(rot[..., None], direction, vdir)
    vnz = _norm(v).real > 0
    pitch = np.where(rot, pitch, np.where(vnz, np.inf, np.nan))
    return point, direction, _scalar_out(pitch)


def front_view_instant_centre(omega, v_W, W, tol=1e-12):
    """Front-view instant centre (FVIC) [m]: the point of the transverse
    plane ``x = W_x`` whose front-view (y, z) velocity vanishes,
    ``FVIC = W + (0, -v_z/omega_x, v_y/omega_x)``.

    ``omega``/``v_W``: twist of the wheel carrier relative to the body per
    unit wheel travel (steering locked), ``v_W`` the velocity of the carrier
    point at the wheel centre ``W``.  Only ``omega_x`` is used: this is *not*
    where the 3-D screw axis meets the plane (bump steer and caster change
    tilt the screw axis, and that intersection can lie metres away).
    ``nan`` when ``|omega_x| <= tol`` (parallel arms in front view).
    """
    w = _vec(omega, "omega")
    v = _vec(v_W, "v_W")
    W = _vec(W, "W")
    w, v, W = _broadcast(w, v, W)
    out = np.empty(W.shape, dtype=np.result_type(w, v, W))   # W + (0, -v_z, v_y)/omega_x
    with np.errstate(invalid="ignore", divide="ignore"):
        out[..., 0] = W[..., 0]
        out[..., 1] = W[..., 1] - v[..., 2] / w[..., 0]
        out[..., 2] = W[..., 2] + v[..., 1] / w[..., 0]
    ok = np.abs(w[..., 0]) > tol
    return out if ok.all() else np.where(ok[..., None], out, np.nan)


def side_view_instant_centre(omega, v_W, W, tol=1e-12):
    """Side-view instant centre (SVIC) [m]: the point of the longitudinal
    plane ``y = W_y`` whose side-view (x, z) velocity vanishes,
    ``SVIC = W + (v_z/omega_y, 0, -v_x/omega_y)`` (``omega_y`` alone; see
    :func:`front_view_instant_centre`).  ``nan`` when ``|omega_y| <= tol``."""
    w = _vec(omega, "omega")
    v = _vec(v_W, "v_W")
    W = _vec(W, "W")
    w, v, W = _broadcast(w, v, W)
    out = np.empty(W.shape, dtype=np.result_type(w, v, W))   # W + (v_z, 0, -v_x)/omega_y
    with np.errstate(invalid="ignore", divide="ignore"):
        out[..., 0] = W[..., 0] + v[..., 2] / w[..., 1]
        out[..., 1] = W[..., 1]
        out[..., 2] = W[..., 2] - v[..., 0] / w[..., 1]
    ok = np.abs(w[..., 1]) > tol
    return out if ok.all() else np.where(ok[..., None], out, np.nan)


def point_velocity(omega, v_W, W, P):
    """Velocity of the carrier point at ``P``: ``v_W + omega x (P - W)``
    (same rate unit as the twist, e.g. m per m of wheel travel)."""
    return _vec(v_W, "v_W") + _cross(_vec(omega, "omega"), _vec(P, "P") - _vec(W, "W"))


def contact_point_rate(W, a_hat, z_g, v_W, da_ds, dzg_ds):
    """Rate ``dC/ds`` [m/m] of the rigid-tyre contact point of
    :func:`contact_point` (the geometric point on the ground, not a material
    point), by the chain rule on ``C = W + t d``, ``t = (z_g - W_z)/d_z``.

    ``v_W`` = dW/ds; ``da_ds`` = d(a_hat)/ds (``omega x a_hat``);
    ``dzg_ds`` the ground-height rate (scalar or (N,); ``v_W[z]`` on a rig
    whose wheel pad follows the wheel, so that ``dC_z = dz_g``).
    """
    return contact_point_and_rate(W, a_hat, z_g, v_W, da_ds, dzg_ds)[1]


def contact_point_and_rate(W, a_hat, z_g, v_W, da_ds, dzg_ds):
    """(:func:`contact_point`, :func:`contact_point_rate`) at once [m, m/m],
    sharing the wheel plane's downward direction."""
    a = _vec(a_hat, "a_hat")
    da = _vec(da_ds, "da_ds")
    v = _vec(v_W, "v_W")
    W = _vec(W, "W")
    p = _Z - a[..., 2:] * a
    dp = -da[..., 2:] * a - a[..., 2:] * da
    n = _norm(p)[..., None]
    with np.errstate(invalid="ignore", divide="ignore"):
        u = p / n
    d, dd = -u, -(dp - u * _dot(u, dp)[..., None]) / n
    gap = _num(z_g) - W[..., 2]
    dgap = _num(dzg_ds) - v[..., 2]
    t = gap / d[..., 2]
    dt = (dgap * d[..., 2] - gap * dd[..., 2]) / d[..., 2] ** 2
    t, dt = np.asarray(t)[..., None], np.asarray(dt)[..., None]
    return W + t * d, v + dt * d + t * dd


def roll_centre_height(C, dC_ds):
    """Kinematic roll-centre height above ground [m] from the contact point.

    The line through ``C`` perpendicular to C's front-view velocity
    ``(dC_y, dC_z)`` crosses the vehicle centre plane ``y = 0`` at
    ``h = y_C*dC_y/dC_z`` above ``C`` (the ground), with ``dC_y/dC_z`` the
    half-track change rate.  The same for both sides of a symmetric axle.
    ``nan`` when ``dC_z = 0``.
    """
    C = _vec(C, "C")
    dC = _vec(dC_ds, "dC_ds")
    with np.errstate(invalid="ignore", divide="ignore"):
        h = C[..., 1] * dC[..., 1] / dC[..., 2]
    return _scalar_out(np.where(np.isfinite(h), h, np.nan))


def centre_line_height(C, P, z_g):
    """Height above ground [m] where the front-view (YZ) line from the
    contact point ``C`` through ``P`` (e.g. the FVIC) crosses ``y = 0``:
    the roll centre by the instant-centre route.  ``nan`` when the line is
    parallel to the centre plane or ``P`` is ``nan``."""
    C = _vec(C, "C")
    F = _vec(P, "P")
    with np.errstate(invalid="ignore", divide="ignore"):
        z0 = C[..., 2] + (F[..., 2] - C[..., 2]) * (0.0 - C[..., 1]) / (F[..., 1] - C[..., 1])
        h = z0 - _num(z_g)
    return _scalar_out(np.where(np.isfinite(h), h, np.nan))


def swing_arm_lengths(C, fvic, svic):
    """Front- and side-view swing-arm lengths [m]: ``|FVIC_y - C_y|`` and
    ``|SVIC_x - C_x|`` (``nan`` where the instant centre is at infinity)."""
    C, F, S = _vec(C, "C"), _vec(fvic, "fvic"), _vec(svic, "svic")
    return _scalar_out(_abs(F[..., 1] - C[..., 1])), _scalar_out(_abs(S[..., 0] - C[..., 0]))


def anti_tangent(v_P, axle):
    """``tan(theta)`` of the side-view force line from the velocity ``v_P``
    of the point where the longitudinal force enters the carrier.

    ``v_P``: velocity per unit wheel travel of the contact point as a
    carrier point (outboard brakes or hub drive: torque reacted by the
    carrier) or of the wheel centre (inboard brakes, chassis-mounted
    differential: torque reacted by the chassis).  ``axle``: 'front' or
    'rear'.  ``tan(theta) = +v_x/v_z`` at the front, ``-v_x/v_z`` at the rear:
    positive when the point moves toward the vehicle's middle in bump, which
    resists dive/lift/squat.  It equals ``tan`` of
    :func:`anti_geometry_angle` of the line to the SVIC.
    """
    v = _vec(v_P, "v_P")
    eps = {"front": 1.0, "rear": -1.0}.get(axle)
    if eps is None:
        raise ValueError("axle must be 'front' or 'rear'")
    with np.errstate(invalid="ignore", divide="ignore"):
        return _scalar_out(eps * v[..., 0] / v[..., 2])


def anti_percent(share, tan_theta, wheelbase, cg_height):
    """Anti-dive / anti-lift / anti-squat [%]: ``100*share*tan(theta)*L/h``.

    ``share``: this axle's share of the braking (or drive) force (0..1);
    ``tan_theta`` from :func:`anti_tangent`; ``wheelbase`` L [m];
    ``cg_height`` h [m] above ground.  100 % means the suspension carries the
    whole longitudinal load transfer of the axle without deflecting.
    """
    return _scalar_out(100.0 * _num(share) * _num(tan_theta) * _num(wheelbase) / _num(cg_height))


def pitch_centre(C_f, tan_f, C_r, tan_r):
    """Pitch centre [m] (x, z) of a vehicle: where the front and rear
    side-view force lines cross.  ``C_f``/``C_r``: front and rear points the
    lines start from (contact points or wheel centres) [m]; ``tan_f``,
    ``tan_r`` from :func:`anti_tangent` (the front line rises rearward, the
    rear line forward).  ``nan`` for parallel lines."""
    Cf, Cr = _vec(C_f, "C_f"), _vec(C_r, "C_r")
    tf, tr = np.asarray(tan_f, float), np.asarray(tan_r, float)
    # z = Cf_z + tf*(Cf_x - x) = Cr_z + tr*(x - Cr_x)
    with np.errstate(invalid="ignore", divide="ignore"):
        x = (Cf[..., 2] - Cr[..., 2] + tf * Cf[..., 0] + tr * Cr[..., 0]) / (tf + tr)
    z = Cf[..., 2] + tf * (Cf[..., 0] - x)
    return np.stack([x, z], axis=-1)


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


def rpy_from_rotation(R, gimbal_tol=1e-9):
    """Inverse of :func:`rotation_from_rpy`: ``(phi_x, phi_y, phi_z)`` [rad].

    ``R``: ``(3, 3)`` or ``(N, 3, 3)`` rotation matrices.  Ranges:
    ``phi_x, phi_z`` in (-pi, pi], ``phi_y`` in [-pi/2, pi/2].  At gimbal
    lock (``|cos phi_y| <= gimbal_tol``) ``phi_x`` is set to 0 and the whole
    rotation about the (then coincident) X/Z axes is put into ``phi_z``.

    Hand-written (vectorised) on purpose, measured on this machine: Drake's
    ``RollPitchYaw(RotationMatrix(R))`` costs 6.4 us per matrix in a Python
    loop (9.9 us with the rates of :func:`rpy_rates`) against about 0.1 us
    here, which made axle sweeps 15 % slower (0.074 -> 0.086 ms per point);
    ``scipy.spatial.transform.Rotation`` is vectorised but importing
    scipy.spatial costs 0.2-0.45 s of start-up.  Both libraries are the
    tests' reference for these functions.
    """
    R = _num(R)
    if R.shape[-2:] != (3, 3) or R.ndim not in (2, 3):
        raise UsageError(f"R must be shaped (3, 3) or (N, 3, 3), got {R.shape}")
    cy = _hypot(R[..., 0, 0], R[..., 1, 0])
    phi_y = atan2(-R[..., 2, 0], cy)
    lock = cy.real <= gimbal_tol
    if not lock.any():                               # no gimbal lock: skip the masks
        return (_scalar_out(atan2(R[..., 2, 1], R[..., 2, 2])), _scalar_out(phi_y),
                _scalar_out(atan2(R[..., 1, 0], R[..., 0, 0])))
    phi_x = np.where(lock, 0.0, atan2(R[..., 2, 1], R[..., 2, 2]))
    # at lock: R01 = -sin(phi_z - s*phi_x)..., with phi_x = 0 -> phi_z = atan2(-R01, R11)
    phi_z = np.where(lock, atan2(-R[..., 0, 1], R[..., 1, 1]),
                     atan2(R[..., 1, 0], R[..., 0, 0]))
    return _scalar_out(phi_x), _scalar_out(phi_y), _scalar_out(phi_z)


def rpy_rates(phi_y, phi_z, omega):
    """d(phi_X, phi_Y, phi_Z)/dt [rad/s] (or per unit parameter) from the
    world angular velocity ``omega`` (N, 3) [rad/s], for R = Rz Ry Rx at
    pitch ``phi_y`` and yaw ``phi_z`` (N,) [rad] (what Drake's
    ``RollPitchYaw.CalcRpyDtFromAngularVelocityInParent`` computes;
    vectorised for the reason given in :func:`rpy_from_rotation`)."""
    cz, sz, cp, sp = np.cos(phi_z), np.sin(phi_z), np.cos(phi_y), np.sin(phi_y)
    wx, wy, wz = omega[:, 0], omega[:, 1], omega[:, 2]
    rd = (cz * wx + sz * wy) / cp
    pd = -sz * wx + cz * wy
    yd = wz + sp * rd
    return np.column_stack([rd, pd, yd])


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
    return _scalar_out(atan2(S[..., 2] - P[..., 2], dx))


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

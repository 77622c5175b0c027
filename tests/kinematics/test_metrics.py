"""Physics checks of drake_susp.kinematics.metrics, each through an independent route."""

import numpy as np
import pytest
import scipy.linalg
from scipy.spatial.transform import Rotation

from drake_susp.kinematics import metrics as m

DEG = np.pi / 180.0
Y = np.array([0.0, 1.0, 0.0])
Z = np.array([0.0, 0.0, 1.0])
X = np.array([1.0, 0.0, 0.0])
MIRROR = np.diag([1.0, -1.0, 1.0])


def wheel_rotation(sigma, gamma, delta):
    """Rotation taking the design wheel (spin axis sigma*Y) to camber gamma and
    toe delta, built from *physical* statements rather than the formulas:
    camber rotates about X so that the wheel top moves outboard, toe rotates
    about Z so that the wheel front moves toward the centre plane."""
    r_camber = Rotation.from_rotvec(-sigma * gamma * X)
    r_toe = Rotation.from_rotvec(-sigma * delta * Z)
    return r_toe * r_camber


# --------------------------------------------------------------------------
# camber / toe
# --------------------------------------------------------------------------
@pytest.mark.parametrize("sigma", [1.0, -1.0])
def test_camber_toe_recovered_with_signs(sigma):
    rng = np.random.default_rng(1)
    gam = rng.uniform(-6, 6, 50) * DEG
    dl = rng.uniform(-8, 8, 50) * DEG
    a = np.array([wheel_rotation(sigma, g, d).apply(sigma * Y) for g, d in zip(gam, dl)])
    # the construction really is "top outboard" / "front inboard" for positive angles
    for g, d in zip(gam, dl):
        R = wheel_rotation(sigma, g, d)
        top = Rotation.from_rotvec(-sigma * g * X).apply(Z)
        front = R.apply(X)
        assert np.sign(top[1]) == np.sign(sigma * g)           # top moves outboard if g>0
        assert np.sign(front[1]) == np.sign(-sigma * d)        # front moves inboard if d>0
    np.testing.assert_allclose(m.camber(a), gam, atol=1e-12)
    np.testing.assert_allclose(m.toe(a, sigma), dl, atol=1e-12)
    # scalar form
    assert np.ndim(m.camber(a[0])) == 0
    np.testing.assert_allclose(m.camber(a[0]), gam[0], atol=1e-12)


def test_plain_sign_examples():
    # left wheel, top tilted outboard (+y): outboard spin axis tips down
    g = 2 * DEG
    a_left = np.array([0.0, np.cos(g), -np.sin(g)])
    a_right = np.array([0.0, -np.cos(g), -np.sin(g)])
    assert m.camber(a_left) > 0 and m.camber(a_right) > 0
    # toe-in: left wheel front turns toward -y -> spin axis gains +x
    d = 1 * DEG
    assert m.toe(np.array([np.sin(d), np.cos(d), 0]), 1) > 0
    assert m.toe(np.array([np.sin(d), -np.cos(d), 0]), -1) > 0
    # heading forward for both unsteered wheels
    np.testing.assert_allclose(m.heading(Y, 1), X)
    np.testing.assert_allclose(m.heading(-Y, -1), X)
    np.testing.assert_allclose(m.downward_in_plane(Y), -Z)
    with pytest.raises(ValueError):
        m.toe(Y, 0.5)


# --------------------------------------------------------------------------
# caster / KPI
# --------------------------------------------------------------------------
@pytest.mark.parametrize("sigma", [1.0, -1.0])
def test_caster_kpi_from_axis_geometry(sigma):
    tau, lam, h = 6 * DEG, 11 * DEG, 0.35
    L = np.array([0.02, sigma * 0.70, 0.12])
    # top of axis rearward by h*tan(tau), inboard by h*tan(lam)
    U = L + np.array([-h * np.tan(tau), -sigma * h * np.tan(lam), h])
    e = (U - L) / np.linalg.norm(U - L)
    assert np.isclose(m.caster(e), tau)
    assert np.isclose(m.kingpin_inclination(e, sigma), lam)
    assert m.caster(e) > 0 and m.kingpin_inclination(e, sigma) > 0


# --------------------------------------------------------------------------
# contact point, scrub, trail, kingpin offset (hand-computed geometry)
# --------------------------------------------------------------------------
def test_contact_point_with_camber():
    g = 3 * DEG
    W = np.array([0.1, 0.75, 0.30])
    a = np.array([0.0, np.cos(g), -np.sin(g)])
    C = m.contact_point(W, a, 0.0)
    # positive camber: the bottom of the wheel is inboard of W
    np.testing.assert_allclose(C, [0.1, 0.75 - 0.30 * np.tan(g), 0.0], atol=1e-14)
    d = m.downward_in_plane(a)
    assert abs(d @ a) < 1e-15 and abs(np.cross(a, Z) @ d) < 1e-15


def test_scrub_trail_kingpin_offset_hand_geometry():
    tau, lam = 5 * DEG, 10 * DEG
    W = np.array([0.0, 0.75, 0.30])
    a = Y
    L = np.array([0.0, 0.68, 0.15])
    e = np.array([-np.tan(tau), -np.tan(lam), 1.0])
    e /= np.linalg.norm(e)
    C = m.contact_point(W, a, 0.0)
    G = m.steer_axis_ground_point(L, e, 0.0)
    np.testing.assert_allclose(C, [0, 0.75, 0], atol=1e-15)
    np.testing.assert_allclose(G, [0.15 * np.tan(tau), 0.68 + 0.15 * np.tan(lam), 0.0])
    rs = m.scrub_radius(C, G, a)
    n = m.mechanical_trail(G, C, a, 1)
    ko = m.kingpin_offset_at_wheel_centre(W, L, e, a)
    assert np.isclose(rs, 0.07 - 0.15 * np.tan(lam))       # G inboard -> positive
    assert np.isclose(n, 0.15 * np.tan(tau))               # positive caster -> G ahead
    assert np.isclose(ko, 0.07 + 0.15 * np.tan(lam))
    assert rs > 0 and n > 0


def make_left_corner(rng, n):
    W = np.column_stack([rng.uniform(-0.05, 0.05, n), rng.uniform(0.7, 0.8, n),
                         rng.uniform(0.28, 0.33, n)])
    a = np.array([wheel_rotation(1, g, d).apply(Y) for g, d in
                  zip(rng.uniform(-4, 4, n) * DEG, rng.uniform(-3, 3, n) * DEG)])
    L = W + np.column_stack([rng.uniform(-0.02, 0.02, n), rng.uniform(-0.1, -0.05, n),
                             rng.uniform(-0.17, -0.12, n)])
    e = np.column_stack([rng.uniform(-0.15, 0.0, n), rng.uniform(-0.25, 0.0, n), np.ones(n)])
    e /= np.linalg.norm(e, axis=1)[:, None]
    return W, a, L, e


def corner_metrics(W, a, L, e, sigma, z_g=0.0):
    C = m.contact_point(W, a, z_g)
    G = m.steer_axis_ground_point(L, e, z_g)
    return np.array([m.camber(a), m.toe(a, sigma), m.caster(e),
                     m.kingpin_inclination(e, sigma), m.scrub_radius(C, G, a),
                     m.mechanical_trail(G, C, a, sigma),
                     m.kingpin_offset_at_wheel_centre(W, L, e, a)])


@pytest.mark.parametrize("sigma", [1.0, -1.0])
def test_fused_offsets_and_contact_point_equal_the_single_metrics(sigma):
    """steer_axis_offsets and contact_point_and_rate (the sweep's shared
    routes) give the single-metric functions' numbers on random corners;
    wheel_angles_and_rates (which camber_rate and toe_rate call) gives the
    angles' definitions and their central differences."""
    rng = np.random.default_rng(11)
    W, a, L, e = make_left_corner(rng, 30)
    if sigma < 0:
        W, a, L, e = W @ MIRROR, a @ MIRROR, L @ MIRROR, e @ MIRROR
    z_g = W[:, 2] - rng.uniform(0.28, 0.31, len(W))
    v, da = rng.normal(size=W.shape), np.cross(rng.normal(size=W.shape), a)
    C, dC = m.contact_point_and_rate(W, a, z_g, v, da, v[:, 2])
    np.testing.assert_allclose(C, m.contact_point(W, a, z_g), rtol=0, atol=1e-15)
    np.testing.assert_allclose(dC, m.contact_point_rate(W, a, z_g, v, da, v[:, 2]), rtol=0,
                               atol=1e-15)
    G, scrub, trail, offset = m.steer_axis_offsets(W, C, L, e, a, sigma, z_g)
    G1 = m.steer_axis_ground_point(L, e, z_g)
    np.testing.assert_allclose(G, G1, rtol=0, atol=1e-15)
    np.testing.assert_allclose(scrub, m.scrub_radius(C, G1, a), rtol=0, atol=1e-15)
    np.testing.assert_allclose(trail, m.mechanical_trail(G1, C, a, sigma), rtol=0, atol=1e-15)
    np.testing.assert_allclose(offset, m.kingpin_offset_at_wheel_centre(W, L, e, a), rtol=0,
                               atol=1e-15)
    assert np.all(np.abs(trail) > 1e-4)        # a non-trivial check: the offsets are not zero
    # wheel angles from their definitions, rates by central differences along da
    camber, toe, gain, steer = m.wheel_angles_and_rates(a, da, sigma)
    n = np.linalg.norm(a, axis=1)
    h = 1e-6
    fd = lambda f: (f(a + h * da) - f(a - h * da)) / (2 * h)
    for got, ref, tol in ((camber, -np.arcsin(a[:, 2] / n), 1e-15),
                          (toe, np.arctan2(a[:, 0], sigma * a[:, 1]), 1e-15),
                          (gain, fd(m.camber), 1e-8),
                          (steer, fd(lambda x: m.toe(x, sigma)), 1e-8)):
        np.testing.assert_allclose(got, ref, rtol=1e-6 if tol > 1e-15 else 0, atol=tol)
        assert np.all(np.abs(ref) > 1e-6)


def test_mirror_symmetry():
    rng = np.random.default_rng(7)
    W, a, L, e = make_left_corner(rng, 40)
    left = corner_metrics(W, a, L, e, 1)
    right = corner_metrics(W @ MIRROR, a @ MIRROR, L @ MIRROR, e @ MIRROR, -1)
    np.testing.assert_allclose(right, left, atol=1e-14)
    assert left.shape == (7, 40) and np.all(np.isfinite(left))
    # rates mirror too
    da = rng.normal(size=(40, 3))
    da -= np.sum(da * a, 1)[:, None] * a
    np.testing.assert_allclose(m.toe_rate(a @ MIRROR, da @ MIRROR, -1), m.toe_rate(a, da, 1))
    np.testing.assert_allclose(m.camber_rate(a @ MIRROR, da @ MIRROR), m.camber_rate(a, da))
    np.testing.assert_allclose(m.kingpin_inclination_rate(e @ MIRROR, da @ MIRROR, -1),
                               m.kingpin_inclination_rate(e, da, 1))


# --------------------------------------------------------------------------
# rates vs central finite differences
# --------------------------------------------------------------------------
def _unit_path(v0, v1, v2, s):
    """u(s) = v(s)/|v(s)|, v = v0 + s v1 + s^2 v2; returns u and du/ds."""
    v = v0 + s[:, None] * v1 + (s ** 2)[:, None] * v2
    dv = v1 + 2 * s[:, None] * v2
    n = np.linalg.norm(v, axis=1)[:, None]
    u = v / n
    du = (dv - np.sum(u * dv, 1)[:, None] * u) / n
    return u, du


@pytest.mark.parametrize("sigma", [1.0, -1.0])
def test_rates_vs_finite_differences(sigma):
    rng = np.random.default_rng(3)
    N = 30
    a0 = sigma * Y + rng.normal(scale=0.08, size=(N, 3))
    e0 = Z + rng.normal(scale=0.15, size=(N, 3))
    a1, a2, e1, e2 = (rng.normal(scale=0.5, size=(N, 3)) for _ in range(4))
    s = rng.uniform(-0.05, 0.05, N)
    h = 1e-6
    a, da = _unit_path(a0, a1, a2, s)
    e, de = _unit_path(e0, e1, e2, s)
    ap, _ = _unit_path(a0, a1, a2, s + h)
    am, _ = _unit_path(a0, a1, a2, s - h)
    ep, _ = _unit_path(e0, e1, e2, s + h)
    em, _ = _unit_path(e0, e1, e2, s - h)
    fd = lambda f, p, q: (f(p) - f(q)) / (2 * h)
    np.testing.assert_allclose(m.camber_rate(a, da), fd(m.camber, ap, am), rtol=1e-6, atol=1e-8)
    np.testing.assert_allclose(m.toe_rate(a, da, sigma),
                               fd(lambda x: m.toe(x, sigma), ap, am), rtol=1e-6, atol=1e-8)
    np.testing.assert_allclose(m.caster_rate(e, de), fd(m.caster, ep, em), rtol=1e-6, atol=1e-8)
    np.testing.assert_allclose(m.kingpin_inclination_rate(e, de, sigma),
                               fd(lambda x: m.kingpin_inclination(x, sigma), ep, em),
                               rtol=1e-6, atol=1e-8)


# --------------------------------------------------------------------------
# screw axis and instant centres
# --------------------------------------------------------------------------
def test_screw_axis_pure_rotation_and_screw():
    rng = np.random.default_rng(11)
    N = 20
    Q0 = rng.normal(size=(N, 3))
    u = rng.normal(size=(N, 3))
    u /= np.linalg.norm(u, axis=1)[:, None]
    rate = rng.uniform(0.5, 3.0, N) * rng.choice([-1, 1], N)
    pitch = rng.uniform(-0.2, 0.2, N)
    P = rng.normal(size=(N, 3))
    w = rate[:, None] * u
    v_rot = np.cross(w, P - Q0)
    closest = Q0 + np.sum((P - Q0) * u, 1)[:, None] * u
    # pure rotation: recover the line and zero pitch
    pt, d, p = m.screw_axis(w, v_rot, P)
    np.testing.assert_allclose(pt, closest, atol=1e-12)
    np.testing.assert_allclose(d, np.sign(rate)[:, None] * u, atol=1e-12)
    np.testing.assert_allclose(p, 0.0, atol=1e-12)
    # screw: translation pitch*w along the axis
    pt, d, p = m.screw_axis(w, v_rot + pitch[:, None] * w, P)
    np.testing.assert_allclose(pt, closest, atol=1e-12)
    np.testing.assert_allclose(p, pitch, atol=1e-12)
    # independent property: velocity at the returned point is parallel to omega
    v_axis = v_rot + pitch[:, None] * w + np.cross(w, pt - P)
    np.testing.assert_allclose(np.cross(v_axis, w), 0.0, atol=1e-12)


def test_screw_axis_degenerate():
    pt, d, p = m.screw_axis(np.zeros(3), np.array([0.0, 0.0, 2.0]), np.ones(3))
    assert np.all(np.isnan(pt)) and np.allclose(d, Z) and np.isinf(p)
    pt, d, p = m.screw_axis(np.zeros(3), np.zeros(3), np.ones(3))
    assert np.all(np.isnan(pt)) and np.all(np.isnan(d)) and np.isnan(p)
    assert np.all(np.isnan(m.front_view_instant_centre(np.zeros(3), Z, np.ones(3))))
    # axis parallel to the transverse plane -> no FVIC
    assert np.all(np.isnan(m.front_view_instant_centre(Z, X, np.zeros(3))))


def test_instant_centres_of_known_axis():
    W = np.array([0.1, 0.75, 0.3])
    Q0 = np.array([0.4, 0.2, 0.25])
    u = np.array([1.0, 0.1, 0.05])
    u /= np.linalg.norm(u)
    w = 2.0 * u
    v_W = np.cross(w, W - Q0)
    fv = m.front_view_instant_centre(w, v_W, W)
    sv = m.side_view_instant_centre(w, v_W, W)
    t_f = (W[0] - Q0[0]) / u[0]
    t_s = (W[1] - Q0[1]) / u[1]
    np.testing.assert_allclose(fv, Q0 + t_f * u, atol=1e-12)
    np.testing.assert_allclose(sv, Q0 + t_s * u, atol=1e-12)
    assert fv[0] == W[0] and sv[1] == W[1]


def test_instant_centres_of_a_screw_use_one_rate_component():
    """With a pitch (bump steer, caster change) the screw axis misses the
    instant centres: the FVIC is the point of x = W_x whose (y, z) velocity
    vanishes, whatever omega_y and omega_z are; likewise the SVIC."""
    rng = np.random.default_rng(3)
    W = np.array([0.05, 0.8, 0.3])
    for _ in range(20):
        w = rng.normal(size=3)
        v = rng.normal(size=3)
        fv = m.front_view_instant_centre(w, v, W)
        sv = m.side_view_instant_centre(w, v, W)
        assert fv[0] == W[0] and sv[1] == W[1]
        v_fv = v + np.cross(w, fv - W)
        v_sv = v + np.cross(w, sv - W)
        np.testing.assert_allclose(v_fv[1:], 0.0, atol=1e-12)
        np.testing.assert_allclose(v_sv[[0, 2]], 0.0, atol=1e-12)
        # omega_y, omega_z do not move the FVIC; omega_x, omega_z not the SVIC
        w2 = w * np.array([1.0, 0.0, 0.0]) + np.array([0.0, 5.0, -3.0])
        np.testing.assert_allclose(m.front_view_instant_centre(w2, v, W), fv, atol=1e-12)
        w3 = w * np.array([0.0, 1.0, 0.0]) + np.array([4.0, 0.0, 2.0])
        np.testing.assert_allclose(m.side_view_instant_centre(w3, v, W), sv, atol=1e-12)
    # a screw with pitch: the axis meets x = W_x elsewhere
    u = np.array([1.0, 0.2, 0.1]) / np.linalg.norm([1.0, 0.2, 0.1])
    Q0 = np.array([0.3, 0.1, 0.2])
    w = 1.5 * u
    v = np.cross(w, W - Q0) + 0.3 * w
    axis_point = Q0 + u * (W[0] - Q0[0]) / u[0]
    assert np.linalg.norm(m.front_view_instant_centre(w, v, W) - axis_point) > 0.05


def test_contact_point_rate_is_the_derivative_of_the_contact_point():
    """dC/ds from contact_point_rate against central differences of
    contact_point along a smooth path W(s), a(s), z_g(s)."""
    def path(s):
        g, d = 0.02 + 0.3 * s, -0.03 + 0.5 * s ** 2
        a = np.array([np.cos(g) * np.sin(d), np.cos(g) * np.cos(d), -np.sin(g)])
        W = np.array([0.01 + 0.2 * s, 0.75 + 0.1 * s - 0.4 * s ** 2, 0.3 + s])
        return W, a, 0.02 + 0.7 * s
    for s in (-0.06, 0.0, 0.05):
        h = 1e-6
        W, a, zg = path(s)
        (Wp, ap, zp), (Wm, am, zm) = path(s + h), path(s - h)
        fd = (m.contact_point(Wp, ap, zp) - m.contact_point(Wm, am, zm)) / (2 * h)
        dC = m.contact_point_rate(W, a, zg, (Wp - Wm) / (2 * h), (ap - am) / (2 * h), 0.7)
        np.testing.assert_allclose(dC, fd, atol=1e-8)


def test_anti_tangent_equals_the_line_to_the_svic():
    """For a carrier rotating about an SVIC, the velocity route and the
    line-angle route give the same tan(theta), front and rear."""
    C = np.array([1.3, 0.8, 0.0])
    for axle, dx in (("front", -3.0), ("rear", 3.0)):
        S = C + np.array([dx, 0.0, 0.4])
        w = np.array([0.0, np.sign(dx) * 0.3, 0.0])      # C moves up in bump
        v_C = np.cross(w, C - S)
        assert v_C[2] > 0
        np.testing.assert_allclose(m.anti_tangent(v_C, axle),
                                   np.tan(m.anti_geometry_angle(C, S, axle)), rtol=1e-12)
        assert m.anti_tangent(v_C, axle) > 0
    # 100 % when the line passes through the CG height at the other axle
    L, h = 2.6, 0.5
    assert np.isclose(m.anti_percent(1.0, h / L, L, h), 100.0)
    # pitch centre of two lines with known crossing
    Cf, Cr = np.array([1.3, 0.8, 0.0]), np.array([-1.3, 0.8, 0.0])
    P = m.pitch_centre(Cf, 0.2, Cr, 0.3)
    np.testing.assert_allclose(P, [(0.3 * -1.3 + 0.2 * 1.3) / 0.5 + 0.0, 0.2 * (1.3 - P[0])])
    np.testing.assert_allclose(P[1], 0.3 * (P[0] + 1.3))


def line_intersect_2d(p1, p2, q1, q2):
    A = np.column_stack([p2 - p1, q1 - q2])
    t = np.linalg.solve(A, q1 - p1)
    return p1 + t[0] * (p2 - p1)


def test_double_wishbone_fvic_and_roll_centre():
    """Planar double wishbone (pivot axes along X): the FVIC from the carrier
    twist equals the intersection of the arm lines; the roll-centre routes
    (generic line, symmetric formula, crossing of left and right lines) agree."""
    A, B = np.array([0.20, 0.15]), np.array([0.70, 0.12])   # lower pivot, LBJ (y, z)
    D, E = np.array([0.35, 0.45]), np.array([0.65, 0.50])   # upper pivot, UBJ
    Wyz = np.array([0.76, 0.30])
    perp = lambda r: np.array([-r[1], r[0]])                 # omega_x * x_hat cross (0,y,z)
    # v_B = w_l perp(B-A); v_E = w_u perp(E-D) = v_B + w_c perp(E-B); set w_l = 1
    v_B = perp(B - A)
    M = np.column_stack([perp(E - D), -perp(E - B)])
    w_u, w_c = np.linalg.solve(M, v_B)
    omega = np.array([w_c, 0.0, 0.0])
    # carrier velocity at W
    v_W2 = v_B + w_c * perp(Wyz - B)
    W = np.array([0.0, *Wyz])
    v_W = np.array([0.0, *v_W2])
    fv = m.front_view_instant_centre(omega, v_W, W)
    ic = line_intersect_2d(A, B, D, E)
    np.testing.assert_allclose(fv[1:], ic, atol=1e-12)

    z_g = 0.0
    C = m.contact_point(W, Y, z_g)
    h1 = m.centre_line_height(C, fv, z_g)
    # contact-point route: its front-view velocity on a pad that follows the wheel
    dC = m.contact_point_rate(W, Y, z_g, v_W, np.cross(omega, Y), v_W[2])   # pad follows
    h5 = m.roll_centre_height(C, dC)
    h2 = m.roll_centre_height_symmetric(2 * C[1], fv[1], fv[2] - z_g)
    # crossing of left line and the mirrored right line
    rc = line_intersect_2d(C[1:], fv[1:], (C @ MIRROR)[1:], (fv @ MIRROR)[1:])
    assert abs(rc[0]) < 1e-12
    np.testing.assert_allclose([h1, h2, h5], rc[1], rtol=1e-12)
    # the same for the right corner and a raised ground
    z_g = 0.05
    Wr, fvr = W @ MIRROR, fv @ MIRROR
    Cr = m.contact_point(Wr, -Y, z_g)
    h3 = m.centre_line_height(Cr, fvr, z_g)
    h4 = m.roll_centre_height_symmetric(2 * abs(Cr[1]), -1 * fvr[1], fvr[2] - z_g)
    np.testing.assert_allclose(h3, h4, rtol=1e-12)
    # vectorised
    hv = m.centre_line_height(np.array([C, Cr]), np.array([fv, fvr]), np.array([0.0, z_g]))
    np.testing.assert_allclose(hv, [h1, h3])


# --------------------------------------------------------------------------
# rotations
# --------------------------------------------------------------------------
def test_rpy_round_trip_and_scipy():
    rng = np.random.default_rng(5)
    N = 200
    ang = np.column_stack([rng.uniform(-np.pi, np.pi, N), rng.uniform(-1.5, 1.5, N),
                           rng.uniform(-np.pi, np.pi, N)])
    R = m.rotation_from_rpy(ang[:, 0], ang[:, 1], ang[:, 2])
    R_ref = Rotation.from_euler("ZYX", ang[:, ::-1]).as_matrix()   # intrinsic Z-Y-X
    np.testing.assert_allclose(R, R_ref, atol=1e-13)
    back = np.column_stack(m.rpy_from_rotation(R))
    np.testing.assert_allclose(back, ang, atol=1e-10)
    # gimbal lock: angles not unique, matrix must round-trip
    for py in (np.pi / 2, -np.pi / 2):
        R1 = m.rotation_from_rpy(0.3, py, -0.7)
        np.testing.assert_allclose(m.rotation_from_rpy(*m.rpy_from_rotation(R1)), R1, atol=1e-12)


# --------------------------------------------------------------------------
# rates, frequencies, anti-geometry
# --------------------------------------------------------------------------
def test_wheel_rate_equals_energy_hessian():
    k, l_free = 45e3, 0.40
    l = lambda s: 0.33 - 0.6 * s + 0.8 * s ** 2 - 2.0 * s ** 3      # compressed spring
    V = lambda s: 0.5 * k * (l(s) - l_free) ** 2
    for s in (-0.04, 0.0, 0.03):
        MR = -0.6 + 1.6 * s - 6.0 * s ** 2
        dMR = 1.6 - 12.0 * s
        F_s = k * (l(s) - l_free)                                   # tension positive (<0 here)
        h = 1e-4
        K_fd = (V(s + h) - 2 * V(s) + V(s - h)) / h ** 2
        assert np.isclose(m.wheel_rate(k, MR, F_s, dMR), K_fd, rtol=1e-6)


def test_ride_hop_frequencies_vs_quarter_car():
    K_w, K_t, m_s, m_u = 30e3, 250e3, 400.0, 40.0
    K_r = m.ride_rate(K_w, K_t)
    F = 1000.0
    assert np.isclose(K_r, F / (F / K_w + F / K_t))                 # springs in series
    assert np.isclose(m.ride_frequency((2 * np.pi) ** 2 * 350.0, 350.0), 1.0)

    def quarter_car(ms, mu):
        Kmat = np.array([[K_w, -K_w], [-K_w, K_w + K_t]])
        return np.sqrt(scipy.linalg.eigh(Kmat, np.diag([ms, mu]), eigvals_only=True)) / (2 * np.pi)

    # hop: body held (huge sprung mass); ride: massless wheel
    assert np.isclose(m.hop_frequency(K_w, K_t, m_u), quarter_car(1e12, m_u)[1], rtol=1e-9)
    assert np.isclose(m.ride_frequency(K_r, m_s), quarter_car(m_s, 1e-9)[0], rtol=1e-6)


def test_roll_stiffness_by_virtual_work():
    t, K_w, phi = 1.55, 28e3, 1e-3
    # body rolls by phi: each wheel spring deflects (t/2)*phi, force K_w*(t/2)*phi at arm t/2
    M = 2 * K_w * (t / 2) * phi * (t / 2)
    assert np.isclose(m.roll_stiffness(t, K_w), M / phi)


def test_anti_geometry():
    Lwb, h = 2.7, 0.55
    C_f = np.array([1.2, 0.75, 0.0])
    # front: 100 % anti-dive with all-front braking when the SVIC lies on the
    # line from C to the CG height above the rear axle
    svic = C_f + np.array([-0.8 * Lwb, 0.0, 0.8 * h])
    th = m.anti_geometry_angle(C_f, svic, "front")
    assert np.isclose(m.anti_dive_percent(1.0, th, Lwb, h), 100.0)
    # force route: brake force beta*F at C, link vertical share beta*F*tan(theta),
    # total load transfer F*h/L
    beta, F = 0.65, 8000.0
    th2 = 12 * DEG
    assert np.isclose(m.anti_dive_percent(beta, th2, Lwb, h),
                      100 * beta * F * np.tan(th2) / (F * h / Lwb))
    # SVIC ahead of the front wheel -> pro-dive
    assert m.anti_dive_percent(1.0, m.anti_geometry_angle(C_f, C_f + [0.5, 0, 0.1], "front"),
                               Lwb, h) < 0
    # rear: line from W to CG height above the front axle -> 100 % anti-squat
    W_r = np.array([-1.5, 0.75, 0.3])
    svic_r = W_r + np.array([0.5 * Lwb, 0.0, 0.5 * h])
    assert np.isclose(m.anti_squat_percent(m.anti_geometry_angle(W_r, svic_r, "rear"), Lwb, h),
                      100.0)
    with pytest.raises(ValueError):
        m.anti_geometry_angle(W_r, svic_r, "middle")


def test_all_exports_exist():
    for name in m.__all__:
        assert callable(getattr(m, name))

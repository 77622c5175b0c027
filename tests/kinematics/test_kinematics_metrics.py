"""K&C metric columns of the corner sweeps against independent routes:
closed-form angles of Fallah et al., hand computations with the conventions
formulas at the design pose, numerical derivatives of the curves, the
symmetric-axle roll-centre formula, a finite-difference screw axis, and the
Lamat design variation.
"""

import numpy as np
import pytest

from drake_susp.suspension.model import MakeSuspensionModel
from drake_susp.kinematics.sweep import RunKinematicSweep

DEG = 180.0 / np.pi

# Fallah, Mahzoon, Eghtesad (2008), section 6: Peugeot 405 GLX hardpoints
# [mm] in the paper's axes (x rearward, y outboard of the right corner, z up).
FALLAH_A1 = np.array([503.46, 687.25, 191.5])       # lower ball joint
FALLAH_C0 = np.array([534.42, 567.875, 868.4])      # strut top mount
FALLAH_P1 = np.array([509.23, 748.94, 279.66])      # wheel centre
# the paper's axes -> ISO 8855 for a right corner: (-x, -y, z)
PAPER_TO_ISO = np.diag([-1.0, -1.0, 1.0])


def _mid(values):
    i = int(np.argmin(np.abs(values)))
    assert values[i] == 0.0
    return i


def _paper(p_iso_m):
    """ISO [m] -> Fallah's axes [mm]."""
    return (PAPER_TO_ISO.T @ np.asarray(p_iso_m).T).T * 1e3


def _fallah_caster_kpi(A, C):
    """Fallah section 3: caster = atan((x_C0 - x_A)/(z_C0 - z_A)),
    kingpin = atan((y_A - y_C0)/(z_C0 - z_A)), paper axes [deg]."""
    A = np.atleast_2d(A)
    caster = np.degrees(np.arctan((C[0] - A[:, 0]) / (C[2] - A[:, 2])))
    kpi = np.degrees(np.arctan((A[:, 1] - C[1]) / (C[2] - A[:, 2])))
    return caster, kpi


# --------------------------------------------------------------------------
# MacPherson: Fallah's closed forms
# --------------------------------------------------------------------------
def test_fallah_literals_match_the_shipped_file(models):
    spec = models["macpherson_405"].spec
    for name, lit in (("lca_upright", FALLAH_A1), ("strut_chassis", FALLAH_C0),
                      ("wheel_center", FALLAH_P1)):
        np.testing.assert_allclose(spec.hardpoints[name], PAPER_TO_ISO @ lit / 1e3,
                                   rtol=0, atol=1e-15)


def test_macpherson_caster_kpi_closed_form_along_sweep(models, sweeps, geo):
    """At every pose, Fallah's caster and kingpin formulas applied to the
    solved lower ball joint A_j and the fixed top mount C0 give the sweep's
    caster_deg and kpi_deg to 1e-9 deg (exact: same line, other formula)."""
    model = models["macpherson_405"]
    res = sweeps("macpherson_405")
    ctx = model.plant.CreateDefaultContext()
    A = _paper([geo.carrier_point(model, ctx, q, "lca_upright") for q in res.q])
    caster, kpi = _fallah_caster_kpi(A, FALLAH_C0)
    np.testing.assert_allclose(res.columns["caster_deg"], caster, rtol=0, atol=1e-9)
    np.testing.assert_allclose(res.columns["kpi_deg"], kpi, rtol=0, atol=1e-9)
    assert np.ptp(caster) > 1.0 and np.ptp(kpi) > 3.0    # the angles really vary


def test_macpherson_design_caster_kpi_vs_paper_hardpoints(models, sweeps, geo):
    """Against Fallah's hardpoints as printed.  The printed points do not
    close exactly (C0 lies ~1.8e-7 m off the C1-j1 strut line, rounding of
    the paper); assembly moves A1 by |dA| (measured 1.4e-8 m, asserted
    < 3e-7 m), which tilts the A1-C0 line by at most |dA|/|C0 - A1| rad.
    That bound (1.2e-6 deg here; the actual difference is 3.9e-7 deg) is the
    tolerance.  Against the *assembled* A1 the agreement is 1e-9 deg (see
    the test above)."""
    model = models["macpherson_405"]
    res = sweeps("macpherson_405")
    i = _mid(res.columns["travel_mm"])
    ctx = model.plant.CreateDefaultContext()
    A_asm = _paper(geo.carrier_point(model, ctx, res.q[i], "lca_upright"))
    dA = np.linalg.norm(A_asm - FALLAH_A1) * 1e-3              # [m]
    assert dA < 3e-7                                           # assembly only polishes
    tol_deg = np.degrees(dA / (np.linalg.norm(FALLAH_C0 - FALLAH_A1) * 1e-3)) + 1e-12
    caster_cf, kpi_cf = _fallah_caster_kpi(FALLAH_A1, FALLAH_C0)
    # closed form of the printed hardpoints: 2.618765 deg caster, 10.001582 deg KPI
    assert abs(res.columns["caster_deg"][i] - caster_cf[0]) <= tol_deg
    assert abs(res.columns["kpi_deg"][i] - kpi_cf[0]) <= tol_deg
    assert caster_cf[0] == pytest.approx(2.61876, abs=1e-5)
    assert kpi_cf[0] == pytest.approx(10.00158, abs=1e-5)


def test_macpherson_track_alteration(models, sweeps, geo):
    """Fallah's track alteration is y_A1 - y_Aj in the paper's axes (y
    outboard), i.e. positive when A moves *inboard*.  Ours,
    track_alteration_mm, is the outboard displacement of A: ours = -Fallah.
    Its slope at design equals the tangent of A's circle about the arm axis
    D-E (outboard per upward motion), positive because A1 hangs below the
    axis: A1 swings outboard in bump."""
    model = models["macpherson_405"]
    res = sweeps("macpherson_405", step=0.5)
    ctx = model.plant.CreateDefaultContext()
    A = _paper([geo.carrier_point(model, ctx, q, "lca_upright") for q in res.q])
    i = _mid(res.columns["travel_mm"])
    fallah = A[i, 1] - A[:, 1]
    np.testing.assert_allclose(res.columns["track_alteration_mm"], -fallah, rtol=0, atol=1e-9)
    # circle tangent at design, in the paper's axes
    E = np.array([501.17, 379.0, 243.67])     # Fallah: E and D, the arm's hinge points
    D = np.array([789.02, 379.5, 259.37])
    u = (D - E) / np.linalg.norm(D - E)
    r = (A[i] - E) - u * ((A[i] - E) @ u)
    t = np.cross(u, r)
    slope_cf = t[1] / t[2]                     # d(y outboard)/dz of A
    slope = np.gradient(res.columns["track_alteration_mm"], A[:, 2])[i]
    assert slope_cf > 0
    assert slope == pytest.approx(slope_cf, rel=1e-4)


# --------------------------------------------------------------------------
# contact-patch metrics at the design pose, by hand (conventions formulas)
# --------------------------------------------------------------------------
def test_macpherson_scrub_and_trail_by_hand(sweeps):
    """Scrub radius and trail at design from the printed hardpoints only.
    W = P1, spin axis outboard (0, -1, 0) in ISO for this right wheel
    (sigma = -1), ground z_g = W_z - 279.66 mm = 0 (the paper's ground).
    Tolerance 1e-3 mm: the assembly moves points by < 3e-7 m and the
    offsets at the ground are Lipschitz with constant < 3 in those moves."""
    res = sweeps("macpherson_405")
    i = _mid(res.columns["travel_mm"])
    sigma = -1.0
    W, L, U = (PAPER_TO_ISO @ p / 1e3 for p in (FALLAH_P1, FALLAH_A1, FALLAH_C0))
    a = np.array([0.0, -1.0, 0.0])
    z_g = W[2] - 0.27966
    assert abs(z_g) < 1e-15
    C = np.array([W[0], W[1], z_g])           # d = -z for a vertical wheel plane
    e = (U - L) / np.linalg.norm(U - L)
    G = L + e * (z_g - L[2]) / e[2]
    a_g = a                                    # already horizontal
    h = sigma * np.cross(a, [0.0, 0.0, 1.0])
    np.testing.assert_allclose(h, [1.0, 0.0, 0.0])   # heading is forward
    scrub = (C - G) @ a_g * 1e3
    trail = (G - C) @ h * 1e3
    P = L + e * (W[2] - L[2]) / e[2]
    offset = (W - P) @ a_g * 1e3
    assert res.columns["scrub_radius_mm"][i] == pytest.approx(scrub, abs=1e-3)
    assert res.columns["trail_mm"][i] == pytest.approx(trail, abs=1e-3)
    assert res.columns["kingpin_offset_mm"][i] == pytest.approx(offset, abs=1e-3)
    # positive scrub (G inboard of C) and positive trail (G ahead of C)
    assert scrub > 20 and trail > 10


def _contact_points(model, geo, qs):
    """Contact points [m] recomputed from the carrier pose of each q (a route
    independent of the sweep's own columns)."""
    w = model.spec.guided.wheels[0]
    ctx = model.plant.CreateDefaultContext()
    out = []
    for q in qs:
        X = geo.body_pose(model, ctx, q, model.guided)
        W = X[:3, :3] @ model.carrier_points[w.center_point] + X[:3, 3]
        out.append(geo.contact_point(W, X[:3, :3] @ w.spin_axis, w.loaded_radius))
    return np.array(out)


@pytest.mark.parametrize("name", ["macpherson_405", "five_link", "five_link_lamat_variant"])
def test_half_track_change_from_contact_point(models, sweeps, geo, name):
    """half_track_change = sigma*(C_y - C_y(design)) with C = W + t d
    recomputed from the carrier pose; zero at the (separately solved)
    travel-0 row; and non-trivial elsewhere."""
    model = models[name]
    res = sweeps(name)
    C = _contact_points(model, geo, res.q)
    i = _mid(res.columns["travel_mm"])
    col = res.columns["half_track_change_mm"]
    assert abs(col[i]) <= 1e-9
    np.testing.assert_allclose(col, model.spec.guided.wheels[0].sigma * (C[:, 1] - C[i, 1]) * 1e3, rtol=0, atol=1e-9)
    assert np.abs(col).max() > 1.0


# --------------------------------------------------------------------------
# gradient columns vs numerical derivatives of the curves
# --------------------------------------------------------------------------
GRADIENT_PAIRS = [("camber_gain_deg_per_mm", "camber_deg"),
                  ("bump_steer_deg_per_mm", "toe_deg"),
                  ("caster_gain_deg_per_mm", "caster_deg"),
                  ("spring_motion_ratio", "spring_length_mm"),
                  ("damper_motion_ratio", "damper_length_mm"),
                  ("damper_motion_ratio", "shock_length_mm")]


@pytest.mark.parametrize("name", ["macpherson_405", "five_link", "five_link_lamat_variant"])
def test_gradient_columns_match_numerical_derivatives(sweeps, name):
    """Central differences have error h^2/6 f''' (f''' estimated from the
    analytic column); the error must stay within twice that bound, and
    halving h must cut it by ~4 -- an analytic column that were off by
    any fixed amount would not converge."""
    coarse, fine = sweeps(name, step=1.0), sweeps(name, step=0.5)
    checked = 0
    for grad, curve in GRADIENT_PAIRS:
        if grad not in fine.columns or curve not in fine.columns:
            continue
        errors = []
        for res, h in ((coarse, 1.0), (fine, 0.5)):
            s = res.columns["travel_mm"]
            g = res.columns[grad]
            num = np.gradient(res.columns[curve], s, edge_order=2)
            err = np.abs(num - g)[1:-1]
            f3 = np.gradient(np.gradient(g, s), s)
            bound = 2 * h * h / 6 * np.abs(f3).max() + 1e-12 * np.abs(g).max() + 1e-13
            assert err.max() <= bound, f"{name} {grad}: {err.max():.3g} > {bound:.3g}"
            errors.append(err.max())
        if errors[0] > 1e-10:
            assert 3.0 < errors[0] / errors[1] < 5.0, f"{name} {grad}: {errors}"
        checked += 1
    assert checked >= (5 if name == "macpherson_405" else 4)


def test_motion_ratio_sign(sweeps):
    """MR = dl/ds: the spring shortens in bump, so MR < 0 (coil spring over
    a MacPherson strut: |MR| close to 1)."""
    c = sweeps("macpherson_405").columns
    assert np.all(np.diff(c["spring_length_mm"]) < 0)
    assert np.all(c["spring_motion_ratio"] < 0)
    assert np.all(np.abs(c["spring_motion_ratio"]) > 0.8)


# --------------------------------------------------------------------------
# roll centre and front-view instant centre
# --------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["macpherson_405", "five_link"])
def test_roll_centre_symmetric_formula_at_design(models, sweeps, geo, name):
    """At design (zero camber and toe) the contact point's front-view
    velocity is perpendicular to C-FVIC, so the roll centre equals the
    instant-centre construction h = (t/2) z_IC/(t/2 - y_IC), with t/2 =
    sigma*C_y (C recomputed from the pose), y_IC = sigma*fvic_y, z_IC =
    fvic_z above ground.  Off design the two differ by the contact point's
    motion around the tyre (a few mm at full travel, see
    test_instant_centres)."""
    model = models[name]
    res = sweeps(name)
    w = model.spec.guided.wheels[0]
    i = _mid(res.columns["travel_mm"])
    t2 = w.sigma * _contact_points(model, geo, res.q[i:i + 1])[0, 1] * 1e3
    c = res.columns
    y_ic, z_ic = w.sigma * c["fvic_y_mm"][i], c["fvic_z_mm"][i]
    # rtol 1e-7: the assembled MacPherson design pose is ~1e-8 m off the
    # printed points, so its camber and toe are ~1e-8 rad rather than 0.
    np.testing.assert_allclose(c["roll_centre_height_mm"][i], t2 * z_ic / (t2 - y_ic),
                               rtol=1e-7)
    assert np.ptp(c["roll_centre_height_mm"]) > 50.0   # it moves a lot over +-80 mm


@pytest.mark.parametrize("name", ["macpherson_405", "five_link", "double_wishbone"])
@pytest.mark.parametrize("s_mm", [-50.0, 0.0, 50.0])
def test_fvic_from_finite_difference_twist(models, geo, name, s_mm):
    """The FVIC and SVIC from the carrier twist obtained by central
    differences of the solved poses (h = 0.1 mm): omega = vee(dR/ds R^T),
    v_W = dW/ds; the FVIC is the point of x = W_x whose (y, z) velocity
    vanishes, W + (0, -v_z/w_x, v_y/w_x), the SVIC likewise.  FD truncation
    ~h^2 relative, the centres lie metres away: 1e-5 of |IC - W|."""
    model = models[name] if name in models else MakeSuspensionModel(name)
    h = 1e-4
    s = s_mm * 1e-3
    res = RunKinematicSweep(model, np.array([s - h, s, s + h]))
    w = model.spec.guided.wheels[0]
    X = res.body_poses[model.guided]
    pW = model.carrier_points[w.center_point]
    Wp = [X[k, :3, :3] @ pW + X[k, :3, 3] for k in range(3)]
    dR = (X[2, :3, :3] - X[0, :3, :3]) / (2 * h)
    omega = geo.vee(dR @ X[1, :3, :3].T)
    v = (Wp[2] - Wp[0]) / (2 * h)
    F = Wp[1] + np.array([0.0, -v[2] / omega[0], v[1] / omega[0]])
    S = Wp[1] + np.array([v[2] / omega[1], 0.0, -v[0] / omega[1]])
    z_g = Wp[1][2] - w.loaded_radius
    c = res.columns
    got_f = np.array([Wp[1][0], c["fvic_y_mm"][1] * 1e-3, c["fvic_z_mm"][1] * 1e-3 + z_g])
    got_s = np.array([c["svic_x_mm"][1] * 1e-3, Wp[1][1], c["svic_z_mm"][1] * 1e-3 + z_g])
    assert np.linalg.norm(got_f - F) <= 1e-5 * np.linalg.norm(F - Wp[1])
    assert np.linalg.norm(got_s - S) <= 1e-5 * np.linalg.norm(S - Wp[1])


# --------------------------------------------------------------------------
# Lamat's design variation
# --------------------------------------------------------------------------
# Lamat (2010), section 4: "the coordinate of the joint is [-64 413 327] ...
# We change the coordinate to [-94 433 337]" [mm], i.e. (-30, +20, +10) mm.
LAMAT_FRAME1_BEFORE = np.array([-64.0, 413.0, 327.0])
LAMAT_FRAME1_AFTER = np.array([-94.0, 433.0, 337.0])


def test_lamat_variant_moves_one_point_exactly(models):
    base, var = models["five_link"].spec, models["five_link_lamat_variant"].spec
    offset = (LAMAT_FRAME1_AFTER - LAMAT_FRAME1_BEFORE) * 1e-3   # ISO axes as the model's
    assert set(base.hardpoints) == set(var.hardpoints)
    for name, p in base.hardpoints.items():
        d = var.hardpoints[name] - p
        expected = offset if name == "upper_front_chassis" else np.zeros(3)
        np.testing.assert_allclose(d, expected, rtol=0, atol=1e-15, err_msg=name)
    # the rod is re-pointed: its length follows from the new chassis point
    L_base = np.linalg.norm(base.hardpoints["upper_upright"] - base.hardpoints["upper_front_chassis"])
    L_var = np.linalg.norm(var.hardpoints["upper_upright"] - var.hardpoints["upper_front_chassis"])
    assert abs(L_var - L_base) > 1e-3


def test_lamat_variant_same_design_pose_different_curves(models, sweeps, geo):
    base, var = sweeps("five_link"), sweeps("five_link_lamat_variant")
    i = _mid(base.columns["travel_mm"])
    mb, mv = models["five_link"], models["five_link_lamat_variant"]
    np.testing.assert_allclose(var.body_poses["upright"][i], base.body_poses["upright"][i],
                               rtol=0, atol=1e-12)
    cb, cv = mb.plant.CreateDefaultContext(), mv.plant.CreateDefaultContext()
    for name in mb.carrier_points:
        np.testing.assert_allclose(geo.carrier_point(mv, cv, var.q[i], name),
                                   geo.carrier_point(mb, cb, base.q[i], name),
                                   rtol=0, atol=1e-12, err_msg=name)
    for col in ("camber_deg", "toe_deg", "dx_wc_mm", "dy_wc_mm"):
        assert abs(var.columns[col][i] - base.columns[col][i]) <= 1e-9
    # away from design the moved rod changes the curves
    assert abs(var.columns["camber_deg"][-1] - base.columns["camber_deg"][-1]) > 0.1
    assert abs(var.columns["camber_deg"][0] - base.columns["camber_deg"][0]) > 0.1
    assert np.abs(var.columns["toe_deg"] - base.columns["toe_deg"]).max() > 0.01

"""Roll centre, instant centres, anti-geometry and rates of the shipped
corners through independent routes: finite differences of the solved poses,
the front-view arm-line construction of a planar double wishbone, the
mirrored corner, and the spring energy that Drake's own force element holds.
"""

import numpy as np
import pytest
import yaml

from drake_susp.kinematics import metrics as km
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.suspension.loader import resolve_model_path
from drake_susp.suspension.model import MakeSuspensionModel

CORNERS = ("double_wishbone", "macpherson_405", "five_link", "five_link_lamat_variant")
TRAVEL = np.array([-0.08, -0.04, 0.0, 0.04, 0.08])
H = 1e-5          # [m] central-difference step of the pose routes


@pytest.fixture(scope="module")
def corners():
    return {n: MakeSuspensionModel(n) for n in CORNERS}


def _carrier(model, res, k):
    """Wheel centre, spin axis and carrier pose of sample k (body poses)."""
    w = model.spec.guided.wheels[0]
    X = res.body_poses[model.guided][k]
    return X[:3, :3] @ model.carrier_points[w.center_point] + X[:3, 3], X[:3, :3] @ w.spin_axis, X


def _triples(model, s):
    """Sweep at s - H, s, s + H."""
    return RunKinematicSweep(model, np.array([s - H, s, s + H]))


def test_double_wishbone_design_roll_centre(corners):
    """Issue 7 acceptance: Chrono's generic double wishbone with a 309.9 mm
    tyre has its roll centre 184.9 +- 1 mm above ground at design."""
    c = RunKinematicSweep(corners["double_wishbone"], np.array([0.0])).columns
    assert abs(c["roll_centre_height_mm"][0] - 184.9) <= 1.0


@pytest.mark.parametrize("name", CORNERS)
def test_roll_centre_is_the_contact_point_construction(corners, name):
    """Over the whole travel the roll-centre column equals y_C dC_y/dC_z with
    C the contact point recomputed from the carrier poses and its rate taken
    by central differences (positions only; the tangent is not used)."""
    model = corners[name]
    w = model.spec.guided.wheels[0]
    for s in TRAVEL:
        res = _triples(model, s)
        C = []
        for k in range(3):
            W, a, _ = _carrier(model, res, k)
            C.append(km.contact_point(W, a, W[2] - w.loaded_radius))
        dC = (C[2] - C[0]) / (2 * H)
        h_fd = C[1][1] * dC[1] / dC[2] * 1e3
        assert abs(res.columns["roll_centre_height_mm"][1] - h_fd) < 1e-3, (name, s)
    # sane numbers: within the wheel's height over +-80 mm
    c = RunKinematicSweep(model, TRAVEL).columns
    assert np.all(np.abs(c["roll_centre_height_mm"]) < 2 * w.loaded_radius * 1e3)


@pytest.mark.parametrize("name", CORNERS)
def test_fvic_line_agrees_at_design_and_closely_off_design(corners, name):
    """The line C-FVIC (omega_x route) and the contact-point route coincide
    at design; off design they differ by the contact point's motion around
    the tyre, a few mm at most here."""
    model = corners[name]
    w = model.spec.guided.wheels[0]
    res = RunKinematicSweep(model, TRAVEL)
    c = res.columns
    h_line = []
    for k in range(len(TRAVEL)):
        W, a, _ = _carrier(model, res, k)
        z_g = W[2] - w.loaded_radius
        C = km.contact_point(W, a, z_g)
        F = np.array([W[0], c["fvic_y_mm"][k] * 1e-3, c["fvic_z_mm"][k] * 1e-3 + z_g])
        h_line.append(km.centre_line_height(C, F, z_g) * 1e3)
    h_line = np.array(h_line)
    assert abs(h_line[2] - c["roll_centre_height_mm"][2]) < 1e-5
    assert np.max(np.abs(h_line - c["roll_centre_height_mm"])) < 6.0


def _planar_double_wishbone(tmp_path):
    """Chrono's double wishbone made planar: every point at x = 0 except the
    tie rod, parallel to the lower arm and offset 0.2 m rearward (so the
    carrier does not steer); arm hinges along X."""
    raw = yaml.safe_load(resolve_model_path("double_wishbone").read_text())
    hp = raw["hardpoints"]
    yz = {k: v[1:] for k, v in hp.items()}
    for k in hp:
        hp[k] = [0.0, *yz[k]]
    for arm in ("uca", "lca"):
        hp[f"{arm}_chassis_front"] = [0.2, *yz[f"{arm}_chassis_front"]]
        hp[f"{arm}_chassis_back"] = [-0.2, *yz[f"{arm}_chassis_front"]]
    hp["tierod_chassis"] = [-0.2, *yz["lca_chassis_front"]]
    hp["tierod_upright"] = [-0.2, *yz["lca_upright"]]
    for link in raw["links"]:
        link.pop("com", None)
    for m in raw["guided_body"]["mass_elements"]:
        if isinstance(m["com"], list):
            m["com"][0] = 0.0
    path = tmp_path / "planar_dw.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path, hp


def _intersect(p1, p2, q1, q2):
    A = np.column_stack([p2 - p1, q1 - q2])
    t = np.linalg.solve(A, q1 - p1)
    return p1 + t[0] * (p2 - p1)


def test_planar_double_wishbone_arm_lines(tmp_path):
    """Planar double wishbone: the FVIC is the crossing of the two arm lines
    (pivot to ball joint, front view) at every travel, and at design the
    roll centre is where the line from C through that crossing meets y = 0."""
    path, hp = _planar_double_wishbone(tmp_path)
    model = MakeSuspensionModel(path)
    res = RunKinematicSweep(model, TRAVEL)
    c = res.columns
    w = model.spec.guided.wheels[0]
    assert np.max(np.abs(c["toe_deg"])) < 1e-9            # really planar
    ctx = model.plant.CreateDefaultContext()
    for k, q in enumerate(res.q):
        model.plant.SetPositions(ctx, q)
        X = res.body_poses[model.guided][k]
        ball = lambda n: (X[:3, :3] @ model.carrier_points[n] + X[:3, 3])[1:]
        pivot = lambda n: np.asarray(hp[n][1:], float)
        ic = _intersect(pivot("lca_chassis_front"), ball("lca_upright"),
                        pivot("uca_chassis_front"), ball("uca_upright"))
        W, a, _ = _carrier(model, res, k)
        z_g = W[2] - w.loaded_radius
        np.testing.assert_allclose([c["fvic_y_mm"][k], c["fvic_z_mm"][k]],
                                   [ic[0] * 1e3, (ic[1] - z_g) * 1e3], rtol=1e-9)
        C = km.contact_point(W, a, z_g)
        h_arm = (C[2] + (ic[1] - C[2]) * (0 - C[1]) / (ic[0] - C[1]) - z_g) * 1e3
        if TRAVEL[k] == 0.0:
            np.testing.assert_allclose(c["roll_centre_height_mm"][k], h_arm, rtol=1e-9)
        else:   # the contact point slides around the cambered tyre: tan^2(camber)
            assert abs(c["roll_centre_height_mm"][k] - h_arm) < 0.5


def test_mirrored_corner_gives_the_same_centres(tmp_path, corners):
    """The double wishbone written as a right corner (y outboard, file axes
    mirrored) has the same roll centre, mirrored FVIC, same SVIC, swing
    arms, anti-geometry and rates at every travel."""
    raw = yaml.safe_load(resolve_model_path("double_wishbone").read_text())
    raw["side"] = "right"
    raw["axes"] = {"x": "forward", "y": "outboard", "z": "up"}
    raw["guided_body"]["wheels"][0]["side"] = "right"
    path = tmp_path / "dw_right.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    left = RunKinematicSweep(corners["double_wishbone"], TRAVEL).columns
    right = RunKinematicSweep(MakeSuspensionModel(path), TRAVEL).columns
    np.testing.assert_allclose(right["fvic_y_mm"], -left["fvic_y_mm"], rtol=1e-9)
    for key in ("roll_centre_height_mm", "fvic_z_mm", "svic_x_mm", "svic_z_mm",
                "fv_swing_arm_mm", "sv_swing_arm_mm", "anti_lift_percent",
                "anti_squat_percent", "wheel_rate_N_per_mm", "camber_deg", "toe_deg"):
        np.testing.assert_allclose(right[key], left[key], rtol=1e-9, atol=1e-9, err_msg=key)


@pytest.mark.parametrize("name", ["double_wishbone", "macpherson_405", "five_link"])
def test_anti_geometry_from_positions(corners, name):
    """Anti-geometry through positions only: the carrier point at the
    contact patch (outboard brakes) and the wheel centre (inboard drive) are
    followed through the solved poses; tan(theta) = eps*dx/dz by central
    differences; anti % = 100 share tan(theta) L/h with the vehicle data.
    At design the side-view line from C through the SVIC gives the same angle."""
    model = corners[name]
    v = model.spec.extra["vehicle"]
    w = model.spec.guided.wheels[0]
    eps = 1.0 if v.axle == "front" else -1.0
    braking = "anti_dive_percent" if v.axle == "front" else "anti_lift_percent"
    drive = "anti_lift_drive_percent" if v.axle == "front" else "anti_squat_percent"
    for s in TRAVEL:
        res = _triples(model, s)
        W1, a1, X1 = _carrier(model, res, 1)
        C1 = km.contact_point(W1, a1, W1[2] - w.loaded_radius)
        p_B = X1[:3, :3].T @ (C1 - X1[:3, 3])         # the contact point as a carrier point
        track = lambda k, p: res.body_poses[model.guided][k][:3, :3] @ p \
            + res.body_poses[model.guided][k][:3, 3]
        vC = (track(2, p_B) - track(0, p_B)) / (2 * H)
        vW = (_carrier(model, res, 2)[0] - _carrier(model, res, 0)[0]) / (2 * H)
        tan_b = eps * vC[0] / vC[2]
        tan_d = eps * vW[0] / vW[2]
        c = res.columns
        np.testing.assert_allclose(c[braking][1], 100 * v.share("braking") * tan_b
                                   * v.wheelbase / v.cg_height, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(c[drive][1], 100 * v.share("drive") * tan_d
                                   * v.wheelbase / v.cg_height, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(c["sv_brake_angle_deg"][1], np.degrees(np.arctan(tan_b)),
                                   rtol=1e-5, atol=1e-7)
        np.testing.assert_allclose(c["sv_drive_angle_deg"][1], np.degrees(np.arctan(tan_d)),
                                   rtol=1e-5, atol=1e-7)
        # swing arms from the recomputed contact point and the instant centres
        np.testing.assert_allclose(c["fv_swing_arm_mm"][1],
                                   abs(c["fvic_y_mm"][1] - C1[1] * 1e3), rtol=1e-9)
        np.testing.assert_allclose(c["sv_swing_arm_mm"][1],
                                   abs(c["svic_x_mm"][1] - C1[0] * 1e3), rtol=1e-9)
        if s == 0.0:
            S = np.array([c["svic_x_mm"][1] * 1e-3, W1[1], c["svic_z_mm"][1] * 1e-3 + C1[2]])
            th = km.anti_geometry_angle(C1, S, v.axle)
            np.testing.assert_allclose(np.tan(th), tan_b, rtol=1e-5)


def _spring_energy(model, q):
    """Elastic energy [J] of the model's Drake LinearSpringDamper elements,
    from their own end points, free length and stiffness and the plant's
    point positions (Drake 1.51.1 does not implement the potential energy of
    the top-mount bushing, which holds ~1e-6 of it)."""
    from pydrake.multibody.tree import ForceElementIndex, LinearSpringDamper
    plant = model.plant
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q)
    V = 0.0
    for i in range(plant.num_force_elements()):
        f = plant.get_force_element(ForceElementIndex(i))
        if not isinstance(f, LinearSpringDamper):
            continue
        ends = [plant.CalcPointsPositions(ctx, b.body_frame(), p.reshape(3, 1),
                                          plant.world_frame()).ravel()
                for b, p in ((f.bodyA(), f.p_AP()), (f.bodyB(), f.p_BQ()))]
        V += 0.5 * f.stiffness() * (np.linalg.norm(ends[1] - ends[0]) - f.free_length()) ** 2
    return V


@pytest.mark.parametrize("name", ["double_wishbone", "macpherson_405", "five_link"])
def test_wheel_rate_is_the_derivative_of_the_wheel_force(corners, name):
    """The static vertical wheel force is dV/ds and the wheel rate d2V/ds2,
    with V the spring energy held by Drake's LinearSpringDamper, by central
    differences (h = 1 mm) over the travel.  The geometric term F dMR/ds is
    needed: without it the double wishbone's design rate is off by 3 %."""
    model = corners[name]
    h = 1e-3
    for s in (-0.06, 0.0, 0.06):
        res = RunKinematicSweep(model, np.array([s - h, s, s + h]))
        V = np.array([_spring_energy(model, q) for q in res.q])
        c = res.columns
        F_fd = (V[2] - V[0]) / (2 * h)
        K_fd = (V[2] - 2 * V[1] + V[0]) / h ** 2
        # truncation h^2/6 d3V/ds3 ~ 0.05 N for the double wishbone at -60 mm
        assert abs(c["wheel_load_N"][1] - F_fd) <= 1e-4 * abs(F_fd) + 0.1
        np.testing.assert_allclose(c["wheel_rate_N_per_mm"][1] * 1e3, K_fd, rtol=1e-3)
        if name == "double_wishbone" and s == 0.0:
            k = model.spec.force_elements[0].stiffness
            no_geo = k * c["spring_motion_ratio"][1] ** 2
            assert abs(no_geo - K_fd) > 0.02 * K_fd     # 3 % at design


def test_ride_rate_and_roll_stiffness_of_a_mirrored_pair(corners):
    """Ride rate = wheel and tyre in series (the tyre stiffness from the
    data); the roll stiffness of the mirrored pair is d2(V_L + V_R)/dphi2
    with the two wheels at +-s = +-(t/2) phi, both energies from Drake (the
    right wheel's by mirror symmetry V_R(s) = V_L(-s))."""
    model = corners["double_wishbone"]
    k_t = model.spec.extra["vehicle"].tyre_vertical_stiffness
    h = 1e-3
    res = RunKinematicSweep(model, np.array([-h, 0.0, h]))
    c = res.columns
    K_w = c["wheel_rate_N_per_mm"][1] * 1e3
    assert np.isclose(c["ride_rate_N_per_mm"][1] * 1e3, 1 / (1 / K_w + 1 / k_t), rtol=1e-12)
    V = np.array([_spring_energy(model, q) for q in res.q])
    W, a, _ = _carrier(model, res, 1)
    t = 2 * abs(km.contact_point(W, a, W[2] - model.spec.guided.wheels[0].loaded_radius)[1])
    dphi = 2 * h / t
    pair = V + V[::-1]                      # V_L(s) + V_L(-s)
    K_phi = (pair[2] - 2 * pair[1] + pair[0]) / dphi ** 2
    np.testing.assert_allclose(c["roll_stiffness_Nm_per_deg"][1] * 180 / np.pi, K_phi,
                               rtol=1e-3)


def test_axle_roll_centre_two_routes_and_symmetry():
    """Rigid axle (Alexandru 2S1C): the roll centre from the axle's twist
    (FVIC of omega_x) lies, at design, at the height of the triangular
    arm's ball joint N (its front-view velocity has no lateral part: the arm
    radius is horizontal and longitudinal) and on the centre line; each
    wheel's contact-point line (through C, perpendicular to C's front-view
    velocity as an axle point) passes through it; it is even in roll."""
    model = MakeSuspensionModel("axle_2s1c")
    spec = model.spec
    roll = np.radians(np.linspace(-6.676, 6.676, 7))
    res = RunKinematicSweep(model, roll, "roll")
    c = res.columns
    w = spec.guided.wheels
    z_g0 = np.mean([x.center[2] - x.loaded_radius for x in w])
    mid = 3
    np.testing.assert_allclose(c["roll_centre_height_mm"][mid],
                               (spec.point("arm_axle")[2] - z_g0) * 1e3, atol=1e-9)
    assert abs(c["roll_centre_y_mm"][mid]) < 1e-9
    np.testing.assert_allclose(c["roll_centre_height_mm"], c["roll_centre_height_mm"][::-1],
                               rtol=1e-9)
    np.testing.assert_allclose(c["roll_centre_y_mm"], -c["roll_centre_y_mm"][::-1], atol=1e-9)
    # contact-point lines by central differences of the axle poses at design
    h = 1e-6
    tri = RunKinematicSweep(model, np.array([-h, 0.0, h]), "roll")
    X = tri.body_poses[model.guided]
    rc = np.array([c["roll_centre_y_mm"][mid], c["roll_centre_height_mm"][mid]]) * 1e-3
    for wheel in w:
        p_B = X[1, :3, :3].T @ (wheel.center - X[1, :3, 3])
        W1 = X[1, :3, :3] @ p_B + X[1, :3, 3]
        C = km.contact_point(W1, X[1, :3, :3] @ wheel.spin_axis, W1[2] - wheel.loaded_radius)
        q_B = X[1, :3, :3].T @ (C - X[1, :3, 3])
        vC = ((X[2, :3, :3] - X[0, :3, :3]) @ q_B + X[2, :3, 3] - X[0, :3, 3]) / (2 * h)
        z_g = W1[2] - wheel.loaded_radius
        # the point of the line through C perpendicular to (v_y, v_z) at y = rc_y
        z_line = C[2] + (C[1] - rc[0]) * vC[1] / vC[2] - z_g
        np.testing.assert_allclose(z_line, rc[1], rtol=1e-6)

"""Alexandru's 2S1C rigid axle: mirror symmetry of the curves, parallel
travel, the roll <-> opposite-travel relation and the roll-steer coefficient.

ISO axes (x forward, y left, z up); the paper's X is rearward, so our dX_P
and phi_Z have the opposite sign of the paper's.  The geometry is symmetric
under the mirror y -> -y, which maps opposite travel s to -s and flips the
signs of rotations about x and z (phi_X, phi_Z) and of dY_P, while dX_P and
phi_Y (twist about y) are unchanged, and swaps the left and right wheels.
"""

import numpy as np
import pytest

SYM_TOL = 1e-9          # mm and deg
MIRROR = np.diag([1.0, -1.0, 1.0])


def test_geometry_is_mirror_symmetric(models):
    """Premise of the symmetry tests: every hardpoint's mirror image is a
    hardpoint (left <-> right names, centre points on y = 0)."""
    hp = models["axle_2s1c"].spec.hardpoints
    pts = np.array(list(hp.values()))
    for p in pts:
        assert np.min(np.linalg.norm(pts - MIRROR @ p, axis=1)) < 1e-15


def test_opposite_travel_mirror_symmetry(sweeps):
    c = sweeps("axle_2s1c", "opposite", step=1.0).columns
    s = c["travel_mm"]
    np.testing.assert_array_equal(s[::-1], -s)
    rev = lambda k: c[k][::-1]           # value at -s
    even = ["dX_P_mm", "phi_Y_deg", "roll_steer_coeff"]
    odd = ["dY_P_mm", "phi_Z_deg", "roll_deg"]
    for k in even:
        np.testing.assert_allclose(c[k], rev(k), rtol=0, atol=SYM_TOL, err_msg=k)
    for k in odd:
        np.testing.assert_allclose(c[k], -rev(k), rtol=0, atol=SYM_TOL, err_msg=k)
    for q in ("camber", "toe"):
        np.testing.assert_allclose(c[f"{q}_left_deg"], c[f"{q}_right_deg"][::-1],
                                   rtol=0, atol=SYM_TOL, err_msg=q)
    # the axle centre's height stays put by symmetry
    np.testing.assert_allclose(c["heave_mm"], 0.0, atol=SYM_TOL)
    # and the curves are not trivially zero
    for k in ("dX_P_mm", "dY_P_mm", "phi_Y_deg", "phi_Z_deg"):
        assert np.abs(c[k]).max() > 0.1, k


def test_parallel_travel_has_no_roll_lateral_or_steer(sweeps):
    c = sweeps("axle_2s1c", "parallel").columns
    for k in ("roll_deg", "dY_P_mm", "phi_Z_deg"):
        np.testing.assert_allclose(c[k], 0.0, atol=SYM_TOL, err_msg=k)
    for q in ("camber", "toe"):
        np.testing.assert_allclose(c[f"{q}_left_deg"], c[f"{q}_right_deg"],
                                   rtol=0, atol=SYM_TOL, err_msg=q)
    np.testing.assert_allclose(c["heave_mm"], c["travel_mm"], atol=1e-9)
    # the axle does move fore-aft and pitch in heave
    assert np.abs(c["dX_P_mm"]).max() > 1.0
    assert np.abs(c["phi_Y_deg"]).max() > 0.5


def _half_track_b(spec):
    W = spec.hardpoints["wheel_center_left"]
    P = spec.hardpoints["axle_center"]
    d = W - P
    assert np.allclose(d[[0, 2]], 0.0)          # wheel centres on the lateral line
    return d[1]


def test_roll_sweep_wheel_travel_relation(models, sweeps):
    """At constant heave, a wheel centre at (0, +-b, 0) in the axle frame
    (R = Rz Ry Rx) rises by +-b sin(phi_X) cos(phi_Y): exact."""
    spec = models["axle_2s1c"].spec
    b = _half_track_b(spec) * 1e3
    c = sweeps("axle_2s1c", "roll").columns
    phi_x, phi_y = np.radians(c["roll_deg"]), np.radians(c["phi_Y_deg"])
    np.testing.assert_allclose(c["heave_mm"], 0.0, atol=1e-9)
    np.testing.assert_allclose(c["left_travel_mm"], b * np.sin(phi_x) * np.cos(phi_y),
                               rtol=0, atol=1e-9)
    np.testing.assert_allclose(c["right_travel_mm"], -b * np.sin(phi_x) * np.cos(phi_y),
                               rtol=0, atol=1e-9)


def test_alexandru_roll_equals_80mm_opposite_travel(models, sweeps):
    """Alexandru, section 3: +-80 mm of opposite travel at constant Z_P is
    phi_4X = +-6.676 deg.  b = 688.1 mm was chosen as 80/sin(6.676 deg)
    (rounded to 0.1 mm), so the only differences are the twist phi_Y,
    through cos(phi_Y), and that rounding:
      |travel(6.676 deg) - 80| <= b sin(6.676)(1 - cos phi_Y) + |b sin(6.676) - 80|."""
    spec = models["axle_2s1c"].spec
    b = _half_track_b(spec) * 1e3
    roll = sweeps("axle_2s1c", "roll").columns
    opp = sweeps("axle_2s1c", "opposite").columns
    phi = np.radians(6.676)
    i = int(np.argmax(roll["roll_deg"]))
    assert roll["roll_deg"][i] == pytest.approx(6.676, abs=1e-12)
    cos_y = np.cos(np.radians(roll["phi_Y_deg"][i]))
    bound = b * np.sin(phi) * (1 - cos_y) + abs(b * np.sin(phi) - 80.0) + 1e-9
    assert abs(roll["left_travel_mm"][i] - 80.0) <= bound
    assert bound < 0.05                              # twist effect: ~0.046 mm
    # opposite mode at +80 mm: the roll follows from the same rigid-body relation
    j = int(np.argmax(opp["travel_mm"]))
    cos_y = np.cos(np.radians(opp["phi_Y_deg"][j]))
    assert opp["roll_deg"][j] == pytest.approx(np.degrees(np.arcsin(80.0 / (b * cos_y))),
                                               abs=1e-9)
    assert abs(opp["roll_deg"][j] - 6.676) < 0.005
    # both sweeps trace the same path (heave 0): same phi_Y at the same roll
    # (linear interpolation on a 0.042 deg roll grid: error <= h^2/8 |phi_Y''|
    # = 0.042^2/8 * 0.082 = 2e-5 deg)
    fine = sweeps("axle_2s1c", "roll", step=0.5).columns
    k = int(np.argmin(np.abs(opp["travel_mm"] - 60.0)))
    ph = np.interp(opp["roll_deg"][k], fine["roll_deg"], fine["phi_Y_deg"])
    assert ph == pytest.approx(opp["phi_Y_deg"][k], abs=1e-4)


@pytest.mark.parametrize("mode", ["roll", "opposite"])
def test_roll_steer_coefficient_is_dphiZ_dphiX(sweeps, mode):
    """roll_steer_coeff (from the solver's tangent) against np.gradient of
    phi_Z over phi_X on the sweep; central-difference error h^2/6 f'''."""
    c = sweeps("axle_2s1c", mode, step=0.5).columns
    x, y = c["roll_deg"], c["phi_Z_deg"]
    g = c["roll_steer_coeff"]
    num = np.gradient(y, x, edge_order=2)
    ok = np.abs(x) > 1e-6            # the coefficient is 0/0 -> defined by limit at design
    h = np.max(np.diff(x))
    f3 = np.gradient(np.gradient(g, x), x)
    bound = 2 * h * h / 6 * np.abs(f3[1:-1]).max() + 1e-10
    err = np.abs(num - g)[1:-1][ok[1:-1]]
    assert err.max() <= bound
    # parallel equal-length bars: no first-order roll steer at design, the
    # coefficient grows to about -0.11 deg/deg at +-6.676 deg (even in roll)
    assert np.all(g <= 1e-12)
    assert abs(g[len(g) // 2]) < 1e-9
    assert g[0] < -0.05 and g[-1] < -0.05


def test_heave_sweep_equals_parallel_wheel_travel(models):
    """At zero roll both wheel centres sit at the axle-centre height
    (they lie on the axle's lateral line), so prescribing the axle-centre
    heave and prescribing equal wheel travel are two routes to the same
    poses."""
    import numpy as np
    from drake_susp import RunKinematicSweep
    model = models["axle_2s1c"]
    s = np.linspace(-0.08, 0.08, 17)
    heave = RunKinematicSweep(model, s, "heave", poses=False).columns
    par = RunKinematicSweep(model, s, "parallel", poses=False).columns
    for k in ("dX_P_mm", "dY_P_mm", "phi_Y_deg", "phi_Z_deg", "heave_mm", "left_travel_mm",
              "right_travel_mm"):
        np.testing.assert_allclose(heave[k], par[k], atol=1e-9, err_msg=k)
    np.testing.assert_allclose(heave["roll_deg"], 0.0, atol=1e-12)


def test_roll_at_a_heaved_ride_height(models):
    """Prescribed (heave, roll): the axle centre stays at the prescribed
    height at every roll, the curves keep the mirror symmetry, and at zero
    roll the pose is the one equal wheel travel H reaches (a different set of
    drivers: two routes)."""
    import numpy as np
    from drake_susp import RunKinematicSweep
    model = models["axle_2s1c"]
    H = 0.04
    phi = np.radians(np.linspace(-6, 6, 13))
    c = RunKinematicSweep(model, phi, "roll", heave=H, poses=False).columns
    np.testing.assert_allclose(c["heave_mm"], 40.0, atol=1e-9)
    np.testing.assert_allclose(c["phi_Z_deg"], -c["phi_Z_deg"][::-1], atol=1e-9)
    np.testing.assert_allclose(c["dY_P_mm"], -c["dY_P_mm"][::-1], atol=1e-9)
    np.testing.assert_allclose(c["phi_Y_deg"], c["phi_Y_deg"][::-1], atol=1e-9)
    h = RunKinematicSweep(model, np.array([H]), "parallel", poses=False).columns
    for k in ("dX_P_mm", "phi_Y_deg", "left_travel_mm"):
        assert abs(c[k][6] - h[k][0]) < 1e-9, k
    # the heaved curves differ from the design-height ones
    c0 = RunKinematicSweep(model, phi, "roll", poses=False).columns
    assert np.max(np.abs(c["phi_Z_deg"] - c0["phi_Z_deg"])) > 0.05

"""Loop closure and mobility of the four shipped models.

The solver reports its own residual; here the closure is re-checked from the
plant alone (fresh context, body poses of the returned q): every SS rod keeps
its design length, every RS apex keeps its radius about and its position
along its hinge axis, the SC top mount stays on the carrier's strut line.
Mobility is counted from the rank of a finite-difference constraint Jacobian
built here, independently of drake_susp.kinematics.closure / CountMobility.
"""

import numpy as np

from drake_susp.kinematics.position import AssembleDesign
import pytest

from drake_susp.core.errors import AssemblyError
from drake_susp.suspension.model import MakeSuspensionModel
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.kinematics.assembly import AssembleModel, MakeClosure

DECLARED = {"macpherson_405": 1, "five_link": 1, "five_link_lamat_variant": 1,
            "axle_2s1c": 2}
SWEEPS = [("macpherson_405", "parallel"), ("five_link", "parallel"),
          ("five_link_lamat_variant", "parallel"), ("axle_2s1c", "opposite"),
          ("axle_2s1c", "parallel"), ("axle_2s1c", "roll")]
CLOSURE_TOL_M = 1e-9


@pytest.mark.parametrize("name,mode", SWEEPS)
def test_sweep_converges_everywhere(sweeps, models, geo, name, mode):
    res = sweeps(name, mode)
    values = sweeps.values(mode, 2.0)
    assert res.q.shape[0] == len(values)
    assert np.all(np.isfinite(res.columns["residual_m"]))
    assert res.columns["residual_m"].max() <= CLOSURE_TOL_M
    assert res.max_residual_m <= CLOSURE_TOL_M
    # the independent residuals agree (same constraints, own evaluation)
    model = models[name]
    ctx = model.plant.CreateDefaultContext()
    worst = max(np.abs(geo.ball_residuals(model, ctx, q)).max() for q in res.q)
    assert worst <= CLOSURE_TOL_M
    # the prescribed input is really met, measured from the plant poses
    q0, _ = AssembleModel(model)
    spec = model.spec
    if mode == "roll":
        R = np.array([geo.body_pose(model, ctx, q, model.guided)[:3, :3] for q in res.q])
        np.testing.assert_allclose(np.arctan2(R[:, 2, 1], R[:, 2, 2]), values, atol=1e-12)
        z = np.array([geo.body_pose(model, ctx, q, model.guided)[2, 3] for q in res.q])
        np.testing.assert_allclose(z, geo.body_pose(model, ctx, q0, model.guided)[2, 3],
                                   atol=1e-12)
    else:
        gains = {"parallel": {1.0: 1.0, -1.0: 1.0},
                 "opposite": {1.0: 1.0, -1.0: -1.0}}[mode]
        for w in spec.guided.wheels:
            z0 = geo.carrier_point(model, ctx, q0, w.center_point)[2]
            z = np.array([geo.carrier_point(model, ctx, q, w.center_point)[2] for q in res.q])
            np.testing.assert_allclose(z - z0, gains[w.sigma] * values, atol=1e-12)


def _closure_errors(model, ctx, q, geo):
    """Largest deviation [m] of each link's invariant from its design value,
    recomputed from the body poses at q."""
    hp = model.spec.hardpoints
    errs = {}
    for link in model.spec.links:
        if link.type == "SS":
            L0 = np.linalg.norm(hp[link.guided[0]] - hp[link.chassis[0]])
            P = geo.chassis_point(model, ctx, q, link, link.chassis[0])
            G = geo.carrier_point(model, ctx, q, link.guided[0])
            errs[link.name] = abs(np.linalg.norm(G - P) - L0)
        elif link.type == "RS":
            E, D = hp[link.chassis[0]], hp[link.chassis[1]]
            u = (D - E) / np.linalg.norm(D - E)
            A_design = hp[link.guided[0]]
            A = geo.carrier_point(model, ctx, q, link.guided[0])
            radius = lambda p: np.linalg.norm((p - E) - u * ((p - E) @ u))
            axial = lambda p: (p - E) @ u
            errs[link.name] = max(abs(radius(A) - radius(A_design)),
                                  abs(axial(A) - axial(A_design)))
        else:  # SC: the top mount lies on the carrier's strut line
            C0 = hp[link.chassis[0]]
            C1 = geo.carrier_point(model, ctx, q, link.guided[0])
            j1 = geo.carrier_point(model, ctx, q, link.guided[1])
            e = (j1 - C1) / np.linalg.norm(j1 - C1)
            errs[link.name] = np.linalg.norm((C0 - C1) - e * ((C0 - C1) @ e))
    return errs


@pytest.mark.parametrize("name,mode", SWEEPS)
def test_link_invariants_recomputed_from_plant(sweeps, models, geo, name, mode):
    """Rod lengths, arm radius/axial offset and the strut line, from the
    body poses only; design values from the hardpoints."""
    model = models[name]
    res = sweeps(name, mode)
    ctx = model.plant.CreateDefaultContext()
    worst = {}
    for q in res.q:
        for link, err in _closure_errors(model, ctx, q, geo).items():
            worst[link] = max(worst.get(link, 0.0), err)
    assert set(worst) == {l.name for l in model.spec.links}
    for link, err in worst.items():
        assert err <= CLOSURE_TOL_M, f"{name} {mode}: link {link} drifts by {err:.3g} m"
    # the steering rack stays locked at its design position
    if model.spec.steerable:
        i = model.plant.GetJointByName("steering_rack_slider").position_start()
        assert np.abs(res.q[:, i]).max() <= 1e-12


def test_sweep_is_not_trivially_static(sweeps, models, geo):
    """Guard for the invariant test: the links really move (a frozen pose
    would satisfy every invariant)."""
    model = models["macpherson_405"]
    res = sweeps("macpherson_405")
    ctx = model.plant.CreateDefaultContext()
    A = np.array([geo.carrier_point(model, ctx, q, "lca_upright") for q in res.q])
    assert np.ptp(A[:, 2]) > 0.1          # the ball joint travels > 100 mm


@pytest.mark.parametrize("name", list(DECLARED))
def test_mobility_from_constraint_jacobian_rank(models, sweeps, geo, name):
    """n_q - rank(J_c) - (locked rack) equals the declared mobility at the
    design pose and at the ends of the sweep; the package's own count too."""
    model = models[name]
    q0, report = AssembleModel(model)
    mode = "opposite" if name == "axle_2s1c" else "parallel"
    res = sweeps(name, mode)
    for q in (q0, res.q[0], res.q[-1]):
        J = geo.constraint_jacobian(model, q)
        mobility, s = geo.count_mobility(J)
        assert mobility == DECLARED[name] == model.spec.mobility
        assert s.min() > 1e-3            # clear rank: no near-singular direction
    assert report.mobility == DECLARED[name]


@pytest.mark.parametrize("kind,expected", [("no_tierod", 2), ("six_rods", 0)])
def test_counted_mobility_of_wrong_topologies(variant_yaml, geo, kind, expected):
    """MacPherson without its tie rod has 2 DOF (free steer); five_link with
    a sixth rod is a structure (0 DOF).  Both the independent count and the
    package's AssembleDesign must see it."""
    model = MakeSuspensionModel(str(variant_yaml(kind)))
    # AssembleModel(model) refuses the mismatch (tested below); count directly.
    q0, report = AssembleDesign(MakeClosure(model, []), model.q_design, model.n_locked)
    mobility, _ = geo.count_mobility(geo.constraint_jacobian(model, q0))
    assert mobility == expected
    assert report.mobility == expected
    assert model.spec.mobility == 1          # the file still declares 1


@pytest.mark.parametrize("kind", ["no_tierod", "six_rods"])
def test_sweep_refuses_mobility_mismatch(variant_yaml, kind):
    """A sweep of a model whose counted mobility differs from the declared
    one must refuse with a clear error that says so (an AssemblyError or
    ValueError mentioning the mobility), not crash inside LAPACK."""
    model = MakeSuspensionModel(str(variant_yaml(kind)))
    with pytest.raises((AssemblyError, ValueError)) as info:
        RunKinematicSweep(model, np.array([-0.01, 0.0, 0.01]))
    msg = str(info.value).lower()
    assert "mobility" in msg or "dof" in msg or "degrees of freedom" in msg

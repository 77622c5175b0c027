"""Bushing forces of the static load cases against the compliance analysis
(kinematics.compliance, Newton on the compliant plant) with stiff bushings:
the same load on the same rig, the compliance answer converging to the
rigid one as 1/k."""

import numpy as np
import pytest
import yaml

from drake_susp.kinematics.compliance import RunCompliance
from drake_susp.loads.cases import G0, ComputeLoadCases
from drake_susp.suspension.loader import resolve_model_path
from drake_susp.suspension.model import MakeSuspensionModel

MODELS = ("macpherson_405", "five_link", "double_wishbone")
LOAD = 1000.0                                   # N
#: compliance case -> force on the tyre at the contact patch (ISO)
CASES = {"lateral": (0.0, LOAD, 0.0), "braking": (-LOAD, 0.0, 0.0)}


def _stiff_variant(tmp_path, name, k, extra=()):
    """The shipped bushings (plus ``extra`` ones) scaled so the softest
    translational stiffness is ``k``, with no stiffness in the rigid joint's
    free directions (an RS arm's hinge spin, an SS rod's bending at its
    universal joint, every rotation at a ball)."""
    raw = yaml.safe_load(resolve_model_path(name).read_text())
    raw["bushings"] += list(extra)
    types = {l["name"]: l["type"] for l in raw["links"]}
    scale = k / min(min(b["translational_stiffness"]) for b in raw["bushings"])
    for b in raw["bushings"]:
        b["translational_stiffness"] = [scale * v for v in b["translational_stiffness"]]
        kr = [scale * v for v in b["rotational_stiffness"]]
        at_ball = any(l["name"] == b["link"] and b["point"] == l["guided"]
                      for l in raw["links"])
        free = (0, 1, 2) if at_ball else (0,) if types[b["link"]] == "RS" else (0, 1)
        b["rotational_stiffness"] = [0.0 if i in free else v for i, v in enumerate(kr)]
    path = tmp_path / f"{name}_{k:g}_{len(extra)}.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    model = MakeSuspensionModel(path)
    model.plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])
    return model


def _rig(model):
    """The compliance rig's support: the wheel-centre height held (a vertical
    line at W), the springs unloaded."""
    spec = model.spec
    W = spec.point(spec.guided.wheels[0].center_point)
    lc = dict(spec.extra["load_cases"])
    lc["support"] = [{"name": "rig", "chassis": W + [0.0, 0.0, 0.3], "guided": W}]
    spec.extra["load_cases"] = lc
    return lc["corner_mass_kg"] * G0


def _deviation(model, weight):
    """Largest difference [N, N*m] between the load-case bushing wrenches and
    the compliance analysis' (preload off, gravity off, rack locked, travel
    held), over both cases and every bushing; and the force scale."""
    res = ComputeLoadCases(model, {c: np.array(F) / weight for c, F in CASES.items()})
    dF, dM, scale = 0.0, 0.0, 0.0
    for n, case in enumerate(CASES):
        comp = RunCompliance(model, case, [LOAD], preload=False).bushings[0]
        assert set(comp) == set(res.bushings)
        for name, b in res.bushings.items():
            # compliance reports k * deflection: the force on the other body
            dF = max(dF, np.abs(b["F_B_N"][n] + comp[name]["force_N"]).max())
            dM = max(dM, np.abs(b["M_B_Nm"][n] + comp[name]["moment_Nm"]).max())
            scale = max(scale, np.abs(b["F_B_N"][n]).max())
    return dF, dM, scale


@pytest.mark.parametrize("name", MODELS)
def test_bushing_forces_are_the_compliance_rigid_limit(tmp_path, name):
    """Softest bushing 1e9 N/m: forces within 2e-5 of the largest bushing
    force, moments within 2e-5 N*m per N of it (measured: 6e-7, 6e-6, 8e-6
    on the MacPherson, five-link, double wishbone).  From 1e8 to 1e9 the
    difference shrinks about tenfold (1/k), unless it already sits at the
    compliance solver's round-off floor (the MacPherson: 1e-4 N at 1e7)."""
    dev = {}
    for k in (1e8, 1e9):
        model = _stiff_variant(tmp_path, name, k)
        dev[k] = _deviation(model, _rig(model))
    dF8, dF9, (_, dM9, scale) = dev[1e8][0], dev[1e9][0], dev[1e9]
    assert scale > 0.1 * LOAD
    assert dF9 < 2e-5 * scale and dM9 < 2e-5 * scale, (dF9, dM9, scale)
    assert dF9 < 0.2 * dF8 or dF9 < 1e-6 * scale, (dF8, dF9)


def test_a_guided_end_bushing_carries_its_ball_force(tmp_path):
    """A bushing at the tie rod's upright end (it replaces the ball joint
    in the compliance plant) carries the ball's force, none of its moment."""
    tie = {"name": "tierod_outer_bushing", "link": "tierod", "point": "tierod_upright",
           "frame": "link", "translational_stiffness": [3e6, 3e6, 6e6],
           "rotational_stiffness": [0.0, 0.0, 0.0]}
    model = _stiff_variant(tmp_path, "double_wishbone", 1e9, [tie])
    dF, dM, scale = _deviation(model, _rig(model))
    assert dF < 2e-5 * scale and dM < 2e-5 * scale, (dF, dM, scale)


@pytest.mark.parametrize("name", MODELS)
def test_bushing_wrenches_sum_to_the_joint_reaction(name):
    """Shipped data, standard cases: the bushings of a joint together carry
    its reaction (about the joint point, world)."""
    model = MakeSuspensionModel(name)
    res = ComputeLoadCases(model)
    joints = {}
    for b in res.bushings.values():
        W = np.concatenate([b["F_W_N"], b["M_W_Nm"]], axis=1)
        r = res.loads.reactions[b["joint"]]
        W[:, 3:] += np.cross(b["point_m"] - r.p_W, b["F_W_N"])
        joints[b["joint"]] = joints.get(b["joint"], 0.0) + W
    assert joints
    for joint, W in joints.items():
        r = res.loads.reactions[joint]
        sign = -1.0 if r.kind == "ball" else 1.0
        total = sign * np.concatenate([r.F_W, r.M_W], axis=1)
        assert np.allclose(W, total, atol=1e-9 * np.abs(total).max()), joint

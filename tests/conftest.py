"""Shared fixtures for the kinematics, axle, motion, bad-input and CLI tests.

Models and sweeps are built once per session (each sweep takes tens of
milliseconds).  Sweep values are integer multiples of the step, so that
``values[::-1] == -values`` holds bit for bit (the symmetry tests rely on it)
and travel 0 is an ordinary, separately solved row.

Helpers that recompute geometry *independently of the solver* (poses from a
fresh plant context, loop-closure residuals from CalcPointsPositions) are
exposed through the ``geo`` fixture.
"""

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from drake_susp.suspension.loader import resolve_model_path
from drake_susp.suspension.model import MakeSuspensionModel
from drake_susp.kinematics.sweep import RunKinematicSweep

MODELS = ("macpherson_405", "five_link", "five_link_lamat_variant", "axle_2s1c")
DECLARED_MOBILITY = {"macpherson_405": 1, "five_link": 1, "five_link_lamat_variant": 1,
                     "axle_2s1c": 2}
#: Alexandru, section 3: +-80 mm of opposite wheel travel at constant Z_P
#: is phi_4X in [-6.676, 6.676] deg.
ALEXANDRU_ROLL_DEG = 6.676
TRAVEL_MM = 80.0


@pytest.fixture(scope="session")
def models():
    return {name: MakeSuspensionModel(name) for name in MODELS}


class _SweepCache:
    """sweeps(name, mode='parallel', step=2.0): a cached KinematicSweepResult
    over +-80 mm in ``step`` mm (mode 'roll': +-6.676 deg in ``step``-th
    fractions, i.e. 2*round(80/step)+1 points)."""

    def __init__(self, models):
        self.models = models
        self.cache = {}

    def values(self, mode, step):
        k = int(round(TRAVEL_MM / step))
        n = np.arange(-k, k + 1, dtype=float)
        if mode == "roll":
            return np.radians(ALEXANDRU_ROLL_DEG) * n / k
        return n * step * 1e-3

    def __call__(self, name, mode="parallel", step=2.0):
        key = (name, mode, step)
        if key not in self.cache:
            self.cache[key] = RunKinematicSweep(self.models[name], self.values(mode, step), mode)
        return self.cache[key]


@pytest.fixture(scope="session")
def sweeps(models):
    return _SweepCache(models)


# --------------------------------------------------------------------------
# independent geometry from the plant
# --------------------------------------------------------------------------
def _body_pose(model, ctx, q, body):
    plant = model.plant
    plant.SetPositions(ctx, q)
    return plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(body)).GetAsMatrix4()


def _carrier_point(model, ctx, q, name):
    """World position [m] of the guided-body point ``name`` at q."""
    X = _body_pose(model, ctx, q, model.guided)
    return X[:3, :3] @ model.carrier_points[name] + X[:3, 3]


def _chassis_point(model, ctx, q, link, name):
    """World position [m] of the chassis end ``name`` of ``link``: the
    hardpoint itself, or carried by the steering rack for a steer rod (the
    rack body is world-aligned at its zero position)."""
    p = model.spec.hardpoints[name]
    if link.steer:
        X = _body_pose(model, ctx, q, "steering_rack")
        return X[:3, :3] @ p + X[:3, 3]
    return p


def _ball_residuals(model, ctx, q):
    """Loop-closure residuals of every ball constraint, computed here from
    CalcPointsPositions (not through drake_susp.kinematics.closure)."""
    plant = model.plant
    plant.SetPositions(ctx, q)
    W = plant.world_frame()
    out = []
    for b in model.balls:
        pa = plant.CalcPointsPositions(ctx, plant.GetBodyByName(b.body_A).body_frame(),
                                       np.asarray(b.p_AP, float).reshape(3, 1), W)
        pb = plant.CalcPointsPositions(ctx, plant.GetBodyByName(b.body_B).body_frame(),
                                       np.asarray(b.p_BQ, float).reshape(3, 1), W)
        out.append((pa - pb).ravel())
    return np.concatenate(out)


def _constraint_jacobian(model, q, h=1e-6):
    """Central-difference Jacobian of the ball residuals w.r.t. q, with the
    steering-rack column removed (the rack is a locked input).  All joints
    of these models have nq == nv (no quaternions)."""
    plant = model.plant
    assert plant.num_positions() == plant.num_velocities()
    ctx = plant.CreateDefaultContext()
    nq = plant.num_positions()
    J = np.column_stack([(_ball_residuals(model, ctx, q + h * e)
                          - _ball_residuals(model, ctx, q - h * e)) / (2 * h)
                         for e in np.eye(nq)])
    cols = list(range(nq))
    if model.spec.steerable:
        cols.remove(plant.GetJointByName("steering_rack_slider").position_start())
    return J[:, cols]


def _count_mobility(J, rtol=1e-7):
    """Null-space dimension of J (columns minus numerical rank)."""
    s = np.linalg.svd(J, compute_uv=False)
    rank = int(np.sum(s > rtol * s[0]))
    return J.shape[1] - rank, s / s[0]


def _vee(S):
    return 0.5 * np.array([S[..., 2, 1] - S[..., 1, 2], S[..., 0, 2] - S[..., 2, 0],
                           S[..., 1, 0] - S[..., 0, 1]]).T


def _contact_point(W, a, r):
    """Conventions: C = W + t d, d = -(z - (z.a)a)/|.|, on the ground
    z_g = W_z - r (the rig's wheel pad follows the wheel)."""
    z = np.array([0.0, 0.0, 1.0])
    p = z - (a @ z) * a
    d = -p / np.linalg.norm(p)
    t = -r / d[2]
    return W + t * d


@pytest.fixture(scope="session")
def geo():
    return SimpleNamespace(body_pose=_body_pose, carrier_point=_carrier_point,
                           chassis_point=_chassis_point, ball_residuals=_ball_residuals,
                           constraint_jacobian=_constraint_jacobian,
                           count_mobility=_count_mobility, vee=_vee,
                           contact_point=_contact_point)


# --------------------------------------------------------------------------
# YAML variants for the negative tests
# --------------------------------------------------------------------------
def _shipped_raw(name):
    return yaml.safe_load(resolve_model_path(name).read_text())


def _write_yaml(directory, stem, raw):
    path = Path(directory) / f"{stem}.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def _mac_without_tierod():
    raw = _shipped_raw("macpherson_405")
    raw["links"] = [l for l in raw["links"] if l["name"] != "tierod"]
    return raw


def _five_link_with_sixth_rod():
    raw = _shipped_raw("five_link")
    raw["hardpoints"]["extra_chassis"] = [0.2, 0.5, 0.0]
    raw["links"].append({"name": "extra_rod", "type": "SS", "chassis": "extra_chassis",
                         "guided": "wheel_center", "mass": 1.0,
                         "inertia": {"frame": "rod", "moments": [0.01, 0.01, 0.0001]}})
    return raw


def _mac_strut_off_axis(offset_mm=(0.0, 300.0, 0.0)):
    """The strut top mount C0 moved 300 mm off the C1-j1 strut axis: the
    SC link cannot hold C0 on the carrier's strut line at the design pose."""
    raw = _shipped_raw("macpherson_405")
    c0 = raw["hardpoints"]["strut_chassis"]
    raw["hardpoints"]["strut_chassis"] = [float(a + b) for a, b in zip(c0, offset_mm)]
    return raw


#: name -> (mutation of the macpherson_405 raw mapping, expected field text)
def _bad_cases():
    def unknown_top(r):
        r["colour"] = "red"
        return "colour"

    def unknown_nested(r):
        r["links"][1]["lenght"] = 0.3
        return "links[1].lenght"

    def missing_point(r):
        r["links"][1]["guided"] = "tierod_uprigt"
        return "links[1] 'tierod'.guided"

    def deleted_point(r):
        del r["hardpoints"]["tierod_upright"]
        return "tierod_upright"

    def inch(r):
        r["units"] = {"length": "inch"}
        return "units.length"

    def zero_length(r):
        r["hardpoints"]["tierod_chassis"] = list(r["hardpoints"]["tierod_upright"])
        return "links[1] 'tierod'"

    def negative_mass(r):
        r["links"][0]["mass"] = -3.2
        return "links[0] 'lower_control_arm'.mass"

    def negative_carrier_mass(r):
        r["guided_body"]["mass_elements"][0]["mass"] = -18.0
        return "guided_body.mass_elements[0].mass"

    def bad_axes(r):
        r["axes"] = {"x": "forward", "y": "forward", "z": "up"}
        return "axes"

    def missing_units(r):
        del r["units"]
        return "units"

    return {f.__name__: f for f in (unknown_top, unknown_nested, missing_point, deleted_point,
                                     inch, zero_length, negative_mass, negative_carrier_mass,
                                     bad_axes, missing_units)}


BAD_CASES = tuple(_bad_cases())
RAW_BAD_DOCUMENTS = {
    "malformed_yaml": ("name: x\nhardpoints: [1, 2\n", "malformed YAML"),
    "list_document": ("- 1\n- 2\n", "document"),
    "empty_document": ("", "document"),
}


@pytest.fixture
def bad_yaml(tmp_path):
    """bad_yaml(case) -> (path, expected field text), written in its own
    empty directory under tmp_path."""

    def make(case):
        d = tmp_path / case
        d.mkdir()
        if case in RAW_BAD_DOCUMENTS:
            text, field = RAW_BAD_DOCUMENTS[case]
            path = d / f"{case}.yaml"
            path.write_text(text)
            return path, field
        raw = _shipped_raw("macpherson_405")
        field = _bad_cases()[case](raw)
        return _write_yaml(d, case, raw), field

    return make


@pytest.fixture
def variant_yaml(tmp_path):
    """variant_yaml(kind) -> path of a structurally wrong but loadable model:
    'no_tierod' (MacPherson, mobility 2), 'six_rods' (five_link plus a rod,
    mobility 0), 'strut_off_axis' (inconsistent strut top mount)."""
    makers = {"no_tierod": _mac_without_tierod, "six_rods": _five_link_with_sixth_rod,
              "strut_off_axis": _mac_strut_off_axis}

    def make(kind):
        d = tmp_path / kind
        d.mkdir()
        return _write_yaml(d, kind, makers[kind]())

    return make


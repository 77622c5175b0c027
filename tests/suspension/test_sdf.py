"""The shipped SDFormat files are the builder's plants: same structure, same
joint frames, same kinematics over +-80 mm of travel, and not stale.

Tolerances.  Both routes solve every pose by Newton to 1e-12 m (they reach
~1e-15 m); the SDF stores poses and points with 17 significant digits, so
the parsed plant equals the built one to rounding (~1e-16).  Observed
differences over the sweeps: lengths <= 2e-12 mm, angles <= 4e-13 deg,
rates and ratios <= 1e-15; instant centres, which are ratios that run off
to 1e5 mm when the arms are near parallel, differ by <= 2e-13 relative.
Hence |a - b| <= 1e-9 (column units: mm, deg, deg/mm, -) + 1e-10 |a|: three
orders of magnitude above the noise, and six below a 0.1 mm drift of one
ball-joint point (the negative test).
"""

import re

import numpy as np
import pytest
from pydrake.multibody.tree import JointIndex, MultibodyForces

from drake_susp.suspension.loader import load_suspension, shipped_models
from drake_susp.suspension.model import MakeSuspensionModel
from drake_susp.suspension.sdf_export import MakeSdfString, main, shipped_sdf_path
from drake_susp.suspension.sdf_model import LoadSdfSuspensionModel
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.suspension.topology import MakeTopology

TRAVEL = np.linspace(-0.08, 0.08, 41)          # [m]
ATOL = 1e-9                                    # column units (mm, deg, deg/mm, -)
RTOL = 1e-10
MODELS = shipped_models()
CASES = [(name, mode) for name in MODELS
         for mode in (("opposite", "parallel") if name.startswith("axle") else ("parallel",))]


def _disagreements(ra, rb):
    """Shared columns where the two sweeps differ beyond ATOL + RTOL |a|:
    list of (column, max |a - b|)."""
    bad = []
    for key in sorted(set(ra.columns) & set(rb.columns)):
        if key == "roll_steer_coeff" and ra.mode == "parallel":
            continue      # yaw rate / roll rate with zero roll rate: 0/0, undefined
        a, b = ra.columns[key], rb.columns[key]
        if np.any(np.isnan(a) != np.isnan(b)):
            bad.append((key, np.inf))
            continue
        ok = ~np.isnan(a)
        diff = np.abs(a[ok] - b[ok])
        if np.any(diff > ATOL + RTOL * np.abs(a[ok])):
            bad.append((key, float(diff.max())))
    return bad


@pytest.fixture(scope="module")
def routes():
    return {name: (MakeSuspensionModel(name), LoadSdfSuspensionModel(name)) for name in MODELS}


@pytest.mark.parametrize("name", MODELS)
def test_sdf_is_not_stale(name):
    spec = load_suspension(name)
    assert shipped_sdf_path(name).read_text() == MakeSdfString(MakeTopology(spec), spec), \
        "stale SDF: run `python -m drake_susp.suspension.sdf_export`"


def test_check_entry_point(tmp_path):
    assert main(["--check"]) == 0
    assert main(["--check", "--out", str(tmp_path)]) == 1         # missing = stale
    assert main(["--out", str(tmp_path)]) == 0
    assert main(["--check", "--out", str(tmp_path)]) == 0
    (tmp_path / "axle_2s1c.sdf").write_text("edited")
    assert main(["--check", "--out", str(tmp_path)]) == 1


@pytest.mark.parametrize("name", MODELS)
def test_same_plant_structure(routes, name):
    built, parsed = routes[name]
    pb, ps = built.plant, parsed.plant
    assert ps.num_bodies() == pb.num_bodies()
    assert ps.num_joints() == pb.num_joints()
    assert ps.num_constraints() == pb.num_constraints() == len(parsed.balls)
    assert ps.num_force_elements() == pb.num_force_elements()
    assert ps.num_velocities() == pb.num_velocities()
    assert ps.num_actuators() == 0
    assert parsed.route == "sdf"
    assert [s.name for s in parsed.springs] == [s.name for s in built.springs]
    assert [b.name for b in parsed.balls] == [b.name for b in built.balls]


@pytest.mark.parametrize("name", MODELS)
def test_joint_frames_and_axes_match(routes, name):
    """At q = 0 every parsed body sits at its X_WB0; at random joint angles
    and velocities (universal: about F.x then M.y) both plants place every
    body alike and apply the same generalized forces (gravity, springs,
    dampers, top-mount bushing)."""
    built, parsed = routes[name]
    pb, ps = built.plant, parsed.plant
    topology = MakeTopology(built.spec)
    cb, cs = pb.CreateDefaultContext(), ps.CreateDefaultContext()
    for b in topology.bodies:
        X = ps.GetBodyByName(b.name).EvalPoseInWorld(cs).GetAsMatrix4()
        np.testing.assert_allclose(X, b.X_WB0, rtol=0, atol=1e-15)
    rng = np.random.default_rng(7)
    qb = 0.3 * rng.standard_normal(pb.num_positions())
    vb = rng.standard_normal(pb.num_velocities())
    pb.SetPositions(cb, qb)
    pb.SetVelocities(cb, vb)
    qs, vs = ps.GetPositions(cs), ps.GetVelocities(cs)
    pairs, free = [], []
    for index in range(pb.num_joints()):
        jb = pb.get_joint(JointIndex(index))
        if jb.num_velocities() == 0:
            continue
        js = _joint_to(ps, jb.child_body().name()) if jb.type_name() == "rpy_floating" \
            else ps.GetJointByName(jb.name())
        pairs.append((jb, js))
        vs[_vslice(js)] = vb[_vslice(jb)]       # rpy and quaternion: v = [w_FM, v_FM]
        if jb.type_name() == "rpy_floating":
            free.append(jb.child_body())
        else:
            qs[js.position_start():js.position_start() + js.num_positions()] = \
                qb[jb.position_start():jb.position_start() + jb.num_positions()]
    ps.SetPositions(cs, qs)
    ps.SetVelocities(cs, vs)
    for body in free:
        ps.SetFreeBodyPose(cs, ps.GetBodyByName(body.name()), body.EvalPoseInWorld(cb))
    for b in topology.bodies:
        Xb = pb.GetBodyByName(b.name).EvalPoseInWorld(cb).GetAsMatrix4()
        Xs = ps.GetBodyByName(b.name).EvalPoseInWorld(cs).GetAsMatrix4()
        np.testing.assert_allclose(Xs, Xb, rtol=0, atol=1e-14, err_msg=b.name)
    fb, fs = _generalized_forces(pb, cb), _generalized_forces(ps, cs)
    for jb, js in pairs:
        np.testing.assert_allclose(fs[_vslice(js)], fb[_vslice(jb)], rtol=1e-12, atol=1e-9,
                                   err_msg=jb.name())


def _joint_to(plant, child):
    return next(j for j in map(plant.get_joint, map(JointIndex, range(plant.num_joints())))
                if j.child_body().name() == child)


def _vslice(joint):
    return slice(joint.velocity_start(), joint.velocity_start() + joint.num_velocities())


def _generalized_forces(plant, context):
    """Generalized forces [N or N*m] of gravity, springs, dampers and the
    top-mount bushing, mapped onto the velocities."""
    forces = MultibodyForces(plant)
    plant.CalcForceElementsContribution(context, forces)
    return plant.CalcGeneralizedForces(context, forces)


@pytest.mark.parametrize("name,mode", CASES)
def test_sweeps_agree(routes, name, mode):
    built, parsed = routes[name]
    # the same solver on both routes (the parsed model always takes the plant's)
    ra = RunKinematicSweep(built, TRAVEL, mode, poses=False, solver="drake")
    rb = RunKinematicSweep(parsed, TRAVEL, mode, poses=False, solver="drake")
    assert ra.assembly.mobility == rb.assembly.mobility == built.spec.mobility
    assert ra.max_residual_m <= 1e-9 and rb.max_residual_m <= 1e-9
    assert set(ra.columns) == set(rb.columns)
    assert _disagreements(ra, rb) == []
    for s in parsed.quaternion_slices:        # free-body quaternions stay unit
        np.testing.assert_allclose(np.linalg.norm(rb.q[:, s], axis=1), 1.0, atol=1e-14)


@pytest.mark.parametrize("name", ["macpherson_405", "five_link"])
def test_drifted_ball_point_is_detected(routes, name, tmp_path):
    """Moving one ball-joint point by 0.1 mm in a copy of the SDF (the
    topology and data file unchanged) makes the sweeps disagree."""
    built, _ = routes[name]
    text = shipped_sdf_path(name).read_text()
    tag = "drake:ball_constraint_p_BQ"
    m = re.search(f"<{tag}>([^<]*)</{tag}>", text)
    p = np.array([float(x) for x in m.group(1).split()]) + [0.0, 0.0, 1e-4]
    path = tmp_path / f"{name}.sdf"
    path.write_text(text[:m.start(1)] + " ".join(repr(float(x)) for x in p) + text[m.end(1):])
    drifted = LoadSdfSuspensionModel(name, sdf_path=path)
    ra = RunKinematicSweep(built, TRAVEL, "parallel", poses=False)
    rb = RunKinematicSweep(drifted, TRAVEL, "parallel", poses=False)
    bad = dict(_disagreements(ra, rb))
    assert bad, "a 0.1 mm drift of a ball-joint point went undetected"
    assert max(bad.get(k, 0.0) for k in ("camber_deg", "toe_deg", "dy_wc_mm")) > 1e-4


def test_names_are_escaped_and_parse_back(tmp_path):
    """The SDF is built with ElementTree: a model name with XML specials and
    a comment-breaking '--' give well-formed XML whose names read back."""
    import dataclasses
    import xml.etree.ElementTree as ET

    from drake_susp.suspension.loader import load_suspension
    from drake_susp.suspension.sdf_export import DRAKE_XMLNS, MakeSdfString
    from drake_susp.suspension.topology import MakeTopology

    spec = load_suspension("macpherson_405")
    odd = dataclasses.replace(spec, name='mac<&>"pherson', citation="a -- b --> c")
    text = MakeSdfString(MakeTopology(odd), odd)
    root = ET.fromstring(text.split("-->\n", 1)[1])
    assert root.find("model").get("name") == 'mac<&>"pherson'
    ET.fromstring(text.replace('<?xml version="1.0"?>\n', ""))      # the comment is valid too
    balls = root.find("model").findall(f"{{{DRAKE_XMLNS}}}ball_constraint")
    assert [b.get("link") for b in balls] == [b.link for b in MakeTopology(spec).balls]

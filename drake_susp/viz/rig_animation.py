"""Standalone Meshcat HTML animation of a quarter-car run.

Drawn: every link as capsules between its points, the wheel carrier's
points, the wheel and tyre as a cylinder (unloaded radius) on the spin
axis, the spring and dampers as two telescoping cylinders between their
end points, the sprung mass as a box on the chassis above its hardpoints,
and a strip of road under the tyre that scrolls with the logged road
height.  World frame W (ISO 8855, z up, metres), as Meshcat.
"""

import numpy as np
from pydrake.geometry import Box, Capsule, Cylinder, Meshcat, Rgba, Sphere
from pydrake.math import RigidTransform, RotationMatrix

from drake_susp.viz.animation import FinishRecordingHtml, WriteStaticHtml
from drake_susp.suspension.topology import GROUND, MakeTopology

__all__ = ["WriteQuarterCarAnimationHtml"]

_ROOT = "/rig"
_LINK = Rgba(0.12, 0.47, 0.71, 1.0)
_CARRIER = Rgba(1.0, 0.5, 0.05, 1.0)
_TYRE = Rgba(0.1, 0.1, 0.1, 0.9)
_BODY = Rgba(0.6, 0.6, 0.65, 0.5)
_SPRING = Rgba(0.84, 0.15, 0.16, 1.0)
_DAMPER = Rgba(0.17, 0.63, 0.17, 1.0)
_ROAD = Rgba(0.35, 0.35, 0.35, 1.0)
_ROAD_PATCHES = 25
_ROAD_PATCH_M = 0.1


def _segment(p_a, p_b):
    d = np.asarray(p_b, float) - np.asarray(p_a, float)
    L = float(np.linalg.norm(d))
    if L < 1e-9:
        return None, 0.0
    return RigidTransform(RotationMatrix.MakeFromOneVector(d / L, 2), 0.5 * (p_a + p_b)), L


def WriteQuarterCarAnimationHtml(rig, run, path, fps=30, title=None):
    """Write the animation of ``run`` (QuarterCarRun) of ``rig``
    (QuarterCarRig) to ``path`` (.html, atomically).  One frame per 1/fps
    s of simulated time.  Returns ``path``."""
    plant = rig.plant
    topology = MakeTopology(rig.spec)
    t, X = run.t_s, run.states
    frames = np.unique(np.searchsorted(t, np.arange(0.0, t[-1] + 1e-12, 1.0 / fps)))
    frames = frames[frames < t.size]
    ctx = plant.CreateDefaultContext()
    meshcat = Meshcat()
    try:
        bodies = [b for b in topology.bodies if b.points and plant.HasBodyNamed(b.name)]
        for b in bodies:
            pts = {k: np.asarray(v, float) for k, v in b.points.items()}
            if b.name == GROUND:
                centre = np.mean(list(pts.values()), axis=0)
                meshcat.SetObject(f"{_ROOT}/{GROUND}/mass", Box(0.4, 0.4, 0.15), _BODY)
                meshcat.SetTransform(f"{_ROOT}/{GROUND}/mass",
                                     RigidTransform(centre + [0, 0, 0.35]))
                for name, p in pts.items():
                    meshcat.SetObject(f"{_ROOT}/{GROUND}/{name}", Sphere(0.01), _BODY)
                    meshcat.SetTransform(f"{_ROOT}/{GROUND}/{name}", RigidTransform(p))
                continue
            rgba = _CARRIER if b.name == rig.tyre.body else _LINK
            names = list(pts)
            pairs = list(zip(names[:-1], names[1:])) if b.name != rig.tyre.body else \
                [(n, rig.spec.guided.wheels[0].center_point) for n in names]
            for a, c in pairs:
                X_seg, L = _segment(pts[a], pts[c])
                if X_seg is None:
                    continue
                meshcat.SetObject(f"{_ROOT}/{b.name}/{a}--{c}", Capsule(0.008, L), rgba)
                meshcat.SetTransform(f"{_ROOT}/{b.name}/{a}--{c}", X_seg)
        a_B = rig.tyre.a_B / np.linalg.norm(rig.tyre.a_B)
        meshcat.SetObject(f"{_ROOT}/{rig.tyre.body}/tyre", Cylinder(rig.tyre.r0, 0.19), _TYRE)
        meshcat.SetTransform(f"{_ROOT}/{rig.tyre.body}/tyre",
                             RigidTransform(RotationMatrix.MakeFromOneVector(a_B, 2),
                                            rig.tyre.p_BW))
        elements = [(s, _SPRING if s.stiffness > 0 else _DAMPER, 0.03 if s.stiffness > 0
                     else 0.015) for s in rig.springs]
        for k, (s, rgba, r) in enumerate(elements):
            for end in ("top", "bottom"):
                meshcat.SetObject(f"{_ROOT}/elements/{s.name}_{end}",
                                  Cylinder(r if end == "top" else 0.6 * r,
                                           0.55 * s.free_length), rgba)
        for i in range(_ROAD_PATCHES):
            meshcat.SetObject(f"{_ROOT}/road/{i}", Box(_ROAD_PATCH_M, 0.3, 0.02), _ROAD)
        ground_pts = topology.body(GROUND).points
        centre = np.mean([np.asarray(p) for p in ground_pts.values()], axis=0)
        meshcat.SetCameraPose(centre + np.array([1.6, 1.6, 0.6]), centre)

        wheel_body = plant.GetBodyByName(rig.tyre.body)
        plant.SetPositions(ctx, rig.q0)
        x_contact = (plant.EvalBodyPoseInWorld(ctx, wheel_body) @ rig.tyre.p_BW)[:2]
        road = run.columns["road_z_m"]
        speed = float((run.log.metadata.get("parameters") or {}).get("speed_mps") or 0.0)
        dt = t[1] - t[0] if t.size > 1 else 1.0

        meshcat.StartRecording(fps, set_visualizations_while_recording=False)
        for j, i in enumerate(frames):
            tau = (j + 0.5) / fps
            plant.SetPositionsAndVelocities(ctx, X[:, i])
            for b in bodies:
                body = plant.GetBodyByName(b.name)
                meshcat.SetTransform(f"{_ROOT}/{b.name}", plant.EvalBodyPoseInWorld(ctx, body),
                                     tau)
            for s, _, _ in elements:
                P = plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(s.body_A)) @ s.p_AP
                Q = plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(s.body_B)) @ s.p_BQ
                u = (Q - P) / np.linalg.norm(Q - P)
                R = RotationMatrix.MakeFromOneVector(u, 2)
                h = 0.275 * s.free_length
                meshcat.SetTransform(f"{_ROOT}/elements/{s.name}_top",
                                     RigidTransform(R, P + h * u), tau)
                meshcat.SetTransform(f"{_ROOT}/elements/{s.name}_bottom",
                                     RigidTransform(R, Q - h * u), tau)
            for k in range(_ROAD_PATCHES):
                dx = (k - _ROAD_PATCHES // 2) * _ROAD_PATCH_M
                # The road a distance dx ahead reaches the wheel dx/V later.
                lag = int(round(dx / speed / dt)) if speed > 0 else 0
                z = road[min(max(i + lag, 0), road.size - 1)]
                meshcat.SetTransform(
                    f"{_ROOT}/road/{k}",
                    RigidTransform([x_contact[0] + dx, x_contact[1], rig.tyre.z0 + z - 0.01]),
                    tau)
        html = FinishRecordingHtml(meshcat)
    finally:
        del meshcat
    return WriteStaticHtml(html, path, title)

"""Standalone Meshcat HTML animations of rig runs (quarter car, rear axle).

Drawn: every link as capsules between its points, the guided body's
points joined to its wheel centres, each wheel and tyre as a cylinder
(unloaded radius) on its spin axis, springs and dampers as two telescoping
cylinders between their end points, the sprung body as a box, and under
each tyre a strip of road that scrolls with the logged road height.
World frame W (ISO 8855, z up, metres), as Meshcat.
"""

from dataclasses import dataclass

import numpy as np
from pydrake.geometry import Box, Capsule, Cylinder, Rgba, Sphere
from pydrake.math import RigidTransform, RotationMatrix

from drake_susp.suspension.topology import GROUND, MakeTopology
from drake_susp.viz.animation import FinishRecordingHtml, StartQuietMeshcat, WriteStaticHtml

__all__ = ["RigDrawing", "WriteRigAnimationHtml", "WriteQuarterCarAnimationHtml",
           "WriteRearAxleAnimationHtml"]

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


@dataclass
class RigDrawing:
    """What to draw: ``plant`` and ``spec`` (SuspensionSpec of the linkage);
    ``springs`` (core.elements.SpringDamper: body_A, p_AP, body_B, p_BQ,
    free_length_m, stiffness_N_per_m); ``wheels``: (body name, p_BW [m], spin axis in B, unloaded
    radius [m], design ground height [m]) per wheel; ``body_box``: (centre
    in the ground body's frame [m], size [m]) of the sprung body;
    ``q0``: design positions; ``speed_mps``."""
    plant: object
    spec: object
    springs: list
    wheels: list
    body_box: tuple
    q0: np.ndarray
    speed_mps: float


def _segment(p_a, p_b):
    d = np.asarray(p_b, float) - np.asarray(p_a, float)
    L = float(np.linalg.norm(d))
    if L < 1e-9:
        return None, 0.0
    return RigidTransform(RotationMatrix.MakeFromOneVector(d / L, 2), 0.5 * (p_a + p_b)), L


def WriteRigAnimationHtml(drawing, t, X, road_z, path, fps=30, title=None):
    """Write the animation of states ``X`` (plant q and v per column,
    sampled at ``t`` [s]) over road heights ``road_z`` ((n_wheels, N) [m
    from design]) to ``path`` (.html, atomically).  One frame per 1/fps s
    of simulated time.  Returns ``path``."""
    plant, spec = drawing.plant, drawing.spec
    topology = MakeTopology(spec)
    guided = spec.guided
    wheel_names = [w.center_point for w in guided.wheels]
    road_z = np.atleast_2d(road_z)
    frames = np.unique(np.searchsorted(t, np.arange(0.0, t[-1] + 1e-12, 1.0 / fps)))
    frames = frames[frames < t.size]
    ctx = plant.CreateDefaultContext()
    meshcat = StartQuietMeshcat()
    try:
        bodies = [b for b in topology.bodies if b.points and plant.HasBodyNamed(b.name)]
        for b in bodies:
            pts = {k: np.asarray(v, float) for k, v in b.points.items()}
            if b.name == GROUND:
                centre, size = drawing.body_box
                meshcat.SetObject(f"{_ROOT}/{GROUND}/mass", Box(*size), _BODY)
                meshcat.SetTransform(f"{_ROOT}/{GROUND}/mass", RigidTransform(centre))
                for name, p in pts.items():
                    meshcat.SetObject(f"{_ROOT}/{GROUND}/{name}", Sphere(0.01), _BODY)
                    meshcat.SetTransform(f"{_ROOT}/{GROUND}/{name}", RigidTransform(p))
                continue
            carrier = b.name == guided.name
            names = [n for n in pts if not (carrier and n in wheel_names)]
            pairs = [(n, w) for n in names for w in wheel_names if w in pts] if carrier \
                else list(zip(names[:-1], names[1:]))
            for a, c in pairs:
                X_seg, L = _segment(pts[a], pts[c])
                if X_seg is not None:
                    meshcat.SetObject(f"{_ROOT}/{b.name}/{a}--{c}", Capsule(0.008, L),
                                      _CARRIER if carrier else _LINK)
                    meshcat.SetTransform(f"{_ROOT}/{b.name}/{a}--{c}", X_seg)
        for k, (body, p_BW, a_B, r0, _) in enumerate(drawing.wheels):
            a_B = np.asarray(a_B, float) / np.linalg.norm(a_B)
            meshcat.SetObject(f"{_ROOT}/{body}/tyre{k}", Cylinder(r0, 0.19), _TYRE)
            meshcat.SetTransform(f"{_ROOT}/{body}/tyre{k}",
                                 RigidTransform(RotationMatrix.MakeFromOneVector(a_B, 2),
                                                np.asarray(p_BW, float)))
        elements = [(s, _SPRING if s.is_spring else _DAMPER, 0.03 if s.is_spring
                     else 0.015) for s in drawing.springs]
        for s, rgba, r in elements:
            for end, radius in (("top", r), ("bottom", 0.6 * r)):
                meshcat.SetObject(f"{_ROOT}/elements/{s.name}_{end}",
                                  Cylinder(radius, 0.55 * s.free_length_m), rgba)
        for k in range(len(drawing.wheels)):
            for i in range(_ROAD_PATCHES):
                meshcat.SetObject(f"{_ROOT}/road{k}/{i}", Box(_ROAD_PATCH_M, 0.3, 0.02), _ROAD)
        ground_pts = topology.body(GROUND).points
        centre = np.mean([np.asarray(p) for p in ground_pts.values()], axis=0)
        size = max(float(np.ptp([np.asarray(p) for p in ground_pts.values()], axis=0).max()),
                   0.5)
        meshcat.SetCameraPose(centre + size * np.array([1.6, 1.6, 0.6]), centre)

        plant.SetPositions(ctx, drawing.q0)
        contacts = [(plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(body)) @ p_BW)[:2]
                    for body, p_BW, _, _, _ in drawing.wheels]
        speed = drawing.speed_mps
        dt = t[1] - t[0] if t.size > 1 else 1.0
        meshcat.StartRecording(fps, set_visualizations_while_recording=False)
        for j, i in enumerate(frames):
            tau = (j + 0.5) / fps
            plant.SetPositionsAndVelocities(ctx, X[:, i])
            for b in bodies:
                meshcat.SetTransform(f"{_ROOT}/{b.name}",
                                     plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(b.name)),
                                     tau)
            for s, _, _ in elements:
                P = plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(s.body_A)) @ s.p_AP
                Q = plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(s.body_B)) @ s.p_BQ
                u = (Q - P) / np.linalg.norm(Q - P)
                R = RotationMatrix.MakeFromOneVector(u, 2)
                h = 0.275 * s.free_length_m
                meshcat.SetTransform(f"{_ROOT}/elements/{s.name}_top",
                                     RigidTransform(R, P + h * u), tau)
                meshcat.SetTransform(f"{_ROOT}/elements/{s.name}_bottom",
                                     RigidTransform(R, Q - h * u), tau)
            for k, (xy, wheel) in enumerate(zip(contacts, drawing.wheels)):
                for n in range(_ROAD_PATCHES):
                    dx = (n - _ROAD_PATCHES // 2) * _ROAD_PATCH_M
                    # The road a distance dx ahead reaches the wheel dx/V later.
                    lag = int(round(dx / speed / dt)) if speed > 0 else 0
                    z = road_z[k, min(max(i + lag, 0), road_z.shape[1] - 1)]
                    meshcat.SetTransform(f"{_ROOT}/road{k}/{n}",
                                         RigidTransform([xy[0] + dx, xy[1], wheel[4] + z - 0.01]),
                                         tau)
        html = FinishRecordingHtml(meshcat)
    finally:
        del meshcat
    return WriteStaticHtml(html, path, title)


def WriteQuarterCarAnimationHtml(rig, run, path, fps=30, title=None):
    """Animation of a quarter-car ``run`` of ``rig``: the sprung mass as a
    box above the chassis hardpoints."""
    pts = [np.asarray(p) for p in MakeTopology(rig.spec).body(GROUND).points.values()]
    drawing = RigDrawing(rig.plant, rig.spec, rig.springs,
                         [(rig.tyre.body, rig.tyre.p_BW, rig.tyre.a_B, rig.tyre.r0, rig.tyre.z0)],
                         (np.mean(pts, axis=0) + [0.0, 0.0, 0.35], (0.4, 0.4, 0.15)), rig.q0,
                         rig.speed_mps)
    return WriteRigAnimationHtml(drawing, run.t_s, run.states, run.columns["road_z_m"][None, :],
                                 path, fps, title)


def WriteRearAxleAnimationHtml(model, run, path, fps=30, title=None):
    """Animation of a rear-axle ``run`` of ``model``: the body as a box
    spanning C0 to the rear axle at the CG height."""
    d = model.data
    x0, x1 = float(d.spherical_joint[0]), float(model.spec.guided.origin[0])
    centre = np.array([0.5 * (x0 + x1), 0.0, float(d.com[2]) + 0.2])
    wheels = [(model.spec.guided.name, w.p_BWo_B, w.spin_axis_B, w.params.unloaded_radius_m, z0)
              for w, z0 in zip(model.wheels, model.ground_z)]
    drawing = RigDrawing(model.plant, model.spec, model.springs + model.dampers, wheels,
                         (centre, (abs(x1 - x0) + 0.6, 1.4, 0.3)), model.q0, model.speed_mps)
    road = np.vstack([run.columns["road_z_left_m"], run.columns["road_z_right_m"]])
    return WriteRigAnimationHtml(drawing, run.t_s, run.states, road, path, fps, title)

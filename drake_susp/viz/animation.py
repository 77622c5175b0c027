"""Standalone Meshcat HTML animation of a kinematics sweep.

:func:`WriteSweepAnimationHtml` draws every moving body as spheres at its
points joined by cylinders, records one animation frame per sweep point and
writes ``Meshcat.StaticHtml()`` -- a single self-contained HTML file (the
Meshcat/three.js viewer and the scene are inlined; the animation is embedded
as base64 msgpack ``data:`` URIs) that plays offline in a browser.

Frames and units: all points and poses are in metres in the world frame W
with ISO vehicle axes (x forward, y left, z up); Meshcat is z-up, so no
conversion is applied.
"""

import html as html_lib
import logging
from pathlib import Path

import numpy as np
from pydrake.geometry import Cylinder, Meshcat, Rgba, Sphere
from pydrake.math import RigidTransform, RotationMatrix

from drake_susp.core.io import atomic_output
from drake_susp.core.errors import UsageError

__all__ = ["WriteSweepAnimationHtml"]

_ROOT = "/sweep"
_PALETTE = (  # tab10
    (0.122, 0.467, 0.706), (1.000, 0.498, 0.055), (0.173, 0.627, 0.173),
    (0.839, 0.153, 0.157), (0.580, 0.404, 0.741), (0.549, 0.337, 0.294),
    (0.890, 0.467, 0.761), (0.737, 0.741, 0.133), (0.090, 0.745, 0.812),
)
_GROUND_RGBA = Rgba(0.35, 0.35, 0.35, 1.0)


def _segment_pose(p_a, p_b):
    """Pose of a Drake Cylinder (axis +z, centred) spanning p_a -> p_b, and its
    length [m]; None for a degenerate segment."""
    d = np.asarray(p_b, float) - np.asarray(p_a, float)
    length = float(np.linalg.norm(d))
    if length < 1e-9:
        return None
    R = RotationMatrix.MakeFromOneVector(d / length, 2)
    return RigidTransform(R, 0.5 * (np.asarray(p_a, float) + p_b)), length


def _body_segments(body, points, links):
    """Point-name pairs drawn as cylinders on ``body``: its declared ``links``
    if any, else consecutive points in dict order."""
    declared = [(a, b) for name, a, b in (links or ()) if name == body]
    if declared:
        return declared
    names = list(points)
    return list(zip(names[:-1], names[1:]))


def _AddBodyGeometry(meshcat, path, points, segments, rgba, point_radius,
                     link_radius):
    """Spheres at ``points`` (body frame [m]) and cylinders for ``segments``,
    under ``path`` (whose transform is the body pose)."""
    for name, p in points.items():
        meshcat.SetObject(f"{path}/points/{name}", Sphere(point_radius), rgba)
        meshcat.SetTransform(f"{path}/points/{name}", RigidTransform(np.asarray(p, float)))
    for a, b in segments:
        if a not in points or b not in points:
            raise UsageError(f"link ({a}, {b}) names a point not on body '{path}'")
        seg = _segment_pose(points[a], points[b])
        if seg is None:
            continue
        X, length = seg
        meshcat.SetObject(f"{path}/links/{a}--{b}", Cylinder(link_radius, length), rgba)
        meshcat.SetTransform(f"{path}/links/{a}--{b}", X)


def _AimCamera(meshcat, ground_points):
    """Look at the hardpoints' centre from the front-left, above, at a
    distance that fits them (Drake's z-up world frame)."""
    if not ground_points:
        return
    P = np.array([np.asarray(p, float) for p in ground_points.values()])
    centre = P.mean(axis=0)
    size = max(float(np.ptp(P, axis=0).max()), 0.2)
    meshcat.SetCameraPose(centre + size * np.array([1.6, 1.2, 0.8]), centre)


def _pose(X):
    """RigidTransform from a 4x4 homogeneous matrix, the rotation projected
    onto SO(3) (sweep poses carry solver round-off)."""
    R = RotationMatrix.ProjectToRotationMatrix(np.asarray(X[:3, :3], float))
    return RigidTransform(R, np.asarray(X[:3, 3], float))


def _checked_poses(body_points, body_poses):
    """Validate ``body_poses`` against ``body_points``; returns (dict of
    (N,4,4) float arrays, N)."""
    if set(body_poses) != set(body_points):
        raise UsageError(f"body_poses bodies {sorted(body_poses)} != "
                         f"body_points bodies {sorted(body_points)}")
    poses = {b: np.asarray(X, dtype=float) for b, X in body_poses.items()}
    counts = {X.shape[0] if X.ndim == 3 else -1 for X in poses.values()}
    if any(X.ndim != 3 or X.shape[1:] != (4, 4) for X in poses.values()) or len(counts) != 1:
        raise UsageError("body_poses must all be (N, 4, 4) arrays of one length N")
    n = counts.pop()
    if n < 1:
        raise UsageError("body_poses hold no frames")
    return poses, n


def StartQuietMeshcat():
    """A local Meshcat server without its INFO banner on stderr (pydrake's
    import resets the 'drake' logger, so the CLI's setting does not hold)."""
    log = logging.getLogger("drake")
    level = log.level
    log.setLevel(logging.WARNING)
    try:
        return Meshcat()
    finally:
        log.setLevel(level)


def WriteSweepAnimationHtml(body_points, body_poses, path, fps=30,
                            ground_points=None, links=None, title=None, *,
                            point_radius=0.012, link_radius=0.006):
    """Write a standalone Meshcat HTML animation of a sweep; returns ``path``
    as a Path.

    Args:
        body_points: dict body name -> dict point name -> (3,) position of the
            point in the body frame B [m].
        body_poses: dict body name -> (N, 4, 4) homogeneous transforms X_WB
            (world W, ISO axes, [m]), one per sweep point; same N for all.
        path: output ``.html`` file (written atomically).
        fps: animation frame rate [1/s]; frame i plays at i / fps [s].
        ground_points: optional dict name -> (3,) fixed world point [m]
            (chassis hardpoints), drawn as grey spheres.
        links: optional list of (body name, point a, point b) drawn as
            cylinders on that body.  A body with no declared link gets
            cylinders between its consecutive points (dict order).
        title: optional HTML page title.
        point_radius, link_radius: sphere / cylinder radii [m].

    Frames whose pose of a body is non-finite (failed sweep points) are not
    keyed for that body; the viewer interpolates across them.  The static
    scene (before playing) shows frame 0.

    Creates one local Meshcat server (localhost, port 7000-7099, no network
    needed) for the call and releases it on return.
    """
    poses, n_frames = _checked_poses(body_points, body_poses)
    meshcat = StartQuietMeshcat()
    try:
        for k, (body, points) in enumerate(body_points.items()):
            rgba = Rgba(*_PALETTE[k % len(_PALETTE)], 1.0)
            _AddBodyGeometry(meshcat, f"{_ROOT}/{body}", points,
                             _body_segments(body, points, links), rgba,
                             point_radius, link_radius)
            first = np.flatnonzero(np.isfinite(poses[body]).all(axis=(1, 2)))
            if first.size:
                meshcat.SetTransform(f"{_ROOT}/{body}", _pose(poses[body][first[0]]))
        for name, p in (ground_points or {}).items():
            meshcat.SetObject(f"{_ROOT}/ground/{name}", Sphere(point_radius), _GROUND_RGBA)
            meshcat.SetTransform(f"{_ROOT}/ground/{name}", RigidTransform(np.asarray(p, float)))
        _AimCamera(meshcat, ground_points)

        meshcat.StartRecording(fps, set_visualizations_while_recording=False)
        for i in range(n_frames):
            # Mid-frame time: MeshcatAnimation.frame() floors t * fps, and
            # i / fps * fps rounds below i for some i (e.g. i = 123 at 30 fps).
            t = (i + 0.5) / fps
            for body, X in poses.items():
                if np.isfinite(X[i]).all():
                    meshcat.SetTransform(f"{_ROOT}/{body}", _pose(X[i]), t)
        html = FinishRecordingHtml(meshcat)
    finally:
        del meshcat
    return WriteStaticHtml(html, path, title)


def FinishRecordingHtml(meshcat):
    """Stop and publish ``meshcat``'s recording; return its standalone HTML."""
    meshcat.StopRecording()
    meshcat.PublishRecording()
    return meshcat.StaticHtml()


def WriteStaticHtml(html, path, title=None):
    """Write Meshcat's standalone ``html`` to ``path`` atomically, with
    ``title`` as the page title; returns ``path`` as a Path."""
    if title:
        html = html.replace("<title>Drake MeshCat</title>",
                            f"<title>{html_lib.escape(str(title))}</title>", 1)
    path = Path(path)
    with atomic_output(path) as tmp:
        tmp.write_text(html, encoding="utf-8")
    return path


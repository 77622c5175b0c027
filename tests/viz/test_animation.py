"""Tests of drake_susp.viz.animation: standalone Meshcat HTML of a sweep.

The HTML from ``Meshcat.StaticHtml()`` embeds each viewer command as
``fetch("data:application/octet-binary;base64,...")`` of a msgpack message;
the animation is the ``set_animation`` message.  msgpack is not a project
dependency, so a minimal decoder is included here.
"""

import base64
import re
import struct

import numpy as np
import pytest

from drake_susp.viz.animation import WriteSweepAnimationHtml

# --- minimal msgpack decoder (the subset Meshcat emits) -------------------


def _unpack(buf, i=0):
    """Decode one msgpack object at ``buf[i:]``; returns (object, next index)."""
    b = buf[i]
    i += 1
    if b <= 0x7F:
        return b, i
    if b >= 0xE0:
        return b - 0x100, i
    if 0x80 <= b <= 0x8F:
        return _unpack_map(buf, i, b & 0x0F)
    if 0x90 <= b <= 0x9F:
        return _unpack_array(buf, i, b & 0x0F)
    if 0xA0 <= b <= 0xBF:
        n = b & 0x1F
        return buf[i:i + n].decode(), i + n
    fixed = {0xC0: None, 0xC2: False, 0xC3: True}
    if b in fixed:
        return fixed[b], i
    sized = {0xCA: ">f", 0xCB: ">d", 0xCC: ">B", 0xCD: ">H", 0xCE: ">I",
             0xCF: ">Q", 0xD0: ">b", 0xD1: ">h", 0xD2: ">i", 0xD3: ">q"}
    if b in sized:
        fmt = sized[b]
        return struct.unpack_from(fmt, buf, i)[0], i + struct.calcsize(fmt)
    lengths = {0xC4: ">B", 0xC5: ">H", 0xC6: ">I", 0xD9: ">B", 0xDA: ">H",
               0xDB: ">I", 0xDC: ">H", 0xDD: ">I", 0xDE: ">H", 0xDF: ">I"}
    if b in lengths:
        fmt = lengths[b]
        n = struct.unpack_from(fmt, buf, i)[0]
        i += struct.calcsize(fmt)
        if b in (0xDC, 0xDD):
            return _unpack_array(buf, i, n)
        if b in (0xDE, 0xDF):
            return _unpack_map(buf, i, n)
        raw = bytes(buf[i:i + n])
        return (raw.decode() if b >= 0xD9 else raw), i + n
    ext = {0xD4: 1, 0xD5: 2, 0xD6: 4, 0xD7: 8, 0xD8: 16}
    if b in ext:
        return ("ext", buf[i], bytes(buf[i + 1:i + 1 + ext[b]])), i + 1 + ext[b]
    if b in (0xC7, 0xC8, 0xC9):
        fmt = {0xC7: ">B", 0xC8: ">H", 0xC9: ">I"}[b]
        n = struct.unpack_from(fmt, buf, i)[0]
        i += struct.calcsize(fmt)
        return ("ext", buf[i], bytes(buf[i + 1:i + 1 + n])), i + 1 + n
    raise ValueError(f"unsupported msgpack byte 0x{b:02x}")


def _unpack_array(buf, i, n):
    out = []
    for _ in range(n):
        item, i = _unpack(buf, i)
        out.append(item)
    return out, i


def _unpack_map(buf, i, n):
    out = {}
    for _ in range(n):
        key, i = _unpack(buf, i)
        out[key], i = _unpack(buf, i)
    return out, i


def _messages(html):
    """All embedded Meshcat commands of a StaticHtml page, decoded."""
    payloads = re.findall(r'data:application/octet-binary;base64,([A-Za-z0-9+/=]+)', html)
    return [_unpack(base64.b64decode(p))[0] for p in payloads]


def _animation(html):
    """{path: {track name: [(frame, value), ...]}} of the set_animation message."""
    anims = [m for m in _messages(html) if m.get("type") == "set_animation"]
    assert len(anims) == 1
    out = {}
    for entry in anims[0]["animations"]:
        assert entry["clip"]["fps"] == pytest.approx(30.0)
        out[entry["path"]] = {t["name"]: [(k["time"], k["value"]) for k in t["keys"]]
                              for t in entry["clip"]["tracks"]}
    return out, anims[0]["options"]


# --- synthetic sweep: a rod rotating about a fixed pivot ------------------

PIVOT_W = np.array([0.0, 0.4, 0.3])


def _rod_sweep(n):
    """Rod of 0.5 m along its x, pivot at PIVOT_W, yawing 0 -> 90 deg about z;
    plus a slider body translating along z."""
    angles = np.linspace(0.0, np.pi / 2, n)
    rod = np.tile(np.eye(4), (n, 1, 1))
    rod[:, 0, 0] = rod[:, 1, 1] = np.cos(angles)
    rod[:, 1, 0] = np.sin(angles)
    rod[:, 0, 1] = -np.sin(angles)
    rod[:, :3, 3] = PIVOT_W
    slider = np.tile(np.eye(4), (n, 1, 1))
    slider[:, 2, 3] = np.linspace(0.0, 0.1, n)
    points = {"rod": {"pivot": (0.0, 0.0, 0.0), "mid": (0.25, 0.0, 0.0),
                      "tip": (0.5, 0.0, 0.0)},
              "slider": {"a": (0.0, 0.0, 0.0), "b": (0.0, 0.1, 0.0)}}
    return points, {"rod": rod, "slider": slider}


@pytest.fixture(scope="module")
def rod_html(tmp_path_factory):
    # 130 > 123 frames: 123 / 30 * 30 floors to 122, the trap the writer avoids.
    points, poses = _rod_sweep(130)
    path = tmp_path_factory.mktemp("anim") / "rod.html"
    out = WriteSweepAnimationHtml(points, poses, path, fps=30,
                                  ground_points={"pivot": PIVOT_W},
                                  links=[("rod", "pivot", "tip")], title="Rod <sweep>")
    assert out == path
    return path.read_text(encoding="utf-8"), poses


def test_html_is_standalone(rod_html):
    html, _ = rod_html
    assert html.lstrip().lower().startswith("<!doctype html") or "<html" in html[:500]
    assert "<title>Rod &lt;sweep&gt;</title>" in html
    assert not re.search(r"<script[^>]*\bsrc\s*=", html, re.I)  # all JS inlined
    assert not re.search(r"<link[^>]*\bhref\s*=\s*[\"']https?:", html, re.I)
    fetched = re.findall(r'fetch\("([^"]*)"\)', html)
    assert fetched and all(u.startswith("data:") for u in fetched)


def test_scene_objects(rod_html):
    html, _ = rod_html
    objects = [m["path"] for m in _messages(html) if m.get("type") == "set_object"]
    assert "/sweep/rod/points/tip" in objects
    assert "/sweep/rod/links/pivot--tip" in objects          # declared link
    assert "/sweep/rod/links/pivot--mid" not in objects      # not consecutive
    assert "/sweep/slider/links/a--b" in objects             # default chain
    assert "/sweep/ground/pivot" in objects


def test_animation_frames_and_last_pose(rod_html):
    html, poses = rod_html
    anim, options = _animation(html)
    assert options["play"] is True
    for body in ("rod", "slider"):
        tracks = anim[f"/sweep/{body}"]
        assert [f for f, _ in tracks[".position"]] == list(range(130))
        assert [f for f, _ in tracks[".quaternion"]] == list(range(130))
        np.testing.assert_allclose(tracks[".position"][-1][1], poses[body][-1][:3, 3],
                                   atol=1e-12)
    s = np.sqrt(0.5)  # rod: 90 deg yaw; three.js quaternion order (x, y, z, w)
    np.testing.assert_allclose(anim["/sweep/rod"][".quaternion"][-1][1],
                               [0.0, 0.0, s, s], atol=1e-12)
    np.testing.assert_allclose(anim["/sweep/rod"][".quaternion"][0][1],
                               [0.0, 0.0, 0.0, 1.0], atol=1e-12)


def test_nonfinite_frame_is_not_keyed(tmp_path):
    points, poses = _rod_sweep(5)
    poses["rod"][2, 0, 3] = np.nan
    html = WriteSweepAnimationHtml(points, poses, tmp_path / "nan.html").read_text()
    anim, _ = _animation(html)
    assert [f for f, _ in anim["/sweep/rod"][".position"]] == [0, 1, 3, 4]
    assert [f for f, _ in anim["/sweep/slider"][".position"]] == [0, 1, 2, 3, 4]


def test_inconsistent_input_raises_and_writes_nothing(tmp_path):
    points, poses = _rod_sweep(5)
    poses["slider"] = poses["slider"][:4]
    with pytest.raises(ValueError, match="one length"):
        WriteSweepAnimationHtml(points, poses, tmp_path / "bad.html")
    points, poses = _rod_sweep(5)
    with pytest.raises(ValueError, match="not on body"):
        WriteSweepAnimationHtml(points, poses, tmp_path / "bad.html",
                                links=[("rod", "pivot", "nowhere")])
    assert list(tmp_path.iterdir()) == []

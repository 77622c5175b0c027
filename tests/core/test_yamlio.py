"""The one YAML reader: every unsafe or malformed file ends in one
SuspensionDataError naming the file (and the line or field), for suspension
and vehicle files alike."""

import gzip
import time

import pytest

from drake_susp.core.errors import SuspensionDataError
from drake_susp.core.yamlio import MAX_DEPTH, read_yaml, resolve_data_file
from drake_susp.suspension.loader import load_suspension, resolve_model_path
from drake_susp.vehicle.params import load_vehicle_parameters, resolve_vehicle_file

LOADERS = [(load_suspension, resolve_model_path("macpherson_405")),
           (load_vehicle_parameters, resolve_vehicle_file("quarter_car"))]


def _refused(loader, path, *words):
    with pytest.raises(SuspensionDataError) as info:
        loader(str(path))
    msg = str(info.value)
    assert msg.startswith(f"{path}: field '"), msg
    assert "\n" not in msg
    for w in words:
        assert w in msg, msg
    return msg


@pytest.mark.parametrize("loader, shipped", LOADERS)
def test_duplicate_key_names_both_lines(tmp_path, loader, shipped):
    lines = shipped.read_text().splitlines()
    key_line = next(i for i, l in enumerate(lines) if l.startswith(("name:", "scheme:")))
    lines.append(lines[key_line])                    # the same top-level key again
    path = tmp_path / "dup.yaml"
    path.write_text("\n".join(lines) + "\n")
    key = lines[key_line].split(":")[0]
    _refused(loader, path, f"field '{key}'", f"lines {key_line + 1} and {len(lines)}",
             "given twice")


def test_duplicate_nested_key_k_s(tmp_path):
    """Issue 12: a second k_s of 1e9 was last-wins (wheel hop 11.96 -> 841 Hz)."""
    text = resolve_vehicle_file("quarter_car").read_text()
    head, tail = text.split("parameters:\n", 1)
    path = tmp_path / "qc.yaml"
    path.write_text(head + "parameters:\n" + tail + "  k_s: 1.0e+9\n")
    _refused(load_vehicle_parameters, path, "field 'k_s'", "given twice")


@pytest.mark.parametrize("loader, shipped", LOADERS)
def test_alias_bomb_is_refused_at_once(tmp_path, loader, shipped):
    levels = ["a0: &a0 [x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 10):
        levels.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    path = tmp_path / "bomb.yaml"
    path.write_text("\n".join(levels) + "\ndescription: *a9\n")
    t0 = time.perf_counter()
    _refused(loader, path, "line 1", "anchors")
    assert time.perf_counter() - t0 < 5.0       # not 42 s and a MemoryError


def test_alias_without_anchor_line_is_named(tmp_path):
    path = tmp_path / "alias.yaml"
    path.write_text("name: x\nunits: *u\n")
    with pytest.raises(SuspensionDataError, match=r"line 2"):
        read_yaml(path)


@pytest.mark.parametrize("loader, shipped", LOADERS)
def test_50_mb_file_is_refused_by_size(tmp_path, loader, shipped):
    path = tmp_path / "big.yaml"
    with open(path, "w") as f:
        f.write(shipped.read_text())
        chunk = "# " + "x" * 1000 + "\n"
        for _ in range(50 * 1024):
            f.write(chunk)
    t0 = time.perf_counter()
    _refused(loader, path, "field 'file'", "larger than 5 MB")
    assert time.perf_counter() - t0 < 5.0


@pytest.mark.parametrize("loader, shipped", LOADERS)
@pytest.mark.parametrize("depth", [MAX_DEPTH + 1, 5000])
def test_deep_nesting_is_refused(tmp_path, loader, shipped, depth):
    """Issue 12: 5000-deep lists gave 'maximum recursion depth exceeded'
    (libyaml itself stops at 1000 levels; we stop at MAX_DEPTH)."""
    path = tmp_path / "deep.yaml"
    path.write_text("name: " + "[" * depth + "]" * depth + "\n")
    msg = _refused(loader, path, "line 1")
    assert f"nested deeper than {MAX_DEPTH}" in msg or "nesting depth" in msg


@pytest.mark.parametrize("loader, shipped", LOADERS)
@pytest.mark.parametrize("kind, encode, words", [
    ("latin1", lambda t: (t + "# caf\u00e9\n").encode("latin-1"), ("not UTF-8", "0xe9")),
    ("utf16", lambda t: t.encode("utf-16"), ("UTF-16",)),
    ("gzip", lambda t: gzip.compress(t.encode()), ("gzip",)),
    ("binary", lambda t: bytes(range(256)) * 4, ("binary",)),
])
def test_non_utf8_input_names_the_file(tmp_path, loader, shipped, kind, encode, words):
    path = tmp_path / f"{kind}.yaml"
    path.write_bytes(encode(shipped.read_text()))
    _refused(loader, path, *words)


def test_utf8_bom_is_accepted(tmp_path):
    path = tmp_path / "bom.yaml"
    path.write_bytes(b"\xef\xbb\xbf" + resolve_model_path("five_link").read_bytes())
    assert load_suspension(str(path)).name == "five_link"


def test_resolver_finds_shipped_files_of_both_kinds():
    assert resolve_data_file("five_link", "suspensions").name == "five_link.yaml"
    assert resolve_data_file("kunchev_fig1", "vehicles").name == "kunchev_fig1.yaml"
    with pytest.raises(SuspensionDataError, match="kunchev_fig1"):
        resolve_data_file("kunchev_fig9", "vehicles")
    with pytest.raises(SuspensionDataError, match="no such file"):
        resolve_data_file("/nonexistent/x.yaml", "vehicles")


def test_extends_and_base_alias_mean_the_same(tmp_path):
    """Vehicle files inherit with the same key as suspension variants;
    ``base`` (the older vehicle key) is an alias; both at once is refused."""
    fig1 = resolve_vehicle_file("kunchev_fig1")
    text = fig1.read_text()
    assert "extends: kunchev_base.yaml" in text
    base_dir = fig1.parent
    for key in ("extends", "base"):
        path = tmp_path / f"{key}.yaml"
        path.write_text(text.replace("extends: kunchev_base.yaml",
                                     f"{key}: {base_dir / 'kunchev_base.yaml'}"))
        assert load_vehicle_parameters(path).values == load_vehicle_parameters(fig1).values
    path = tmp_path / "both.yaml"
    path.write_text(text.replace("extends: kunchev_base.yaml",
                                 "extends: kunchev_base\nbase: kunchev_base"))
    _refused(load_vehicle_parameters, path, "field 'base'")
    # a shipped name works as a base from any folder
    path = tmp_path / "named.yaml"
    path.write_text(text.replace("extends: kunchev_base.yaml", "extends: kunchev_base"))
    assert load_vehicle_parameters(path).values == load_vehicle_parameters(fig1).values


def test_extends_cycle_is_refused(tmp_path):
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    a.write_text("extends: b.yaml\nname: a\n")
    b.write_text("extends: a.yaml\nname: b\n")
    with pytest.raises(SuspensionDataError, match="cycle"):
        load_suspension(str(a))


@pytest.mark.parametrize("make", ["directory", "fifo"])
def test_special_files_are_refused_without_reading(tmp_path, make):
    import os
    path = tmp_path / "m.yaml"
    if make == "directory":
        path.mkdir()
    else:
        os.mkfifo(path)                 # opening it would block
    _refused(load_suspension, path, "not a regular file")
    _refused(load_vehicle_parameters, path, "not a regular file")

"""Property-based tests (hypothesis) of the promise in docs/reliability.md:
every run ends either in success with finite output, or in one line on
stderr naming the file and the field (or the option), exit status 2, no
traceback and no file left behind.

Two generators:

* mutations of every shipped data file (4 suspensions, 8 vehicle files):
  deleted keys or list items, values replaced by other types, huge
  integers, extreme and non-finite numbers, numbers scaled by up to 1e12,
  duplicated keys; each mutated file is run through ``kinematics`` and
  ``describe`` (suspensions) or ``modal`` (vehicles);
* option values for every command (kinematics, describe, motion, modal,
  diagrams/ride_response.py): non-numbers, empty values, non-finite and
  extreme numbers, values inside and outside the envelopes, output paths
  with right and wrong suffixes.  Valid values are drawn only where the run
  stays short (at most 30 sweep or motion samples, simulations of at most
  0.05 s), so that the whole module stays well under two minutes.

Runs are in-process (``main(argv)``) with a fixed, derandomised profile
and a bounded number of examples.  The number of generated cases and their
outcomes are printed at the end of the session (terminal summary) and kept
in the pytest cache under ``drake_susp/property_counts``.
"""

import collections
import contextlib
import importlib.util
import io
import json
import math
import re
import shutil
import tempfile
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from drake_susp.cli.main import main
from drake_susp.core.tables import read_columns_csv

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "drake_susp" / "data"
SUSPENSIONS = sorted(p.stem for p in (DATA / "suspensions").glob("*.yaml"))
VEHICLES = sorted(p.stem for p in (DATA / "vehicles").glob("*.yaml"))

PROFILE = dict(derandomize=True, database=None, deadline=None, print_blob=True,
               suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                      HealthCheck.function_scoped_fixture])

#: (test, outcome) -> count; outcome 'ok' or 'error: <kind>'.
COUNTS = collections.Counter()


@pytest.fixture(scope="module", autouse=True)
def _report_counts(request):
    yield
    total = sum(COUNTS.values())
    lines = [f"property tests: {total} generated cases"]
    for test in sorted({t for t, _ in COUNTS}):
        parts = ", ".join(f"{o} {n}" for (t, o), n in sorted(COUNTS.items()) if t == test)
        lines.append(f"  {test}: {parts}")
    reporter = request.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is not None and total:
        reporter.write_line("")
        for line in lines:
            reporter.write_line(line)
    cache = getattr(request.config, "cache", None)
    if cache is not None:
        cache.set("drake_susp/property_counts",
                  {f"{t} | {o}": n for (t, o), n in sorted(COUNTS.items())})


# --------------------------------------------------------------------------
# checking one run
# --------------------------------------------------------------------------
def _run(capsys, argv, runner=main):
    rc = runner(argv)
    out, err = capsys.readouterr()
    return rc, out, err


def _non_finite_json(obj, path="", found=None):
    """Key paths (list indices dropped) holding null or non-finite numbers."""
    found = set() if found is None else found
    if isinstance(obj, dict):
        for k, v in obj.items():
            _non_finite_json(v, f"{path}.{k}", found)
    elif isinstance(obj, list):
        for v in obj:
            _non_finite_json(v, f"{path}[]", found)
    elif obj is None or (isinstance(obj, float) and not math.isfinite(obj)):
        found.add(path)
    return found


def _non_finite_csv(path):
    return {k for k, v in read_columns_csv(path).items() if not np.all(np.isfinite(v))}


def _classify_error(rc, out, err, names, prog="drake-susp"):
    """Assert the one-line error contract; return the error's kind."""
    assert rc == 2, f"exit {rc}:\n{err}"
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    line = lines[0]
    assert line.startswith(f"{prog}: error: "), line
    assert "Traceback" not in err + out
    assert any(n in line for n in names), f"names none of {names}: {line}"
    m = re.search(r"field '([^']*)'", line)
    if m:
        return "field"
    if re.search(r"--[a-z]", line):
        return "option"
    return "link"


# --------------------------------------------------------------------------
# data-file mutations
# --------------------------------------------------------------------------
def _raw(kind, name):
    return yaml.safe_load((DATA / kind / f"{name}.yaml").read_text())


def _paths(node, prefix=()):
    """Every path (tuple of keys/indices) below ``node``."""
    items = node.items() if isinstance(node, dict) else \
        enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        yield prefix + (k,)
        yield from _paths(v, prefix + (k,))


def _get(node, path):
    for k in path:
        node = node[k]
    return node


HUGE_INT = 10 ** 400
ODD_VALUES = st.one_of(
    st.none(), st.booleans(), st.integers(-3, 3), st.just(HUGE_INT), st.just(-HUGE_INT),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e308, -1e308, 1e-308, 5e-324, 1e30, -1e30, float("nan"),
                     float("inf"), -float("inf")]),
    st.text(alphabet="abmx_ 1.", max_size=6),
    st.lists(st.sampled_from([0, 1.5, "mm", None]), max_size=4),
    st.dictionaries(st.sampled_from(["a", "mm", "value", "x"]), st.integers(0, 2), max_size=2),
)


def _mutate(data, raw):
    """Apply 1-3 mutations to ``raw`` in place; return (raw, dup_line or
    None): a key line to duplicate in the dumped text."""
    dup = None
    for _ in range(data.draw(st.integers(1, 3), label="mutations")):
        paths = list(_paths(raw))
        if not paths:
            break
        op = data.draw(st.sampled_from(["delete", "replace", "scale", "duplicate"]), label="op")
        if op == "duplicate":
            dup = data.draw(st.integers(0, 10 ** 6), label="dup line")
            continue
        if op == "scale":
            numeric = [p for p in paths if isinstance(_get(raw, p), (int, float))
                       and not isinstance(_get(raw, p), bool)]
            if numeric:
                path = data.draw(st.sampled_from(numeric), label="number")
                factor = data.draw(st.sampled_from([-1.0, 0.0, 1e-12, 1e-3, 0.5, 2.0, 1e3,
                                                    1e12, -1e12]), label="factor")
                parent = _get(raw, path[:-1])
                parent[path[-1]] = float(parent[path[-1]]) * factor
                continue
            op = "replace"
        path = data.draw(st.sampled_from(paths), label="path")
        parent = _get(raw, path[:-1])
        if op == "delete":
            del parent[path[-1]]
        else:
            parent[path[-1]] = data.draw(ODD_VALUES, label="value")
    return raw, dup


_KEY_LINE = re.compile(r"^(\s*)([A-Za-z_][\w]*):(\s.*)?$")


def _dump(raw, dup):
    text = yaml.safe_dump(raw, sort_keys=False, default_flow_style=False)
    if dup is not None:
        lines = text.splitlines()
        keys = [i for i, line in enumerate(lines) if _KEY_LINE.match(line)]
        if keys:
            i = keys[dup % len(keys)]
            lines.insert(i + 1, lines[i])           # the same key twice in one mapping
            text = "\n".join(lines) + "\n"
    return text


def _suspension_files(directory, name, text):
    """Write the mutated file (and, for a variant, nothing else: its base is
    found among the shipped files)."""
    path = directory / f"{name}.yaml"
    path.write_text(text)
    return path


def _vehicle_files(directory, name, text):
    """A mutated vehicle file; the mutated base is run through a copy of
    kunchev_fig1 that extends it."""
    path = directory / f"{name}.yaml"
    path.write_text(text)
    if name == "kunchev_base":
        run = directory / "car.yaml"
        shutil.copy(DATA / "vehicles" / "kunchev_fig1.yaml", run)
        return path, run
    return path, path


_BASELINE = {}


def _baseline(kind, name, run):
    """Non-finite columns/keys of the unmutated file's outputs (e.g. a roll
    steer coefficient that is undefined in parallel travel by design)."""
    key = (kind, name, run.__name__)
    if key not in _BASELINE:
        d = Path(tempfile.mkdtemp())
        try:
            with contextlib.redirect_stdout(io.StringIO()):
                _BASELINE[key] = run(DATA / kind / f"{name}.yaml", d)
        finally:
            shutil.rmtree(d)
    return _BASELINE[key]


def _kinematics_outputs(path, d):
    assert main(["kinematics", str(path), "--travel=-2:2:2", "--quiet",
                 "--csv", str(d / "k.csv")]) == 0
    return _non_finite_csv(d / "k.csv")


def _describe_outputs(path, d):
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["describe", str(path), "--json"]) == 0
    return _non_finite_json(json.loads(buf.getvalue()))


def _modal_outputs(path, d):
    assert main(["modal", str(path), "--json", str(d / "m.json"), "--no-ride"]) == 0
    return _non_finite_json(json.loads((d / "m.json").read_text()))


@settings(max_examples=160, **PROFILE)
@given(data=st.data())
def test_mutated_suspension_files(capsys, data):
    name = data.draw(st.sampled_from(SUSPENSIONS), label="file")
    raw, dup = _mutate(data, _raw("suspensions", name))
    text = _dump(raw, dup)
    d = Path(tempfile.mkdtemp(prefix="susp_"))
    try:
        path = _suspension_files(d, name, text)
        out_csv = d / "k.csv"
        rc, out, err = _run(capsys, ["kinematics", str(path), "--travel=-2:2:2", "--quiet",
                                     "--csv", str(out_csv)])
        if rc == 0:
            bad = _non_finite_csv(out_csv) - _baseline("suspensions", name, _kinematics_outputs)
            assert not bad, f"non-finite columns {bad}"
            COUNTS["suspension files: kinematics", "ok"] += 1
        else:
            kind = _classify_error(rc, out, err, [str(path)] + _link_names(raw))
            assert sorted(p.name for p in d.iterdir()) == [path.name]
            COUNTS["suspension files: kinematics", f"error ({kind})"] += 1
        rc, out, err = _run(capsys, ["describe", str(path), "--json"])
        if rc == 0:
            bad = _non_finite_json(json.loads(out)) - _baseline("suspensions", name,
                                                                _describe_outputs)
            assert not bad, f"non-finite values {bad}"
            COUNTS["suspension files: describe", "ok"] += 1
        else:
            kind = _classify_error(rc, out, err, [str(path)] + _link_names(raw))
            COUNTS["suspension files: describe", f"error ({kind})"] += 1
    finally:
        shutil.rmtree(d)


def _link_names(raw):
    """Names an assembly error may give instead of the file (its links)."""
    links = raw.get("links") if isinstance(raw, dict) else None
    names = [f"'{l['name']}'" for l in links or [] if isinstance(l, dict)
             and isinstance(l.get("name"), str)] if isinstance(links, list) else []
    return names


@settings(max_examples=160, **PROFILE)
@given(data=st.data())
def test_mutated_vehicle_files(capsys, data):
    name = data.draw(st.sampled_from(VEHICLES), label="file")
    raw, dup = _mutate(data, _raw("vehicles", name))
    text = _dump(raw, dup)
    d = Path(tempfile.mkdtemp(prefix="veh_"))
    try:
        path, run = _vehicle_files(d, name, text)
        before = sorted(p.name for p in d.iterdir())
        out_json = d / "m.json"
        rc, out, err = _run(capsys, ["modal", str(run), "--json", str(out_json), "--no-ride"])
        if rc == 0:
            bad = _non_finite_json(json.loads(out_json.read_text())) - _baseline(
                "vehicles", "kunchev_fig1" if name == "kunchev_base" else name,
                _modal_outputs)
            assert not bad, f"non-finite values {bad}"
            COUNTS["vehicle files: modal", "ok"] += 1
        else:
            _classify_error(rc, out, err, [str(path), str(run)])
            assert "field '" in err, err
            assert sorted(p.name for p in d.iterdir()) == before
            COUNTS["vehicle files: modal", "error (field)"] += 1
    finally:
        shutil.rmtree(d)


# --------------------------------------------------------------------------
# option values
# --------------------------------------------------------------------------
NOT_NUMBERS = st.sampled_from(["", " ", "abc", "1,5", "0x10", "--", "1e", "1e400", "-1e400",
                               "nan", "NaN", "inf", "-inf", "1e-400", "١"])


def _number_text(name, lo, hi):
    """Text for a float option: junk, any float, or a value in [lo, hi]."""
    return st.one_of(
        NOT_NUMBERS,
        st.floats(allow_nan=True, allow_infinity=True).map(repr),
        st.floats(lo, hi).map(repr),
    )


def _range_text(lo, hi, valid_points=5):
    """start:stop:step text: junk, wrong order, steps <= 0, huge counts,
    beyond the envelope, or a short valid range (at most 5 points)."""
    short = st.tuples(st.floats(lo, hi), st.floats(1e-3, 10.0), st.integers(0, valid_points - 1)
                      ).filter(lambda t: t[0] + t[1] * t[2] <= hi).map(
        lambda t: f"{t[0]!r}:{t[0] + t[1] * t[2]!r}:{t[1]!r}")
    anything = st.lists(st.one_of(NOT_NUMBERS, st.floats().map(repr)), min_size=1,
                        max_size=4).map(":".join).filter(lambda s: not _long(s, lo, hi))
    return st.one_of(short, anything, st.sampled_from([
        "", ":", "1:0:1", "0:1:0", "0:1:-1", f"{lo}:{hi}:1e-9", f"{2 * lo}:0:1",
        f"0:{2 * hi}:{hi}", "1e308:1e308:1", "-90:90:1", "nan:1:1", "0:inf:1", "0:1", "0:0:1",
    ]))


def _long(text, lo, hi, points=30):
    """A valid range inside [lo, hi] with more than ``points`` points (slow)."""
    from drake_susp.cli.common import _range_values
    try:
        v = _range_values(text)
    except ValueError:
        return False
    return v.size > points and lo <= v[0] and v[-1] <= hi


def _output(tmp, good, bad):
    return st.one_of(st.none(), st.sampled_from([f"o{good}", f"o{bad}", "", "o", ".csv"])).map(
        lambda s: None if s is None else (str(tmp / s) if s else s))


def _argv(*pairs):
    argv = []
    for opt, val in pairs:
        if val is not None:
            argv.append(f"{opt}={val}")
    return argv


def _check_option_run(capsys, test, argv, d, runner=main, prog="drake-susp"):
    rc, out, err = _run(capsys, argv, runner)
    if rc == 0:
        for p in d.iterdir():
            if p.suffix == ".csv":
                bad = _non_finite_csv(p) - {"roll_steer_coeff"}
                assert not bad, f"non-finite columns {bad}"
            elif p.suffix == ".json":
                assert not _non_finite_json(json.loads(p.read_text()))
        COUNTS[test, "ok"] += 1
    else:
        options = [a.split("=")[0] for a in argv if a.startswith("--")]
        kind = _classify_error(rc, out, err, options + ["field '", "argument", "model",
                                                        "'lower_control_arm'", "rigid axle",
                                                        "independent", "steer"], prog)
        assert not [p for p in d.iterdir() if p.name.startswith(".")], "temporary left"
        COUNTS[test, f"error ({kind})"] += 1


@settings(max_examples=120, **PROFILE)
@given(data=st.data())
def test_kinematics_options(capsys, data):
    d = Path(tempfile.mkdtemp(prefix="kopt_"))
    try:
        model = data.draw(st.sampled_from(SUSPENSIONS), label="model")
        roll = data.draw(st.one_of(st.none(), _range_text(-30.0, 30.0)), label="roll")
        argv = ["kinematics", model, "--quiet"] + _argv(
            ("--travel", data.draw(st.one_of(st.none(), _range_text(-500.0, 500.0)),
                                   label="travel")),
            ("--roll", roll),
            ("--mode", data.draw(st.one_of(st.none(), st.sampled_from(
                ["parallel", "opposite", "single", "heave", "steer", "bogus"])), label="mode")),
            ("--heave", data.draw(st.one_of(st.none(), _number_text("heave", -50.0, 50.0)),
                                  label="heave")),
            ("--csv", data.draw(_output(d, ".csv", ".png"), label="csv")),
            ("--plot", data.draw(st.one_of(st.none(), st.just(str(d / "o.xyz"))), label="plot")),
        )
        _check_option_run(capsys, "options: kinematics", argv, d)
    finally:
        shutil.rmtree(d)


@settings(max_examples=100, **PROFILE)
@given(data=st.data())
def test_motion_options(capsys, data):
    d = Path(tempfile.mkdtemp(prefix="mopt_"))
    try:
        dt = data.draw(st.one_of(st.none(), _number_text("dt", 1e-3, 0.1)), label="dt")
        try:
            dt_value = 0.01 if dt is None else float(dt)
        except ValueError:
            dt_value = float("nan")
        # a valid duration gives at most 30 samples; anything else is junk or beyond
        durations = [NOT_NUMBERS, st.sampled_from(["0", "-1", "1e5", "1e9", "1e300"])]
        if math.isfinite(dt_value) and 1e-6 <= dt_value <= 10:
            durations.append(st.integers(0, 29).map(lambda k: repr(k * dt_value)))
        duration = data.draw(st.one_of(*durations), label="duration")
        argv = ["motion", data.draw(st.sampled_from(SUSPENSIONS), label="model")] + _argv(
            ("--amplitude", data.draw(st.one_of(st.none(), _number_text("amplitude", -60, 60)),
                                      label="amplitude")),
            ("--omega", data.draw(st.one_of(st.none(), _number_text("omega", 0, 1000)),
                                  label="omega")),
            ("--duration", duration), ("--dt", dt),
            ("--mode", data.draw(st.one_of(st.none(), st.sampled_from(
                ["parallel", "opposite", "single", "x"])), label="mode")),
            ("--csv", data.draw(_output(d, ".csv", ".json"), label="csv")),
        )
        _check_option_run(capsys, "options: motion", argv, d)
    finally:
        shutil.rmtree(d)


@settings(max_examples=60, **PROFILE)
@given(data=st.data())
def test_modal_options(capsys, data):
    d = Path(tempfile.mkdtemp(prefix="modopt_"))
    try:
        argv = ["modal", data.draw(st.sampled_from(VEHICLES + ["no_such_car"]), label="model")]
        argv += _argv(
            ("--speed", data.draw(st.one_of(st.none(), _number_text("speed", 0.1, 100)),
                                  label="speed")),
            ("--road-class", data.draw(st.one_of(st.none(), st.sampled_from(
                list("ABCDEFGH") + ["", "Z", "c", "1e-6", "nan", "-1"])), label="class")),
            ("--json", data.draw(_output(d, ".json", ".csv"), label="json")),
            ("--report", data.draw(_output(d, ".md", ".png"), label="report")),
        )
        if data.draw(st.booleans(), label="no ride"):
            argv.append("--no-ride")
        _check_option_run(capsys, "options: modal", argv, d)
    finally:
        shutil.rmtree(d)


@settings(max_examples=20, **PROFILE)
@given(data=st.data())
def test_describe_options(capsys, data):
    d = Path(tempfile.mkdtemp(prefix="dopt_"))
    try:
        model = data.draw(st.sampled_from(SUSPENSIONS + ["", "no_such_model",
                                                         str(d / "missing.yaml"),
                                                         str(d)]), label="model")
        argv = ["describe", model] + (["--json"] if data.draw(st.booleans()) else [])
        _check_option_run(capsys, "options: describe", argv, d)
    finally:
        shutil.rmtree(d)


def _ride_module():
    spec = importlib.util.spec_from_file_location("ride_response",
                                                  ROOT / "diagrams" / "ride_response.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@settings(max_examples=30, **PROFILE)
@given(data=st.data())
def test_ride_response_options(capsys, data):
    """Valid durations are at most 0.05 s (a run stays short); everything
    else drawn is refused before a plant is built."""
    ride = _ride_module() if "ride" not in _BASELINE else _BASELINE["ride"]
    _BASELINE["ride"] = ride
    d = Path(tempfile.mkdtemp(prefix="ropt_"))
    try:
        argv = [data.draw(st.sampled_from(["quarter_car", "no_such_car"]), label="model")]
        argv += _argv(
            ("--speed", data.draw(st.one_of(st.none(), _number_text("speed", 0.1, 100)),
                                  label="speed")),
            ("--duration", data.draw(st.one_of(
                st.floats(1e-3, 0.05).map(repr), NOT_NUMBERS,
                st.sampled_from(["0", "-1", "1e5", "1e9", "1e300", "1e6"])), label="duration")),
            ("--seed", data.draw(st.one_of(st.none(), st.integers(-5, 2 ** 33).map(str),
                                           NOT_NUMBERS), label="seed")),
            ("--class", data.draw(st.one_of(st.none(), st.sampled_from(["A", "H", "Z", ""])),
                                  label="class")),
            ("--out", data.draw(st.sampled_from([str(d / "r.csv"), str(d / "r.png"), ""]),
                                label="out")),
        )
        _check_option_run(capsys, "options: ride_response", argv, d, ride.main, "ride_response")
    finally:
        shutil.rmtree(d)

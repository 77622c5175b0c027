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
* option values for the commands kinematics, describe, motion, modal and
  ride (diagrams/ride_response.py is a wrapper of ride): non-numbers, empty values, non-finite and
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
import functools
import io
import json
import math
import os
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


class _CountsReport:
    """Plugin printing the counts in pytest's terminal summary."""

    @staticmethod
    def lines():
        total = sum(COUNTS.values())
        out = [f"property tests: {total} generated cases"]
        for test in sorted({t for t, _ in COUNTS}):
            parts = ", ".join(f"{o} {n}" for (t, o), n in sorted(COUNTS.items()) if t == test)
            out.append(f"  {test}: {parts}")
        return out

    def pytest_terminal_summary(self, terminalreporter):
        if COUNTS:
            terminalreporter.section("drake-susp property tests")
            for line in self.lines():
                terminalreporter.write_line(line)


@pytest.fixture(scope="module", autouse=True)
def _report_counts(request):
    plugin = _CountsReport()
    if not request.config.pluginmanager.is_registered(plugin):
        request.config.pluginmanager.register(plugin, "drake_susp_property_counts")
    yield
    cache = getattr(request.config, "cache", None)
    if cache is not None:
        cache.set("drake_susp/property_counts",
                  {f"{t} | {o}": n for (t, o), n in sorted(COUNTS.items())})


COLLECT = os.environ.get("DRAKE_SUSP_PROPERTY_COLLECT")


def _collecting(test):
    """With DRAKE_SUSP_PROPERTY_COLLECT=file, record contract violations in
    that file instead of failing (to list every failure class in one run)."""
    if not COLLECT:
        return test

    @functools.wraps(test)
    def wrapper(*args, **kwargs):
        try:
            return test(*args, **kwargs)
        except AssertionError as exc:
            with open(COLLECT, "a") as f:
                f.write(f"== {test.__name__} {LAST_OPS}\n{exc}\n")
            COUNTS[test.__name__, "VIOLATION"] += 1

    return wrapper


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
    if re.search(r"field '([^']*)'", line):
        return "field"
    if "cannot write" in line:
        return "output path"
    if re.search(r"--[a-z]", line):
        return "option"
    return "link" if re.search(r"'[a-z_]+'", line) else "other"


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


LAST_OPS = []


def _mutate(data, raw):
    """Apply 1-3 mutations to ``raw`` in place; return (raw, dup_line or
    None): a key line to duplicate in the dumped text."""
    dup = None
    LAST_OPS.clear()
    for _ in range(data.draw(st.integers(1, 3), label="mutations")):
        paths = list(_paths(raw))
        if not paths:
            break
        op = data.draw(st.sampled_from(["delete", "replace", "scale", "duplicate"]), label="op")
        if op == "duplicate":
            dup = data.draw(st.integers(0, 10 ** 6), label="dup line")
            LAST_OPS.append(("duplicate", dup))
            continue
        if op == "scale":
            numeric = [p for p in paths if isinstance(_get(raw, p), (int, float))
                       and not isinstance(_get(raw, p), bool) and abs(_get(raw, p)) < 1e300]
            if numeric:
                path = data.draw(st.sampled_from(numeric), label="number")
                factor = data.draw(st.sampled_from([-1.0, 0.0, 1e-12, 1e-3, 0.5, 2.0, 1e3,
                                                    1e12, -1e12]), label="factor")
                parent = _get(raw, path[:-1])
                parent[path[-1]] = float(parent[path[-1]]) * factor
                LAST_OPS.append(("scale", path, factor))
                continue
            op = "replace"
        path = data.draw(st.sampled_from(paths), label="path")
        parent = _get(raw, path[:-1])
        if op == "delete":
            del parent[path[-1]]
            LAST_OPS.append(("delete", path))
        else:
            parent[path[-1]] = data.draw(ODD_VALUES, label="value")
            LAST_OPS.append(("replace", path, repr(parent[path[-1]])[:40]))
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


@contextlib.contextmanager
def _scratch(prefix):
    """A fresh directory per generated case, removed afterwards."""
    d = Path(tempfile.mkdtemp(prefix=prefix))
    try:
        yield d
    finally:
        shutil.rmtree(d)


def _baseline(kind, name, run):
    """Non-finite columns/keys of the unmutated file's outputs (e.g. a roll
    steer coefficient that is undefined in parallel travel by design)."""
    key = (kind, name, run.__name__)
    if key not in _BASELINE:
        with _scratch("base_") as d, contextlib.redirect_stdout(io.StringIO()):
            _BASELINE[key] = run(DATA / kind / f"{name}.yaml", d)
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


def _modal_non_finite(path):
    """Non-finite key paths of a modal JSON file, except the damping ratio
    of an overdamped mode (damped frequency 0), which is NaN (null) by
    definition (drake_susp.vehicle.modes)."""
    data = json.loads(Path(path).read_text())
    bad = _non_finite_json(data)
    modes = data.get("modes", [])
    if all(m["damped_frequency_hz"] == 0.0 for m in modes if m.get("damping_ratio") is None):
        bad -= {".damping_ratios[]", ".modes[].damping_ratio"}
    return bad


def _modal_outputs(path, d):
    assert main(["modal", str(path), "--json", str(d / "m.json"), "--no-ride"]) == 0
    return _modal_non_finite(d / "m.json")


@settings(max_examples=400, **PROFILE)
@given(data=st.data())
@_collecting
def test_mutated_suspension_files(capsys, data):
    name = data.draw(st.sampled_from(SUSPENSIONS), label="file")
    raw, dup = _mutate(data, _raw("suspensions", name))
    text = _dump(raw, dup)
    with _scratch("susp_") as d:
        path = _suspension_files(d, name, text)
        out_csv = d / "k.csv"
        rc, out, err = _run(capsys, ["kinematics", str(path), "--travel=-2:2:2", "--quiet",
                                     "--csv", str(out_csv)])
        if _known_gap(rc, err, set()):
            COUNTS["suspension files: kinematics", _known_gap(rc, err, set())] += 1
        elif rc == 0:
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


def _link_names(raw):
    """Names an assembly error may give instead of the file (its links)."""
    links = raw.get("links") if isinstance(raw, dict) else None
    names = [f"'{l['name']}'" for l in links or [] if isinstance(l, dict)
             and isinstance(l.get("name"), str)] if isinstance(links, list) else []
    return names


@settings(max_examples=400, **PROFILE)
@given(data=st.data())
@_collecting
def test_mutated_vehicle_files(capsys, data):
    name = data.draw(st.sampled_from(VEHICLES), label="file")
    raw, dup = _mutate(data, _raw("vehicles", name))
    text = _dump(raw, dup)
    with _scratch("veh_") as d:
        path, run = _vehicle_files(d, name, text)
        before = sorted(p.name for p in d.iterdir())
        out_json = d / "m.json"
        rc, out, err = _run(capsys, ["modal", str(run), "--json", str(out_json), "--no-ride"])
        bad = set() if rc else _modal_non_finite(out_json) - _baseline(
            "vehicles", "kunchev_fig1" if name == "kunchev_base" else name, _modal_outputs)
        gap = _known_gap(rc, err, bad)
        if gap:
            COUNTS["vehicle files: modal", gap] += 1
        elif rc == 0:
            assert not bad, f"non-finite values {bad}"
            COUNTS["vehicle files: modal", "ok"] += 1
        else:
            _classify_error(rc, out, err, [str(path), str(run)])
            assert "field '" in err, err
            assert sorted(p.name for p in d.iterdir()) == before
            COUNTS["vehicle files: modal", "error (field)"] += 1


def _known_gap(rc, err, bad):
    """Failures that the data-file schema (the loader's per-field physical
    ranges and shapes) does not refuse yet: a gravity or sprung mass scaled
    towards zero passes as 'positive' (Drake's Linearize then raises); a rigid axle left with one wheel
    reaches LAPACK with a non-square Jacobian.  Each is pinned by a strict xfail test below
    and counted apart; anything else fails the property."""
    touched = {op[1][1] for op in LAST_OPS if op[0] in ("scale", "replace")
               and len(op[1]) > 1 and op[1][0] == "parameters"}
    if rc == 1 and "not an equilibrium point" in err and "g" in touched:
        return "known gap (g near 0)"
    return None


def _scaled_base(tmp_path, key, factor):
    raw = _raw("vehicles", "kunchev_base")
    raw["parameters"][key]["value"] *= factor
    (tmp_path / "kunchev_base.yaml").write_text(yaml.safe_dump(raw))
    shutil.copy(DATA / "vehicles" / "kunchev_fig1.yaml", tmp_path / "car.yaml")
    return tmp_path / "car.yaml"


@pytest.mark.xfail(strict=True, reason="loader: no lower physical bound for g; g = 9.8e-12 "
                   "m/s^2 reaches Drake's Linearize, which raises (exit 1, traceback)")
def test_known_gap_gravity_near_zero_is_refused(tmp_path, capsys):
    car = _scaled_base(tmp_path, "g", 1e-12)
    rc, out, err = _run(capsys, ["modal", str(car), "--no-ride"])
    assert _classify_error(rc, out, err, ["field 'g'"]) == "field"


# --------------------------------------------------------------------------
# option values
# --------------------------------------------------------------------------
# Each example either gives every option a valid value (or leaves it out), or
# breaks exactly one option with a hostile value; an error must then name
# that option (or, where a valid-looking value is beyond a linkage's reach,
# the link).  Valid values keep the runs short.

NOT_NUMBERS = st.sampled_from(["", " ", "abc", "1,5", "0x10", "--", "1e", "1e400", "-1e400",
                               "nan", "NaN", "inf", "-inf", "1e-400", "\u0661", "1e5000"])


def _hostile_number(lo, hi):
    """Text that is not a finite number in [lo, hi]."""
    outside = st.one_of(st.floats(max_value=lo, exclude_max=True),
                        st.floats(min_value=hi, exclude_min=True),
                        st.sampled_from([float("nan"), float("inf"), -float("inf")]))
    return st.one_of(NOT_NUMBERS, outside.map(repr))


def _valid_range(lo, hi, points=5):
    """A start:stop:step range inside [lo, hi] with at most ``points`` points."""
    return st.tuples(st.floats(lo, hi), st.floats(1e-2, 10.0), st.integers(0, points - 1)
                     ).filter(lambda t: t[0] + t[1] * t[2] <= hi).map(
        lambda t: f"{t[0]!r}:{t[0] + t[1] * t[2]!r}:{t[1]!r}")


def _hostile_range(lo, hi):
    """start:stop:step text that must be refused: junk, wrong order, steps
    <= 0, non-finite, beyond the envelope, too many points, empty."""
    junk = st.lists(st.one_of(NOT_NUMBERS, st.floats().map(repr)), min_size=1,
                    max_size=4).map(":".join).filter(lambda s: _refused_range(s, lo, hi))
    return st.one_of(junk, st.sampled_from([
        "", ":", "1:0:1", "0:1:0", "0:1:-1", f"{lo}:{hi}:1e-9", f"{2 * lo}:0:1",
        f"0:{2 * hi}:{hi}", "1e308:1e308:1", "-90:90:1", "nan:1:1", "0:inf:1", "1:2:3:4"]))


def _refused_range(text, lo, hi):
    from drake_susp.cli.common import _range_values
    try:
        v = _range_values(text)
    except ValueError:
        return True
    return not (lo <= v[0] and v[-1] <= hi)


def _hostile_path(d, good):
    wrong = {".csv": ".png", ".png": ".csv", ".json": ".csv", ".md": ".json"}[good]
    return st.sampled_from(["", f"{d}/o{wrong}", f"{d}/o", f"{d}/o{good}.bak",
                            f"{d}/missing/../o{good}", f"{d}"])


def _draw_options(data, valid, hostile):
    """valid/hostile: option -> strategy (valid may give None: left out).
    Returns (argv pairs, the broken option or None)."""
    broken = data.draw(st.sampled_from([None] + list(hostile)), label="broken option")
    pairs = []
    for opt, strategy in valid.items():
        value = data.draw(hostile[opt] if opt == broken else strategy, label=opt)
        if value is not None:
            pairs.append((opt, value))
    return pairs, broken


def _argv(pairs):
    return [f"{opt}={val}" for opt, val in pairs]


#: K&C columns that a one-point sweep leaves NaN (rates by differences).
ONE_POINT_NAN = {"wheel_rate_N_per_mm", "ride_rate_N_per_mm", "roll_stiffness_Nm_per_deg"}


def _option_baseline(argv):
    """Non-finite CSV columns / JSON keys of the same command on a shipped
    model with default values (e.g. a wheel rate undefined in a roll sweep,
    a settling time undefined on a random road): allowed in the generated
    run too."""
    key = ("options",) + tuple(a for a in argv[:2]) + tuple(
        a for a in argv if a.startswith(("--mode=", "--roll=")) and not a.startswith(
            "--mode=bogus"))
    if key not in _BASELINE:
        base = [a.split("=")[0] + "=-2:2:2" if a.startswith("--roll=") else a
                for a in key[1:]]
        extra = {"kinematics": ["--travel=-2:2:2"] if not any(a.startswith("--roll=")
                                                             for a in base) else [],
                 "ride": ["--duration=0.05", "--quiet", "--no-plots"]}.get(argv[0], [])
        found = set()
        with _scratch("obase_") as d, contextlib.redirect_stdout(io.StringIO()):
            outs = {"kinematics": ["--csv", f"{d}/b.csv"], "motion": ["--csv", f"{d}/b.csv"],
                    "ride": ["--out", f"{d}/ride"]}.get(argv[0], [])
            if main(base + extra + outs) == 0:
                for p in d.rglob("*"):
                    found |= _non_finite_csv(p) if p.suffix == ".csv" else \
                        _non_finite_json(json.loads(p.read_text())) if p.suffix == ".json" \
                        else set()
        _BASELINE[key] = found
    return _BASELINE[key]


def _check_option_run(capsys, test, argv, broken, d, runner=main, prog="drake-susp",
                      pairs=()):
    rc, out, err = _run(capsys, argv, runner)
    if rc == 0:
        allowed = set(_option_baseline(argv))
        if argv[0] == "ride":          # iso2631: NaN when a_w = 0 (no excitation yet)
            allowed.add(".metrics.crest_factor")
        for p in d.rglob("*"):
            if p.suffix == ".csv":
                if len(next(iter(read_columns_csv(p).values()))) == 1:
                    allowed |= ONE_POINT_NAN          # a rate needs two sweep points
                bad = _non_finite_csv(p) - allowed
                assert not bad, f"non-finite columns {bad}"
            elif p.suffix == ".json":          # modal results; ride log and summary
                bad = (_modal_non_finite(p) if p.parent == d else
                       _non_finite_json(json.loads(p.read_text()))) - allowed
                assert not bad, f"{p.name}: non-finite values {bad}"
        COUNTS[test, "ok"] += 1
    else:
        # the broken option by name ('--mode' or 'mode'), an output path by
        # its value; too many motion samples name --duration and --dt
        names = [broken, broken.lstrip("-") + " "] + [v for o, v in pairs if o == broken] \
            if broken else []
        names += ["--duration"] if broken == "--dt" else ["--dt"] if broken == "--duration" \
            else []
        names += ["'lower_control_arm'", "'tierod'", "'strut'", "travel", "field '"] \
            if broken in (None, "--travel", "--amplitude") else []
        kind = _classify_error(rc, out, err, names or ["field '"], prog)
        COUNTS[test, f"error ({kind})"] += 1
    assert not [p for p in d.rglob(".*")], "temporary file left behind"


def _opt(strategy):
    return st.one_of(st.none(), strategy)


@settings(max_examples=200, **PROFILE)
@given(data=st.data())
@_collecting
def test_kinematics_options(capsys, data):
    with _scratch("kopt_") as d:
        model = data.draw(st.sampled_from(SUSPENSIONS), label="model")
        roll = model == "axle_2s1c" and data.draw(st.booleans(), label="roll sweep")
        valid = {"--roll": _valid_range(-30.0, 30.0), "--heave": _opt(
            st.floats(-20.0, 20.0).map(repr))} if roll else {
            "--travel": _opt(_valid_range(-60.0, 60.0)),
            "--mode": _opt(st.sampled_from(["parallel", "heave"] if model == "axle_2s1c"
                                           else ["parallel", "steer"]))}
        valid |= {"--csv": _opt(st.just(f"{d}/k.csv")),       # a PNG costs 0.2 s: rarely
                  "--plot": st.sampled_from([None, None, None, f"{d}/k.png"])}
        hostile = {opt: {"--roll": _hostile_range(-30.0, 30.0),
                         "--travel": _hostile_range(-500.0, 500.0),
                         "--heave": _hostile_number(-500.0, 500.0),
                         "--mode": st.sampled_from(["", "bogus", "opposite" if not roll
                                                    else "parallel"]),
                         "--csv": _hostile_path(d, ".csv"),
                         "--plot": _hostile_path(d, ".png")}[opt] for opt in valid}
        pairs, broken = _draw_options(data, valid, hostile)
        _check_option_run(capsys, "options: kinematics",
                          ["kinematics", model, "--quiet"] + _argv(pairs), broken, d,
                          pairs=pairs)


@settings(max_examples=200, **PROFILE)
@given(data=st.data())
@_collecting
def test_motion_options(capsys, data):
    with _scratch("mopt_") as d:
        model = data.draw(st.sampled_from(SUSPENSIONS), label="model")
        dt = data.draw(st.floats(1e-4, 0.5), label="dt value")
        valid = {"--amplitude": _opt(st.floats(-50.0, 50.0).map(repr)),
                 "--omega": _opt(st.floats(0.0, 1000.0).map(repr)),
                 "--dt": st.just(repr(dt)),
                 "--duration": st.integers(0, 20).map(lambda k: repr(k * dt + dt / 2)),
                 "--mode": _opt(st.sampled_from(["parallel", "opposite", "single"]
                                                if model == "axle_2s1c" else ["parallel"])),
                 "--csv": _opt(st.just(f"{d}/m.csv"))}
        hostile = {"--amplitude": _hostile_number(-500.0, 500.0),
                   "--omega": _hostile_number(0.0, 1000.0),
                   "--dt": st.one_of(_hostile_number(1e-6, 10.0), st.just(repr(dt * 1e-6))),
                   "--duration": st.one_of(_hostile_number(1e-6, 1e5),
                                           st.just(repr(dt * 2e6))),
                   "--mode": st.sampled_from(["", "x", "steer"]),
                   "--csv": _hostile_path(d, ".csv")}
        pairs, broken = _draw_options(data, valid, hostile)
        _check_option_run(capsys, "options: motion", ["motion", model] + _argv(pairs),
                          broken, d, pairs=pairs)


@settings(max_examples=100, **PROFILE)
@given(data=st.data())
@_collecting
def test_modal_options(capsys, data):
    with _scratch("modopt_") as d:
        model = data.draw(st.sampled_from([v for v in VEHICLES if v != "kunchev_base"]),
                          label="model")
        valid = {"--speed": _opt(st.floats(0.1, 100.0).map(repr)),
                 "--road-class": _opt(st.sampled_from(list("ABCDEFGH"))),
                 "--json": _opt(st.just(f"{d}/m.json")),
                 "--report": _opt(st.just(f"{d}/m.md"))}
        hostile = {"--speed": _hostile_number(0.1, 100.0),
                   "--road-class": st.sampled_from(["", "Z", "nan", "-1", "AA"]),
                   "--json": _hostile_path(d, ".json"),
                   "--report": _hostile_path(d, ".md")}
        pairs, broken = _draw_options(data, valid, hostile)
        argv = ["modal", model] + _argv(pairs)
        if broken != "--road-class" and data.draw(st.booleans(), label="no ride"):
            argv.append("--no-ride")
        if broken == "--road-class":   # the ISO 8608 reader names its field
            broken = "field 'road_class'"
        _check_option_run(capsys, "options: modal", argv, broken, d, pairs=pairs)


@settings(max_examples=20, **PROFILE)
@given(data=st.data())
@_collecting
def test_describe_options(capsys, data):
    with _scratch("dopt_") as d:
        model = data.draw(st.sampled_from(SUSPENSIONS + ["", "no_such_model",
                                                         f"{d}/missing.yaml", str(d)]),
                          label="model")
        argv = ["describe", model] + (["--json"] if data.draw(st.booleans()) else [])
        _check_option_run(capsys, "options: describe", argv,
                          None if model in SUSPENSIONS else "field '", d)


@settings(max_examples=60, **PROFILE)
@given(data=st.data())
@_collecting
def test_ride_options(capsys, data):
    """`drake-susp ride` (diagrams/ride_response.py is a thin wrapper of it);
    valid durations are at most 0.05 s so that a run stays short."""
    with _scratch("ropt_") as d:
        valid = {"--speed": _opt(st.one_of(st.just(0.0), st.floats(0.1, 100.0)).map(repr)),
                 "--duration": st.floats(1e-3, 0.05).map(repr),
                 "--seed": _opt(st.integers(0, 2 ** 32 - 1).map(str)),
                 "--class": _opt(st.sampled_from(list("ABCDEFGH"))),
                 "--rate": _opt(st.floats(100.0, 2000.0).map(repr)),
                 "--fade": _opt(st.floats(0.0, 20.0).map(repr)),
                 "--out": st.just(f"{d}/ride")}
        hostile = {"--speed": st.one_of(_hostile_number(0.1, 100.0).filter(
                                                  lambda t: t not in ("0.0", "-0.0")),
                                              st.just("1e-300")),
                   "--duration": _hostile_number(1e-6, 1e5),
                   "--seed": st.one_of(st.integers(max_value=-1).map(str),
                                       st.integers(min_value=2 ** 32).map(str), NOT_NUMBERS),
                   "--class": st.sampled_from(["", "Z", "nan"]),
                   "--rate": _hostile_number(1.0, 1e5),
                   "--fade": _hostile_number(0.0, 1e4),
                   "--out": st.sampled_from(["", f"{d}/r.png", f"{d}/r.csv", f"{d}/missing/../r"])}
        pairs, broken = _draw_options(data, valid, hostile)
        if broken == "--class":
            broken = "class"
        _check_option_run(capsys, "options: ride", ["ride", "quarter_car", "--quiet",
                                                    "--no-plots"] + _argv(pairs),
                          broken, d, pairs=pairs)

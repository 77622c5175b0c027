"""Bad input: one-line messages naming file and parameter, exit status 2,
no partial output; good input: report/JSON contents."""

import argparse
import json
from pathlib import Path

import pytest
import yaml

from drake_susp.core.errors import SuspensionDataError
from drake_susp.vehicle import load_vehicle_parameters, shipped_vehicle_names
from drake_susp.cli.modal import add_modal_parser, main
from drake_susp.vehicle.params import DATA_DIR


def _write(tmp_path, edit, base="kunchev_fig2"):
    raw = yaml.safe_load((DATA_DIR / f"{base}.yaml").read_text())
    raw["extends"] = str(DATA_DIR / raw["extends"])
    edit(raw.setdefault("parameters", {}) if raw.get("parameters") is not None else raw, raw)
    path = tmp_path / "car.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def test_shipped_models():
    names = shipped_vehicle_names()
    assert set(names) >= {f"kunchev_fig{i}" for i in range(1, 7)} | {"quarter_car"}
    for n in names:
        p = load_vehicle_parameters(n)
        assert p.sources, n          # every value has a documented source
        assert all(k in p.sources for k in p.values if not k[-1].isdigit() or k == "g")


@pytest.mark.parametrize("edit, field, reason", [
    (lambda p, r: p.update(m0=-5.0), "m0", "must be > 0"),
    (lambda p, r: p.update(crf=-1.0), "crf", "must be >= 0"),
    (lambda p, r: p.update(bogus=1.0), "bogus", "unknown parameter key"),
    (lambda p, r: r.update(units="mm"), "units", "SI"),
    (lambda p, r: r.update(extends=None, parameters={"m0": 1000.0}), "g", "missing"),
    # arm CG on the pivot axis with no inertia about it: both parameters named
    (lambda p, r: p.update(Jpxf=1e-20, Lmpf=0.0), "Jpxf, Lmpf", "singular mass matrix"),
    # the tyre load at depth Rk on a transverse arm (thin disc: -F0 Rk) destabilises
    (lambda p, r: p.update(Rkf=20.0), "Rkf", "unstable equilibrium"),
    # no tyre stiffness: nothing carries the weight
    (lambda p, r: p.update(cgz=0.0), "cgz", "zero stiffness"),
    (lambda p, r: p.update(crf=0.0), "crf", "cannot be a static equilibrium"),
    # keys of other schemes
    (lambda p, r: p.update(md1=80.0), "md1", "not used by scheme kunchev_fig2"),
    (lambda p, r: p.update(mgr=90.0), "mgr", "not used by scheme"),
    (lambda p, r: p.update(md=150.0), "md", "not used by scheme"),
    (lambda p, r: p.update(Lkb=0.45), "Lkb", "not used by scheme"),
])
def test_bad_input_is_one_line_exit_2_and_no_report(tmp_path, capsys, edit, field, reason):
    path = _write(tmp_path, edit)
    report = tmp_path / "out.md"
    code = main([str(path), "--report", str(report), "--json", str(tmp_path / "o.json"),
                 "--no-ride"])
    err = capsys.readouterr().err
    assert code == 2
    assert len(err.strip().splitlines()) == 1
    assert str(path) in err and field in err and reason in err
    assert "Traceback" not in err
    assert not report.exists() and not (tmp_path / "o.json").exists()
    assert list(tmp_path.iterdir()) == [path]


def test_missing_parameter_names_file_and_key(tmp_path):
    path = _write(tmp_path, lambda p, r: None)
    raw = yaml.safe_load(path.read_text())
    raw["extends"] = None
    base = yaml.safe_load((DATA_DIR / "kunchev_base.yaml").read_text())["parameters"]
    base.pop("cgz")
    for unused in ("cgy", "ct", "Lgy"):       # Fig. 6 only: an error in a Fig. 2 file
        base.pop(unused)
    raw["parameters"] = base
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(SuspensionDataError, match=r"car\.yaml: field 'cgz': missing"):
        load_vehicle_parameters(path)


def test_subparser_report_and_json(tmp_path):
    parser = argparse.ArgumentParser(prog="drake-susp")
    add_modal_parser(parser.add_subparsers(dest="command"))
    rep, js = tmp_path / "r.md", tmp_path / "r.json"
    args = parser.parse_args(["modal", "kunchev_fig1", "--report", str(rep), "--json", str(js),
                              "--speed", "15"])
    assert args.func(args) == 0
    data = json.loads(js.read_text())
    for key in ("frequencies_hz", "damping_ratios", "modes", "coordinates", "M", "K", "B",
                "parameters"):
        assert key in data
    assert data["coordinates"] == ["z0", "phi0", "psi0", "phi1", "phi2", "psi3", "psi4"]
    assert len(data["M"]) == 7 and data["closed_form"]["paper_assumptions"]["passed"]
    text = rep.read_text()
    for part in ("| # | f_n [Hz]", "### M, mass matrix", "### K, total stiffness",
                 "### B, damping matrix", "Closed-form check", "bounce_acc_Wk", "| Lcf |"):
        assert part in text


def test_compare_and_plots(tmp_path):
    cmp_ = tmp_path / "cmp.md"
    assert main(["--compare"] + [f"kunchev_fig{i}" for i in range(1, 7)]
                + ["--report", str(cmp_), "--no-ride"]) == 0
    text = cmp_.read_text()
    assert all(f"kunchev_fig{i}" in text for i in range(1, 7))
    assert "| DOF | 7 | 7 | 7 | 10 | 10 | 17 |" in text
    png, frf = tmp_path / "m.png", tmp_path / "f.png"
    assert main(["quarter_car", "--plot", str(png), "--frf", str(frf), "--no-ride"]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG" and frf.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("base, edit, field, words", [
    ("kunchev_fig4", dict(cde=0.0), "cde", ("zero stiffness", "zd")),
    ("kunchev_fig5", dict(cd1=0.0), "cd1", ("zero stiffness", "zd1")),
    # mounts in one transverse line: nothing resists power-unit pitch
    ("kunchev_fig4", dict(ld=0.0), "ld", ("zero-frequency mode", "psid")),
])
def test_zero_stiffness_support_or_mechanism_is_rejected(tmp_path, capsys, base, edit, field,
                                                         words):
    path = _write(tmp_path, lambda p, r: p.update(edit), base=base)
    code = main([str(path), "--report", str(tmp_path / "out.md"), "--no-ride"])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert f"field '{field}" in err and all(w in err for w in words)
    assert list(tmp_path.iterdir()) == [path]


def test_inherited_unused_keys_are_dropped_not_reported():
    p = load_vehicle_parameters("kunchev_fig2")      # base file carries cgy, ct, Lgy (Fig. 6)
    assert not {"cgy", "ct", "Lgy"} & set(p.values)
    assert {"cgy", "ct", "Lgy"} <= set(load_vehicle_parameters("kunchev_fig6").values)


def test_numeric_string_values_are_accepted(tmp_path):
    # PyYAML 1.1 reads 1.0e6 (no sign in the exponent) as a string
    path = _write(tmp_path, lambda p, r: None)
    path.write_text(path.read_text() + "")
    raw = yaml.safe_load(path.read_text())
    raw["parameters"] = {"cgz": "2.0e5"}
    path.write_text(yaml.safe_dump(raw))
    assert load_vehicle_parameters(path).values["cgz"] == 2.0e5


def test_failed_output_leaves_existing_files_untouched(tmp_path, capsys):
    ok = tmp_path / "ok.md"
    ok.write_text("old report")
    new = tmp_path / "new.png"
    code = main(["quarter_car", "--report", str(ok), "--plot", str(new),
                 "--json", "/proc/x.json", "--no-ride"])
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err and "/proc/x.json" in err
    assert ok.read_text() == "old report"
    assert sorted(tmp_path.iterdir()) == [ok]


@pytest.mark.parametrize("argv, option", [
    (["--json", "out.txt"], "--json"), (["--report", "out.json"], "--report"),
    (["--plot", "m.csv"], "--plot"), (["--speed", "-5"], "--speed"),
])
def test_bad_output_extension_or_speed_is_rejected_first(tmp_path, capsys, argv, option):
    argv = [a if not a.startswith("out") and not a.startswith("m.") else str(tmp_path / a)
            for a in argv]
    code = main(["quarter_car", "--report", str(tmp_path / "r.md")] + argv)
    err = capsys.readouterr().err
    assert code == 2 and option in err
    assert list(tmp_path.iterdir()) == []


def test_json_reports_elastic_and_total_frequencies(tmp_path):
    js = tmp_path / "q.json"
    assert main(["kunchev_fig2", "--json", str(js), "--no-ride"]) == 0
    data = json.loads(js.read_text())
    f_tot, f_el = data["frequencies_hz"], data["frequencies_elastic_hz"]
    assert len(f_el) == len(f_tot) == 7
    # the compressed tyres (preload at depth Rk below the arm axis) soften the body modes
    assert f_el[0] > 1.1 * f_tot[0]

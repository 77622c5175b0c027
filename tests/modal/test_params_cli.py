"""Bad input: one-line messages naming file and parameter, exit status 2,
no partial output; good input: report/JSON contents."""

import argparse
import json
from pathlib import Path

import pytest
import yaml

from drake_susp.errors import SuspensionDataError
from drake_susp.modal import load_vehicle_parameters, shipped_vehicle_names
from drake_susp.modal.cli import add_modal_parser, main
from drake_susp.modal.params import DATA_DIR


def _write(tmp_path, edit, base="kunchev_fig2"):
    raw = yaml.safe_load((DATA_DIR / f"{base}.yaml").read_text())
    raw["base"] = str(DATA_DIR / raw["base"])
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
    (lambda p, r: r.update(base=None, parameters={"m0": 1000.0}), "g", "missing"),
    (lambda p, r: p.update(Jpxf=1e-20, Lmpf=0.0), "phi", "singular mass matrix"),
    (lambda p, r: p.update(Lgz=0.001), "", "unstable equilibrium"),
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
    raw["base"] = None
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

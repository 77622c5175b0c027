"""`drake-susp simulate`: outputs, reload, metrics and bad input."""

import json

import numpy as np
import pytest

from drake_susp.cli.main import main
from drake_susp.dynamics.log import LoadSimulationLog


def test_simulate_writes_and_reloads(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["simulate", "macpherson_405", "--road", "bump:height_mm=30:length_m=0.5",
                 "--speed", "5", "--duration", "1.0", "--out", str(out), "--quiet"]) == 0
    for name in ("log.csv", "log.json", "summary.json", "response.png"):
        assert (out / name).is_file(), name
    log = LoadSimulationLog(out)
    summary = json.loads((out / "summary.json").read_text())
    assert log.t_s.size == 1001 and log.dt_s == pytest.approx(1e-3)
    assert summary["peak_tyre_force_N"] == pytest.approx(np.max(log["tyre_force_N"]), rel=1e-8)
    # The bump passes the wheel: road up by 30 mm, then back to flat.
    assert np.max(log["road_z_m"]) == pytest.approx(0.030, rel=1e-6)
    assert summary["max_constraint_drift_m"] < 1e-5
    assert "peak body bounce" in capsys.readouterr().out


def test_simulate_html(tmp_path):
    out = tmp_path / "anim"
    assert main(["simulate", "five_link", "--duration", "0.2", "--out", str(out), "--html",
                 "--quiet", "--drop-mm", "10"]) == 0
    text = (out / "animation.html").read_text()
    assert "<html" in text.lower() and len(text) > 10000


@pytest.mark.parametrize("argv, words", [
    (["--dt", "0.05"], "tyre radial stiffness"),
    (["--road", "sine:amplitude=3"], "amplitude"),
    (["--road", "cobbles"], "cobbles"),
    (["--speed", "-1"], "--speed"),
    (["--duration", "0"], "--duration"),
])
def test_simulate_bad_input(tmp_path, capsys, argv, words):
    out = tmp_path / "never"
    code = main(["simulate", "five_link", "--duration", "0.2", "--out", str(out), "--quiet"]
                + argv)
    err = capsys.readouterr().err
    assert code == 2 and words in err and "Traceback" not in err
    assert not out.exists()


def test_simulate_unwritable_out(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert main(["simulate", "five_link", "--duration", "0.1", "--out", str(blocker),
                 "--quiet"]) == 2
    assert "not a directory" in capsys.readouterr().err

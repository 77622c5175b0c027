"""`drake-susp ride`: outputs, reload, bad input (exit 2, one line, nothing written)."""

import json

import numpy as np
import pytest

from drake_susp.cli.main import main
from drake_susp.dynamics.log import LoadSimulationLog


def test_ride_writes_a_reloadable_uniform_log(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["ride", "quarter_car", "--class", "C", "--speed", "20", "--duration", "1",
                 "--out", str(out), "--quiet"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["log.csv", "log.json", "ride.png",
                                                      "summary.json"]
    log = LoadSimulationLog(out)
    assert np.allclose(np.diff(log.t_s), 1e-3, atol=1e-12) and log.t_s[-1] == pytest.approx(1.0)
    for col in ("bounce_acc_mps2", "tyre_load_W_N", "tyre_force_W_N", "travel_W_m",
                "road_z_W_m"):
        assert col in log.columns
    # every wheel starts on flat road from the static pose
    assert abs(log["road_z_W_m"][0]) < 1e-15 and abs(log["bounce_acc_mps2"][0]) < 1e-9
    summary = json.loads((out / "summary.json").read_text())
    assert summary["metrics"]["a_w_mps2"] > 0 and summary["psd_a_w_mps2"] > 0
    assert log.metadata["road"]["road_class"] == "C"
    assert len(log.metadata["data_file_sha256"]) == 64
    assert "Wk a_w" in capsys.readouterr().out


@pytest.mark.parametrize("argv, word", [
    (["--speed", "-3"], "--speed"), (["--duration", "-1"], "--duration"),
    (["--road", "cobbles"], "cobbles"), (["--road", "bump:width_m=1"], "width_m"),
    (["--class", "Q"], "class"), (["--rate", "0"], "--rate")])
def test_bad_input_exit_2_nothing_written(tmp_path, capsys, argv, word):
    out = tmp_path / "run"
    code = main(["ride", "quarter_car", "--duration", "0.2", "--out", str(out), "--quiet"]
                + argv)
    err = capsys.readouterr().err.strip()
    assert code == 2 and word in err and len(err.splitlines()) == 1
    assert not out.exists()


def test_unwritable_output_folder(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("keep")
    code = main(["ride", "quarter_car", "--duration", "0.2", "--out", str(blocker / "sub"),
                 "--quiet", "--no-plots"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and "file" in err and len(err.splitlines()) == 1
    assert blocker.read_text() == "keep"


def test_same_seed_same_log_bytes(tmp_path):
    runs = []
    for k in range(2):
        out = tmp_path / f"run{k}"
        assert main(["ride", "quarter_car", "--seed", "4", "--duration", "0.5", "--out",
                     str(out), "--quiet", "--no-plots"]) == 0
        runs.append((out / "log.csv").read_bytes())
    assert runs[0] == runs[1]
    meta = [json.loads((tmp_path / f"run{k}" / "log.json").read_text()) for k in range(2)]
    for m in meta:
        m.pop("wall_time_s")
    assert meta[0] == meta[1]

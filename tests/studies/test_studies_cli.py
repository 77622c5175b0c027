"""drake-susp sensitivity / optimise / doe from the command line."""

import csv

import numpy as np
import pytest

from drake_susp.cli.main import main


def _fails(capsys, argv, match):
    rc = main(argv)
    out, err = capsys.readouterr()
    assert rc == 2, (out, err)
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert match in err, err
    return err


def test_sensitivity_csv_and_plot(tmp_path, capsys):
    out, fig = tmp_path / "s.csv", tmp_path / "s.png"
    rc = main(["sensitivity", "five_link", "--metric", "bump_steer_deg_per_mm", "--at", "0",
               "--travel", "-40:40:10", "--csv", str(out), "--plot", str(fig)])
    assert rc == 0
    rows = list(csv.DictReader(out.open()))
    assert {r["metric"] for r in rows} == {"bump_steer_deg_per_mm"}
    assert {float(r["travel_mm"]) for r in rows} == {0.0}
    assert len(rows) == 14 * 3 + 5 + 1               # hardpoint axes, rod lengths, radius
    assert {r["unit"] for r in rows} == {"(deg/mm)/mm"}
    assert fig.stat().st_size > 1000
    # the wheel centre's height is the travel reference: moving it moves
    # the whole sweep with it, but not bump steer at the design point
    top = capsys.readouterr().out
    assert "most influential on bump_steer_deg_per_mm" in top


def test_sensitivity_bad_input(tmp_path, capsys):
    _fails(capsys, ["sensitivity", "five_link", "--vary", "nope.x"], "unknown hardpoint 'nope'")
    _fails(capsys, ["sensitivity", "five_link", "--metric", "nope", "--travel", "0:10:10"],
           "unknown K&C column 'nope'")
    out = tmp_path / "s.csv"
    _fails(capsys, ["sensitivity", "five_link", "--metric", "nope", "--travel", "0:10:10",
                    "--csv", str(out)], "unknown K&C column")
    assert not out.exists() and list(tmp_path.iterdir()) == []

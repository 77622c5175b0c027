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


LAMAT_VARY = [f"{p}.{a}=-20:20" for p in ("upper_front_chassis", "upper_back_chassis",
                                           "lateral_chassis", "trailing_chassis",
                                           "tierod_chassis") for a in "xyz"]


def test_optimise_lamat_bump_steer(tmp_path, capsys):
    """Lamat's problem: the five chassis points within ±20 mm, bump steer
    over ±80 mm minimised, the camber-gain curve within 10 % of the
    baseline's; the written variant file re-swept by the plant route gives
    the optimiser's objective."""
    import json
    out = tmp_path / "opt"
    argv = ["optimise", "five_link", "--objective", "toe_rms:1",
            "--constraint", "camber_gain_deg_per_mm@all~10%", "--travel", "-80:80:20",
            "--out", str(out)]
    for v in LAMAT_VARY:
        argv += ["--vary", v]
    assert main(argv) == 0
    r = json.loads((out / "result.json").read_text())
    assert r["objective_after"] < 1e-2 * r["objective_before"]
    assert abs(r["objective_after_drake_route"] - r["objective_after"]) <= \
        1e-9 + 1e-6 * r["objective_after"]
    assert all(-20 - 1e-9 <= x <= 20 + 1e-9 for x in r["moved_mm"].values())
    c = r["constraints_at_optimum"][0]
    assert np.all(np.array(c["value"]) >= np.array(c["lo"]) - 1e-9)
    assert np.all(np.array(c["value"]) <= np.array(c["hi"]) + 1e-9)
    assert r["drake_route"]["dof"] == 1 and r["drake_route"]["max_residual_m"] < 1e-12
    assert (out / "before_after.png").stat().st_size > 1000
    # refuses to overwrite, names the option
    capsys.readouterr()
    _fails(capsys, argv, "exists; give --overwrite")


def test_optimise_bad_input(tmp_path, capsys):
    base = ["optimise", "five_link", "--travel", "-20:20:10", "--out", str(tmp_path / "o")]
    _fails(capsys, base + ["--vary", "tierod_chassis.q=-1:1", "--objective", "toe_rms"],
           "unknown axis 'q'")
    _fails(capsys, base + ["--vary", "tierod_chassis.z=-1:1", "--objective", "nope_rms"],
           "names no single K&C column")
    _fails(capsys, base + ["--vary", "tierod_chassis.z=1:2", "--objective", "toe_rms"],
           "must contain the design value")
    _fails(capsys, base + ["--vary", "tierod_chassis.z=-1:1", "--objective", "toe_rms",
                           "--constraint", "camber_gain_deg_per_mm@3~10%"],
           "is not a sweep point")
    assert not (tmp_path / "o").exists()


def test_optimise_keeps_a_link_length_bound():
    """Bump steer is cut by moving the tie-rod chassis point, but the tie
    rod may not shorten by more than 1 mm: the optimum sits on that
    bound, at a higher objective than the free optimum's."""
    from drake_susp.studies.optimise import OptimiseHardpoints
    from drake_susp.suspension.loader import load_suspension
    spec = load_suspension("five_link")
    travel = np.linspace(-0.06, 0.06, 7)
    free = OptimiseHardpoints(spec, travel, ["tierod_chassis.y=-20:20", "tierod_chassis.z=-20:20"],
                              ["toe_rms:1"])
    base = free.link_lengths["tierod"][0]
    assert base - free.link_lengths["tierod"][1] > 1e-3         # the free optimum shortens it
    held = OptimiseHardpoints(spec, travel, ["tierod_chassis.y=-20:20", "tierod_chassis.z=-20:20"],
                              ["toe_rms:1"], [f"tierod.length={(base - 1e-3) * 1e3}:"
                                              f"{(base + 1e-3) * 1e3}"])
    after = held.link_lengths["tierod"][1]
    assert after >= base - 1e-3 - 1e-9
    assert abs(after - (base - 1e-3)) < 1e-6                   # active
    assert free.objective_after < held.objective_after < held.objective_before

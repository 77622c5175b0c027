"""The commands added after the hardening (simulate, sensitivity, optimise,
doe) parse their numbers with the shared typed options of cli.common: a
hostile value is one line naming the option, exit 2, nothing written."""

import pytest

from drake_susp.cli.main import main


@pytest.mark.parametrize("argv, word", [
    (["simulate", "five_link", "--dt", "1e-300"], "--dt"),          # was an OverflowError
    (["simulate", "five_link", "--speed", "-1"], "--speed"),
    (["simulate", "five_link", "--duration", "1e9"], "--duration"),
    (["simulate", "five_link", "--log-rate", "0"], "--log-rate"),
    (["simulate", "five_link", "--drop-mm", "nan"], "--drop-mm"),
    (["simulate", "five_link", "--duration", "5000", "--dt", "1e-5"], "steps"),
    (["sensitivity", "five_link", "--travel=1e308:1e308:1"], "--travel"),
    (["optimise", "five_link", "--vary", "tierod_chassis.z=-1:1", "--objective", "toe_rms:1",
      "--travel=1e308:1e308:1"], "--travel"),
    (["doe", "five_link", "--vary", "tierod_chassis.z=±5", "--travel=1e308:1e308:1"],
     "--travel"),
])
def test_hostile_number_one_line_exit_2(tmp_path, capsys, argv, word):
    out = tmp_path / "out"
    target = {"simulate": ["--out", str(out)], "sensitivity": ["--csv", str(out) + ".csv"],
              "optimise": ["--out", str(out)], "doe": ["--out", str(out) + ".parquet"]}
    code = main(argv + target[argv[0]] + ["--quiet"] * (argv[0] != "optimise"))
    err = capsys.readouterr().err.strip()
    assert code == 2 and word in err and len(err.splitlines()) == 1, err
    assert list(tmp_path.iterdir()) == []

"""Issue 12 hardening: extreme or empty option values, outputs with the
wrong suffix, special files, symlinks and missing parents, and signals.
Every refusal is one line on stderr, exit status 2, no traceback and no
file left behind; a signal ends in one line 'interrupted' and 128 + signal."""

import importlib.util
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from drake_susp.cli.common import ENVELOPE, MAX_SIMULATED_S
from drake_susp.cli.main import main
from drake_susp.core.interrupts import Interrupted, deferred_signals, run_interruptible
from drake_susp.core.io import staged_outputs
from drake_susp.core.tables import read_columns_csv

ROOT = Path(__file__).resolve().parents[2]


def _ride_main():
    spec = importlib.util.spec_from_file_location("ride_response",
                                                  ROOT / "diagrams" / "ride_response.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _one_line(capsys, rc, prog="drake-susp"):
    out, err = capsys.readouterr()
    assert rc == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"{prog}: error: ")
    assert "Traceback" not in err + out
    return lines[0]


# --------------------------------------------------------------------------
# the command lines of the issue
# --------------------------------------------------------------------------
ISSUE_CASES = [
    (["motion", "macpherson_405", "--omega", "1e200"], "--omega"),
    (["modal", "kunchev_fig1", "--speed", "1e308"], "--speed"),
    (["kinematics", "macpherson_405", "--travel=1e308:1e308:1"], "--travel"),
    (["kinematics", "macpherson_405", "--travel="], "empty"),
    (["kinematics", "axle_2s1c", "--roll=-90:90:1"], "--roll"),
    (["kinematics", "macpherson_405", "--travel", "-2:2:1", "--csv", "k.png"], "--csv"),
    (["kinematics", "axle_2s1c", "--roll=-5:5:1", "--heave", "1e300"], "--heave"),
    (["motion", "macpherson_405", "--amplitude", "1e308"], "--amplitude"),
    (["motion", "macpherson_405", "--duration", "1e9"], "--duration"),
    (["motion", "macpherson_405", "--dt", ""], "empty"),
    (["motion", "macpherson_405", "--duration", "1000", "--dt", "1e-5"], "bound"),
    (["modal", "kunchev_fig1", "--speed", "nan"], "finite"),
    (["modal", "kunchev_fig1", "--speed="], "empty"),
]


@pytest.mark.parametrize("argv,needle", ISSUE_CASES)
def test_extreme_or_empty_options_are_one_line(capsys, tmp_path, monkeypatch, argv, needle):
    monkeypatch.chdir(tmp_path)
    line = _one_line(capsys, main(argv))
    assert needle in line, line
    assert list(tmp_path.iterdir()) == []


def test_envelope_is_named_in_the_message(capsys):
    lo, hi, unit, _ = ENVELOPE["speed"]
    line = _one_line(capsys, main(["modal", "kunchev_fig1", "--speed", "1e308"]))
    assert f"[{lo:g}, {hi:g}] {unit}" in line


def test_roll_envelope_stops_before_the_axle_linkage_folds(models):
    """Why +-30 deg: on axle_2s1c the wheel travel stops growing with roll
    near 33 deg (a fold; beyond it the axle pitches over and the sweep
    returns a second branch).  Inside the envelope the wheel travel is
    strictly monotonic in roll; just past it, it is not."""
    from drake_susp.kinematics.sweep import RunKinematicSweep

    lim = ENVELOPE["roll"][1]
    inside = RunKinematicSweep(models["axle_2s1c"], np.radians(np.arange(0.0, lim + 0.5, 1.0)),
                               "roll", poses=False).columns["left_travel_mm"]
    assert np.all(np.diff(inside) > 0)
    beyond = RunKinematicSweep(models["axle_2s1c"], np.radians(np.arange(lim, 40.5, 1.0)),
                               "roll", poses=False).columns["left_travel_mm"]
    assert np.any(np.diff(beyond) < 0)


@pytest.fixture(scope="module")
def ride():
    return _ride_main()


@pytest.mark.parametrize("argv,needle", [
    (["--duration", "1e9"], "--duration"),
    (["--speed", "1e300", "--duration", "0.5"], "--speed"),
    (["--out", "r.png"], "--out"),
    (["--out=r.csv"], "--out"),
    (["--out="], "empty"),
    (["--seed", "-1"], "--seed"),
    (["--duration", "inf"], "finite"),
    (["--rate", "1e9"], "--rate"),
    (["--fade", "nan"], "--fade"),
])
def test_ride_response_options(capsys, tmp_path, monkeypatch, ride, argv, needle):
    """diagrams/ride_response.py is `drake-susp ride` with defaults."""
    monkeypatch.chdir(tmp_path)
    line = _one_line(capsys, ride.main(argv))
    assert needle in line, line
    assert list(tmp_path.iterdir()) == []


def test_ride_simulation_longer_than_the_step_bound_is_refused_first(capsys, tmp_path, ride):
    """Inside the duration envelope but over the step bound (every fixed
    step of 1/rate is logged): refused before any plant is built, with the
    bound in the message."""
    from drake_susp.cli.ride import MAX_LOG_SAMPLES
    assert 1e4 * 1000 > MAX_LOG_SAMPLES and 1e4 <= MAX_SIMULATED_S
    line = _one_line(capsys, ride.main(["quarter_car", "--duration", "1e4", "--out",
                                        str(tmp_path / "out")]))
    assert f"{MAX_LOG_SAMPLES:g} steps" in line
    assert list(tmp_path.iterdir()) == []


def test_inside_the_envelope_still_runs(tmp_path):
    """The envelope's edges are accepted: 500 mm amplitude is refused by the
    linkage (reach, one line), not by the option check."""
    assert main(["kinematics", "axle_2s1c", "--roll=-30:30:15", "--csv",
                 str(tmp_path / "r.csv")]) == 0
    np.testing.assert_allclose(read_columns_csv(tmp_path / "r.csv")["roll_deg"],
                               [-30, -15, 0, 15, 30], atol=1e-9)
    assert main(["motion", "macpherson_405", "--omega", "1000", "--duration", "0.01",
                 "--dt", "0.001", "--amplitude", "10"]) == 0


def test_amplitude_beyond_reach_is_the_linkage_message(capsys):
    line = _one_line(capsys, main(["motion", "macpherson_405", "--amplitude", "500",
                                   "--duration", "0.4", "--dt", "0.1"]))
    assert "'lower_control_arm'" in line


# --------------------------------------------------------------------------
# output suffixes
# --------------------------------------------------------------------------
@pytest.mark.parametrize("argv,option,bad", [
    (["kinematics", "macpherson_405", "--travel", "-1:1:1"], "--csv", "k.png"),
    (["kinematics", "macpherson_405", "--travel", "-1:1:1"], "--plot", "k.csv"),
    (["kinematics", "macpherson_405", "--travel", "-1:1:1"], "--html", "k.json"),
    (["motion", "macpherson_405"], "--csv", "m.parquet"),
    (["modal", "quarter_car"], "--report", "r.html"),
    (["modal", "quarter_car"], "--json", "r.csv"),
    (["modal", "quarter_car"], "--plot", "p.md"),
    (["modal", "quarter_car"], "--frf", "f.json"),
])
def test_every_output_suffix_is_checked(capsys, tmp_path, argv, option, bad):
    line = _one_line(capsys, main(argv + [option, str(tmp_path / bad)]))
    assert option in line and bad in line
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------
# special files, symlinks, missing parents
# --------------------------------------------------------------------------
def _kin(*outputs):
    return ["kinematics", "macpherson_405", "--travel", "-2:2:1", "--quiet", *outputs]


def test_fifo_output_is_refused(capsys, tmp_path):
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    line = _one_line(capsys, main(_kin("--csv", str(fifo))))
    assert "FIFO" in line and str(fifo) in line
    assert fifo.is_fifo() and sorted(tmp_path.iterdir()) == [fifo]


def test_device_node_output_is_refused(capsys, tmp_path):
    dev = tmp_path / "null.csv"
    try:
        os.mknod(dev, 0o666 | __import__("stat").S_IFCHR, os.makedev(1, 3))
    except (PermissionError, OSError):
        pytest.skip("cannot create a device node here")
    line = _one_line(capsys, main(_kin("--csv", str(dev))))
    assert "character device" in line
    assert dev.is_char_device() and sorted(tmp_path.iterdir()) == [dev]


def test_symlinked_output_is_written_through(tmp_path):
    """A symlinked output replaces its target's contents; the link stays."""
    target = tmp_path / "data" / "run42.csv"
    target.parent.mkdir()
    target.write_text("old\n")
    link = tmp_path / "latest.csv"
    link.symlink_to(target)
    assert main(_kin("--csv", str(link))) == 0
    assert link.is_symlink() and os.readlink(link) == str(target)
    np.testing.assert_allclose(read_columns_csv(target)["travel_mm"], [-2, -1, 0, 1, 2])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["data", "latest.csv"]
    assert [p.name for p in target.parent.iterdir()] == ["run42.csv"]


def test_dangling_symlink_creates_its_target(tmp_path):
    link = tmp_path / "latest.csv"
    link.symlink_to(tmp_path / "new.csv")
    assert main(_kin("--csv", str(link))) == 0
    assert link.is_symlink() and (tmp_path / "new.csv").is_file()


@pytest.mark.parametrize("kind", ["to_fifo", "loop", "into_missing_dir"])
def test_bad_symlinks_are_refused(capsys, tmp_path, kind):
    link = tmp_path / "out.csv"
    if kind == "to_fifo":
        os.mkfifo(tmp_path / "pipe")
        link.symlink_to(tmp_path / "pipe")
    elif kind == "loop":
        link.symlink_to(tmp_path / "other.csv")
        (tmp_path / "other.csv").symlink_to(link)
    else:
        link.symlink_to(tmp_path / "nowhere" / "x.csv")
    before = sorted(tmp_path.iterdir())
    line = _one_line(capsys, main(_kin("--csv", str(link))))
    assert str(link) in line
    assert sorted(tmp_path.iterdir()) == before


def test_missing_directory_before_dotdot_is_reported_missing(capsys, tmp_path):
    """'D/sub/../Y.png' with no 'sub': the system would say 'No such file or
    directory', so the command says 'sub' does not exist -- and the other,
    creatable output's new directory is not left behind either."""
    plot = tmp_path / "sub" / ".." / "Y.png"
    csv = tmp_path / "new" / "deeper" / "x.csv"
    line = _one_line(capsys, main(_kin("--csv", str(csv), "--plot", str(plot))))
    assert f"{tmp_path / 'sub'} does not exist" in line
    assert list(tmp_path.iterdir()) == []


def test_existing_directory_before_dotdot_is_fine(tmp_path):
    (tmp_path / "sub").mkdir()
    assert main(_kin("--plot", str(tmp_path / "sub" / ".." / "Y.png"))) == 0
    assert (tmp_path / "Y.png").read_bytes()[:4] == b"\x89PNG"


# --------------------------------------------------------------------------
# signals
# --------------------------------------------------------------------------
SIGNALS = [(signal.SIGINT, 130), (signal.SIGTERM, 143), (signal.SIGHUP, 129)]


@pytest.mark.parametrize("sig,status", SIGNALS)
def test_signal_in_process_removes_staged_files(tmp_path, capsys, sig, status):
    out = tmp_path / "out.csv"
    out.write_text("previous\n")
    before = signal.getsignal(sig)

    def work():
        with staged_outputs(out, tmp_path / "new" / "b.csv") as tmp:
            tmp[str(out)].write_text("partial")
            os.kill(os.getpid(), sig)
            time.sleep(5)                      # the handler raises before this ends
            raise AssertionError("not interrupted")

    assert run_interruptible("prog", work) == status
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"prog: interrupted ({signal.Signals(sig).name})"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv"]
    assert out.read_text() == "previous\n"
    assert signal.getsignal(sig) == before     # previous handler restored


def test_deferred_signals_hold_the_signal_until_the_block_ends():
    reached = []

    def work():
        with deferred_signals():
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(0.05)
            reached.append("end of block")
        reached.append("after block")

    assert run_interruptible("prog", work) == 143
    assert reached == ["end of block"]
    assert issubclass(Interrupted, KeyboardInterrupt)


def _wait_for_temp(proc, directory, timeout=60.0):
    """Wait until the staged temporary '.out.csv.*.csv' exists."""
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end:
        if any(p.name.startswith(".out.csv.") for p in directory.iterdir()):
            return True
        if proc.poll() is not None:
            return False
        time.sleep(0.05)
    return False


@pytest.mark.parametrize("sig,status", SIGNALS)
def test_signal_during_a_long_sweep(tmp_path, sig, status):
    """A real process: a sweep of 400001 points (tens of seconds), signalled
    once its output is staged."""
    out = tmp_path / "out.csv"
    proc = subprocess.Popen([sys.executable, "-m", "drake_susp.cli.main", "kinematics",
                             "macpherson_405", "--travel=-80:80:0.0004", "--quiet",
                             "--csv", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert _wait_for_temp(proc, tmp_path), proc.communicate()
        time.sleep(0.3)                          # into the sweep
        proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == status, stderr
    assert stderr.strip().splitlines() == [f"drake-susp: interrupted "
                                           f"({signal.Signals(sig).name})"]
    assert "Traceback" not in stderr + stdout
    assert list(tmp_path.iterdir()) == []


def test_signal_during_a_drake_simulation(tmp_path):
    """SIGINT while the Simulator advances in C++ (a 1000 s ride, about two
    minutes of work), a few seconds in: same clean end, no output folder."""
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, str(ROOT / "diagrams" / "ride_response.py"),
                             "quarter_car", "--duration", "1000", "--no-plots", "--quiet",
                             "--out", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        time.sleep(4.0)
        assert proc.poll() is None, proc.communicate()
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, stderr
    assert stderr.strip().splitlines() == ["drake-susp: interrupted (SIGINT)"]
    assert "Traceback" not in stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("argv,needle", [
    (["compliance", "macpherson_405", "--case", "lateral", "--force", "1e300"], "--force"),
    (["compliance", "macpherson_405", "--case", "lateral", "--travel", "nan"], "--travel"),
    (["compliance", "macpherson_405", "--case", "lateral", "--range=0:1e9:1e-3"], "--range"),
    (["compliance", "macpherson_405", "--case", "lateral", "--json", "c.csv"], "--json"),
    (["import-chrono", "x.json", "--out", "y.png"], "--out"),
    (["import-chrono", "x.json", "--out", "y.yaml", "--loaded-radius", "-1"],
     "--loaded-radius"),
    (["loads", "macpherson_405", "--motion", "sine:amplitude_mm=1e300:omega=5"], "amplitude"),
    (["loads", "macpherson_405", "--motion", "sine:amplitude_mm=10:omega=1e9"], "omega"),
    (["loads", "macpherson_405", "--case", "all", "--json", "l.csv"], "--json"),
])
def test_later_subcommands_guard_their_options(capsys, tmp_path, monkeypatch, argv, needle):
    """compliance, import-chrono and loads: the same envelopes and suffix checks."""
    monkeypatch.chdir(tmp_path)
    line = _one_line(capsys, main(argv))
    assert needle in line, line
    assert list(tmp_path.iterdir()) == []


def test_interrupted_progress_bar_is_closed_before_the_message(capsys):
    """The 'interrupted' line gets a line of its own: an open progress bar
    is finished first (tqdm would otherwise redraw it after the message)."""
    import io
    from drake_susp.core.progress import ProgressBar

    stream = io.StringIO()

    def work():
        bar = ProgressBar("sweep", stream=stream, interval=0.0)
        bar(3, 10)
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(5)

    assert run_interruptible("prog", work) == 143
    assert not list(ProgressBar._open)
    assert stream.getvalue().endswith("\n")             # the bar's line was ended
    assert capsys.readouterr().err.strip().splitlines() == ["prog: interrupted (SIGTERM)"]

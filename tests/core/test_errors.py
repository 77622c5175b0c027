"""The error model: drake-susp's own errors and file-system errors are one
line and exit 2; anything else is a bug (traceback, exit 1); Drake's own
RuntimeError for a model it rejects becomes a data error naming the file."""

import dataclasses
import subprocess
import sys

import numpy as np
import pytest

from drake_susp.cli import main as cli_main
from drake_susp.core.errors import (AssemblyError, DrakeSuspError, SuspensionDataError,
                                    UsageError, run_reporting_errors)


def _raiser(exc):
    def func(*args):
        raise exc
    return func


@pytest.mark.parametrize("exc", [UsageError("--travel 'x': bad\n  range"),
                                 SuspensionDataError("f.yaml", "mass", "must be positive"),
                                 AssemblyError("link 'toe': cannot close"),
                                 FileNotFoundError(2, "No such file or directory", "out/x.csv")])
def test_user_errors_are_one_line_exit_2(capsys, exc):
    assert run_reporting_errors("prog", _raiser(exc)) == 2
    err = capsys.readouterr().err
    assert err.startswith("prog: error: ") and err.count("\n") == 1
    assert "Traceback" not in err


@pytest.mark.parametrize("exc", [KeyError("q_index"), TypeError("bad operand"),
                                 ValueError("internal shape"), RuntimeError("not ours")])
def test_other_errors_are_bugs_exit_1_with_traceback(capsys, exc):
    assert run_reporting_errors("prog", _raiser(exc)) == 1
    err = capsys.readouterr().err
    assert "Traceback (most recent call last)" in err
    assert type(exc).__name__ in err
    assert "internal error" in err and "bug" in err


def test_interrupt_is_status_130(capsys):
    assert run_reporting_errors("prog", _raiser(KeyboardInterrupt())) == 130
    assert capsys.readouterr().err == "prog: interrupted\n"


def test_return_value_is_the_exit_status():
    assert run_reporting_errors("prog", lambda: None) == 0
    assert run_reporting_errors("prog", lambda a: a, 3) == 3


def test_cli_bug_in_a_subcommand_exits_1(monkeypatch, capsys):
    """A bug inside a subcommand's run is not disguised as bad input."""
    from drake_susp.cli import describe
    monkeypatch.setattr(describe, "run", _raiser(KeyError("oops")))
    assert cli_main.main(["describe", "five_link"]) == 1
    err = capsys.readouterr().err
    assert "Traceback" in err and "KeyError" in err and "internal error" in err


def test_cli_usage_error_exits_2_one_line():
    r = subprocess.run([sys.executable, "-m", "drake_susp.cli.main", "kinematics", "five_link",
                        "--travel=5:1:1"], capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.startswith("drake-susp: error: --travel '5:1:1'")
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr


def test_error_classes():
    assert issubclass(UsageError, DrakeSuspError) and issubclass(UsageError, ValueError)
    assert issubclass(SuspensionDataError, ValueError)
    assert issubclass(AssemblyError, RuntimeError)


def test_drake_rejecting_the_model_is_a_data_error_naming_the_file():
    """A non-physical link inertia (principal moments 1, 1, 5 g*m^2 break the
    triangle inequality) reaches Drake only through the API (the loader
    rejects it in a file); Drake's RuntimeError becomes a data error."""
    from drake_susp.suspension.loader import load_suspension
    from drake_susp.suspension.model import MakeSuspensionModel
    spec = load_suspension("five_link")
    link = dataclasses.replace(spec.links[0], inertia=np.diag([1e-3, 1e-3, 5e-3]))
    bad = dataclasses.replace(spec, links=(link,) + tuple(spec.links[1:]))
    with pytest.raises(SuspensionDataError) as info:
        MakeSuspensionModel(bad)
    assert info.value.source == spec.source_file
    assert "Drake rejects the model" in str(info.value) and "PhysicallyValid" in str(info.value)
    assert isinstance(info.value.__cause__, RuntimeError)


def test_unparsable_sdf_is_a_data_error_naming_the_sdf(tmp_path):
    from drake_susp.suspension.sdf_model import LoadSdfSuspensionModel
    path = tmp_path / "broken.sdf"
    path.write_text("<sdf version='1.9'><model name='m'><link name='a'></model></sdf>")
    with pytest.raises(SuspensionDataError) as info:
        LoadSdfSuspensionModel("five_link", sdf_path=path)
    assert info.value.source == str(path)


def test_vehicle_file_drake_rejects_is_exit_2_naming_the_file(tmp_path):
    """A body yaw inertia above the sum of the other two (5000 > 430 + 1800
    kg*m^2) passes the parameter checks but not Drake's physical-validity
    check: one line naming the file, exit 2, no traceback."""
    import shutil
    from drake_susp.vehicle.params import DATA_DIR
    shutil.copy(DATA_DIR / "kunchev_base.yaml", tmp_path / "kunchev_base.yaml")
    text = (DATA_DIR / "kunchev_fig1.yaml").read_text()
    path = tmp_path / "bad_yaw.yaml"
    path.write_text(text.replace("parameters:\n", "parameters:\n  J0z: 5000.0\n", 1))
    r = subprocess.run([sys.executable, "-m", "drake_susp.cli.main", "modal", str(path),
                        "--no-ride"], capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(f"drake-susp: error: {path}: ")
    # the loader's inertia check (branch loader) now refuses it before Drake does
    assert ("PhysicallyValid" in r.stderr or "not those of a rigid body" in r.stderr) \
        and "Traceback" not in r.stderr
    assert r.stderr.count("\n") == 1

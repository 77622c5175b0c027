"""Lazy imports: each subcommand loads only what it uses, and the package
root re-exports its public names on first use (PEP 562)."""

import importlib
import json
import subprocess
import sys

import pytest

FORBIDDEN_IN_KINEMATICS = ("drake_susp.vehicle", "drake_susp.ride", "drake_susp.viz",
                           "scipy.signal", "scipy.stats", "matplotlib")

RUN_AND_LIST = r"""
import json, sys
from drake_susp.cli.main import main
status = main(sys.argv[1:])
print(json.dumps({"status": status, "modules": sorted(sys.modules)}))
"""


def _modules_after(argv):
    r = subprocess.run([sys.executable, "-c", RUN_AND_LIST, *argv], capture_output=True,
                       text=True, check=True)
    out = json.loads(r.stdout.strip().splitlines()[-1])
    return out["status"], out["modules"]


def _loaded(modules, prefix):
    return [m for m in modules if m == prefix or m.startswith(prefix + ".")]


def test_kinematics_subcommand_imports_no_other_room(tmp_path):
    status, modules = _modules_after(["kinematics", "five_link", "--travel=-80:80:1",
                                      "--csv", str(tmp_path / "out.csv")])
    assert status == 0 and (tmp_path / "out.csv").stat().st_size > 0
    assert "drake_susp.kinematics.sweep" in modules        # the analysis did run
    for prefix in FORBIDDEN_IN_KINEMATICS:
        assert not _loaded(modules, prefix), f"kinematics imported {_loaded(modules, prefix)}"


def test_kinematics_plot_loads_matplotlib_only_then(tmp_path):
    status, modules = _modules_after(["kinematics", "five_link", "--travel=-40:40:20",
                                      "--plot", str(tmp_path / "kc.png")])
    assert status == 0
    assert "matplotlib.figure" in modules and "matplotlib.pyplot" not in modules
    for prefix in ("drake_susp.vehicle", "scipy.signal", "scipy.stats"):
        assert not _loaded(modules, prefix)


def test_package_root_imports_no_drake():
    r = subprocess.run([sys.executable, "-c", "import sys, drake_susp, drake_susp.vehicle, "
                        "drake_susp.ride; print('pydrake' in sys.modules, 'scipy' in sys.modules)"],
                       capture_output=True, text=True, check=True)
    assert r.stdout.split() == ["False", "False"]


@pytest.mark.parametrize("package", ["drake_susp", "drake_susp.suspension", "drake_susp.kinematics",
                                     "drake_susp.vehicle", "drake_susp.ride", "drake_susp.viz"])
def test_every_public_name_resolves(package):
    mod = importlib.import_module(package)
    for name in mod.__all__:
        value = getattr(mod, name)                 # AttributeError/ImportError fail here
        if callable(value):                        # the defining module's own object
            assert value is getattr(importlib.import_module(value.__module__), name)
    assert set(mod.__all__) <= set(dir(mod))
    with pytest.raises(AttributeError, match="no_such_name"):
        getattr(mod, "no_such_name")


def test_readme_import_line():
    from drake_susp import MakeSuspensionModel, RunKinematicSweep, RunMotionAnalysis
    from drake_susp.kinematics.motion import RunMotionAnalysis as direct
    assert RunMotionAnalysis is direct
    assert callable(MakeSuspensionModel) and callable(RunKinematicSweep)


def test_building_the_parser_imports_no_analysis():
    """`drake-susp --help` and argument errors cost no Drake, scipy or matplotlib."""
    r = subprocess.run([sys.executable, "-c", "import sys; from drake_susp.cli.main import "
                        "_parser; _parser(); print(sorted(m for m in sys.modules "
                        "if m.split('.')[0] in ('pydrake', 'scipy', 'matplotlib', 'yaml')))"],
                       capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "[]"

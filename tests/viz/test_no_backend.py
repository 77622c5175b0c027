"""The viz modules draw on Figure + Agg canvases: importing them, and
plotting, never chooses a matplotlib backend for the user (no
matplotlib.use, no pyplot)."""

import subprocess
import sys

CHECK = r"""
import sys
import matplotlib
matplotlib.rcParams["backend"] = "template"     # a user's own choice
import drake_susp.viz.modal_plots, drake_susp.viz.kinematics_plots
from drake_susp.vehicle.modes import ComputeModes
fig = drake_susp.viz.modal_plots.plot_mode_shapes(ComputeModes("quarter_car"))
fig.savefig(sys.argv[1])
assert matplotlib.get_backend() == "template", matplotlib.get_backend()
assert "matplotlib.pyplot" not in sys.modules, "pyplot imported"
"""


def test_plots_leave_the_backend_alone(tmp_path):
    out = tmp_path / "modes.png"
    r = subprocess.run([sys.executable, "-c", CHECK, str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

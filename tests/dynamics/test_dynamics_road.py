"""Road specs and the played-back road source against closed forms."""

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from drake_susp.core.errors import UsageError
from drake_susp.dynamics.road import MakeRoadSource, SampleRoad, format_road_spec, \
    parse_road_spec
from drake_susp.ride.iso8608 import displacement_psd


def _src(text, speed=20.0, duration=1.0, offsets=(0.0,), tracks=("left",)):
    return MakeRoadSource(DiagramBuilder(), text, speed, duration, offsets, tracks)


@pytest.mark.parametrize("text, word", [
    ("washboard", "washboard"), ("bump:colour=red", "colour"), ("sine:height_mm=3", "height_mm"),
    ("bump:height_mm=abc", "height_mm"), ("iso8608:class=K", "class"),
    ("bump:side=middle", "side"), ("bump:length_m=0", "length_m"), ("bump:height_mm", "height_mm"),
    ("sine:wavelength_m=5:frequency_hz=1", "frequency_hz"), ("csv", "path")])
def test_bad_specs_name_the_problem(text, word):
    with pytest.raises(UsageError, match=word):
        parse_road_spec(text)


def test_round_trip_and_lamat_selector():
    for text in ("bump:height_mm=80:length_m=0.5:shape=cosine:side=left",
                 "sine:amplitude_mm=40:wavelength_m=5", "iso8608:class=C:seed=0",
                 "ramp:height_mm=30:length_m=2", "step:height_mm=-20"):
        s = parse_road_spec(text)
        assert parse_road_spec(format_road_spec(s)) == s
    assert parse_road_spec("bumpy").kind == "bumps"
    assert parse_road_spec("flat").kind == "flat"
    assert parse_road_spec("sine").amplitude_m == 0.040
    assert parse_road_spec("bump:height_mm=80").height_m == pytest.approx(0.080)


def test_sine_played_back_matches_closed_form():
    A, lam, V = 0.04, 5.0, 20.0
    r = _src(f"sine:amplitude_mm={A * 1e3}:wavelength_m={lam}:start_m=0", V, 2.0)
    w = 2 * np.pi * V / lam
    t = np.random.default_rng(1).uniform(0.01, 1.99, 200)
    z = np.array([r.heights(x)[0] for x in t])
    zd = np.array([r.trajectory.EvalDerivative(x, 1)[0, 0] for x in t])
    zdd = np.array([r.trajectory.EvalDerivative(x, 2)[0, 0] for x in t])
    assert np.max(np.abs(z - A * np.sin(w * t))) < 1e-6 * A
    assert np.max(np.abs(zd - A * w * np.cos(w * t))) < 1e-4 * A * w
    assert np.max(np.abs(zdd + A * w**2 * np.sin(w * t))) < 1e-2 * A * w**2


def test_frequency_sine_at_rest_runs_in_time():
    r = _src("sine:amplitude_mm=80:frequency_hz=0.7958:start_m=0", 0.0, 3.0)
    t = np.linspace(0.1, 2.9, 50)
    z = np.array([r.heights(x)[0] for x in t])
    assert np.max(np.abs(z - 0.08 * np.sin(2 * np.pi * 0.7958 * t))) < 1e-7


def test_bump_left_only_with_wheelbase_delay():
    V, L = 10.0, 2.5
    r = _src("bump:height_mm=80:length_m=0.5:start_m=1:side=left", V, 1.0,
             (0.0, 0.0, L, L), ("left", "right", "left", "right"))
    t = np.linspace(0.0, 1.0, 2001)
    z = np.array([r.heights(x) for x in t])
    assert np.all(z[:, 1] == 0.0) and np.all(z[:, 3] == 0.0)
    # front-left peak at x = 1.25 m, rear-left L/V later; cosine bump shape
    assert r.heights(1.25 / V)[0] == pytest.approx(0.080, abs=1e-7)
    assert r.heights((1.25 + L) / V)[2] == pytest.approx(0.080, abs=1e-7)
    xi = (V * t - 1.0) / 0.5
    exact = np.where((xi >= 0) & (xi <= 1), 0.04 * (1 - np.cos(2 * np.pi * xi)), 0.0)
    assert np.max(np.abs(z[:, 0] - exact)) < 1e-6
    delayed = np.array([r.heights(x - L / V)[0] if x >= L / V else 0.0 for x in t])
    assert np.max(np.abs(z[:, 2] - delayed)) < 1e-6


def test_step_is_a_jump_and_ramp_is_linear():
    r = _src("step:height_mm=50:start_m=2", 20.0, 1.0)
    assert r.heights(0.1 - 1e-6)[0] == 0.0 and r.heights(0.1)[0] == pytest.approx(0.05)
    r = _src("ramp:height_mm=30:start_m=1:length_m=2", 10.0, 1.0)
    for t in (0.05, 0.15, 0.2, 0.25, 0.5):
        x = 10.0 * t
        assert r.heights(t)[0] == pytest.approx(0.03 * np.clip((x - 1) / 2, 0, 1), abs=1e-12)


def test_iso8608_psd_seeded_and_not_repeating():
    """50 s at 20 m/s: the Welch PSD of the synthesised track follows G_d(n)
    in the band; the old 1000-term synthesis repeated every 355 m, this one
    does not; the seed fixes the road; left and right differ."""
    from scipy.signal import welch

    V, T = 20.0, 50.0
    g = SampleRoad("iso8608:class=C:seed=3:fade_m=0", V, T, (0.0, 0.0), ("left", "right"))
    x = V * g.t
    dx = 0.01
    xs = np.arange(0.0, x[-1], dx)
    h = np.interp(xs, x, g.z[0])
    n, S = welch(h, fs=1 / dx, nperseg=8192)
    band = (n > 0.05) & (n < 2.0)
    ratio = S[band] / displacement_psd(n[band], "C")
    assert 0.7 < np.median(ratio) < 1.3
    k = int(355.0 / dx)
    a, b = h[:-k], h[k:]
    assert abs(np.corrcoef(a, b)[0, 1]) < 0.2
    assert abs(np.corrcoef(g.z[0], g.z[1])[0, 1]) < 0.2
    g2 = SampleRoad("iso8608:class=C:seed=3:fade_m=0", V, T, (0.0, 0.0), ("left", "right"))
    assert np.array_equal(g.z, g2.z)


def test_csv_road(tmp_path):
    p = tmp_path / "road.csv"
    x = np.linspace(0, 20, 41)
    z = 0.01 * np.sin(x)
    np.savetxt(p, np.column_stack([x, z * 1e3]), delimiter=",", header="x_m,z_mm", comments="")
    r = _src(f"csv:path={p}", 10.0, 1.9)
    for xi, zi in zip(x[:38], z[:38]):
        assert r.heights(xi / 10.0)[0] == pytest.approx(zi, abs=1e-8)
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n3,4\n")
    with pytest.raises(UsageError, match="x_m"):
        _src(f"csv:path={bad}", 10.0, 1.0)


def test_integrated_rate_reproduces_height_in_a_diagram():
    """Integrating the road_zdot port in a Diagram gives back road_z (ISO road,
    two wheels 2.7 m apart)."""
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.primitives import Integrator

    builder = DiagramBuilder()
    src = MakeRoadSource(builder, "iso8608:class=C:seed=9:fade_m=1", 20.0, 1.5, (0.0, 2.7),
                         ("left", "left"))
    integ = builder.AddSystem(Integrator(2))
    builder.Connect(src.GetOutputPort("road_zdot"), integ.get_input_port(0))
    sim = Simulator(builder.Build())
    sim.get_mutable_integrator().set_target_accuracy(1e-9)
    sim.AdvanceTo(1.5)
    integ_ctx = integ.GetMyContextFromRoot(sim.get_context())
    assert np.max(np.abs(src.heights(1.5))) > 1e-3
    assert integ.get_output_port(0).Eval(integ_ctx) == pytest.approx(src.heights(1.5), abs=1e-7)

"""RoadProfileSource (Drake LeafSystem) and the bump profile."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import Integrator, VectorLogSink

from drake_susp.core.errors import SuspensionDataError
from drake_susp.ride.iso8608 import random_road_profile
from drake_susp.ride.road_source import (
    ALEXANDRU_BUMP_HEIGHT_M,
    RoadProfileSource,
    bump_profile,
)


def _eval(system, t):
    ctx = system.CreateDefaultContext()
    ctx.SetTime(t)
    h = system.GetOutputPort("road_height").Eval(ctx)
    r = system.GetOutputPort("road_rate").Eval(ctx)
    return np.asarray(h), np.asarray(r)


def test_bump_shape():
    bump = bump_profile()
    assert bump.height == ALEXANDRU_BUMP_HEIGHT_M == 0.080
    x = np.linspace(bump.x_start - 1, bump.x_start + bump.length + 1, 20001)
    h = bump(x)
    assert h.max() == pytest.approx(0.080, rel=1e-6)
    assert x[np.argmax(h)] == pytest.approx(bump.x_start + bump.length / 2, abs=1e-3)
    assert np.all(h[(x < bump.x_start) | (x > bump.x_start + bump.length)] == 0.0)
    # Area of a (1 - cos) bump: height·length/2.
    assert np.trapezoid(h, x) == pytest.approx(0.080 * bump.length / 2, rel=1e-5)
    # Slope: matches finite differences and is continuous (zero) at the ends.
    fd = np.gradient(h, x)
    assert bump.slope(x) == pytest.approx(fd, abs=2e-3)
    assert bump.slope(bump.x_start) == pytest.approx(0.0, abs=1e-12)
    half = bump_profile(0.05, 1.0, 0.0, shape="half_sine")
    assert half(0.5) == pytest.approx(0.05)
    with pytest.raises(SuspensionDataError, match="'square'"):
        bump_profile(shape="square")


def test_wheels_see_delayed_bump():
    speed, wheelbase = 10.0, 2.5
    bump = bump_profile(length=0.5, x_start=5.0)
    src = RoadProfileSource(bump, speed, [0.0, wheelbase / speed])
    assert src.num_output_ports() == 2
    assert src.CreateDefaultContext().num_total_states() == 0
    t_front = (bump.x_start + bump.length / 2) / speed  # front wheel at the crest
    h, r = _eval(src, t_front)
    assert h == pytest.approx([0.080, 0.0], abs=1e-12)
    assert r[0] == pytest.approx(0.0, abs=1e-9)
    h_rear, _ = _eval(src, t_front + wheelbase / speed)
    assert h_rear[1] == pytest.approx(0.080, abs=1e-12)
    # Same thing with spatial offsets.
    src_x = RoadProfileSource(bump, speed, x_offsets_m=[0.0, wheelbase])
    assert _eval(src_x, t_front + 0.01)[0] == pytest.approx(_eval(src, t_front + 0.01)[0])


def test_rate_is_time_derivative_of_height():
    speed = 15.0
    prof = random_road_profile("D", rng=4, n_terms=300)
    src = RoadProfileSource(prof, speed, [0.0, 0.2], x0_m=3.0)
    dt = 1e-6
    for t in (0.1, 0.77, 2.3):
        fd = (_eval(src, t + dt)[0] - _eval(src, t - dt)[0]) / (2 * dt)
        assert _eval(src, t)[1] == pytest.approx(fd, rel=1e-5, abs=1e-8)
    assert _eval(src, 0.5)[0] == pytest.approx(prof(3.0 + speed * 0.5 - speed * np.array(
        [0.0, 0.2])), rel=1e-12)


def test_grid_profile_and_per_wheel_profiles():
    x_grid = np.array([0.0, 1.0, 3.0])
    h_grid = np.array([0.0, 0.1, -0.1])
    speed = 2.0
    flat = lambda x: 0.0 * np.asarray(x)  # noqa: E731
    src = RoadProfileSource([(x_grid, h_grid), flat], speed, [0.0, 0.0])
    h, r = _eval(src, 1.0)  # x = 2 m, on the falling segment
    assert h == pytest.approx([0.0, 0.0], abs=1e-12)
    assert r == pytest.approx([speed * (-0.1), 0.0], rel=1e-12)
    h, r = _eval(src, 0.25)  # x = 0.5 m
    assert h[0] == pytest.approx(0.05) and r[0] == pytest.approx(speed * 0.1)
    h, r = _eval(src, 5.0)  # beyond the grid: held flat
    assert h[0] == pytest.approx(-0.1) and r[0] == 0.0


def test_integrated_rate_reproduces_height_in_a_diagram():
    speed, delays = 20.0, [0.0, 0.135]
    prof = random_road_profile("C", rng=9, n_terms=200)
    builder = DiagramBuilder()
    src = builder.AddSystem(RoadProfileSource(prof, speed, delays))
    integ = builder.AddSystem(Integrator(2))
    builder.Connect(src.GetOutputPort("road_rate"), integ.get_input_port(0))
    log = builder.AddSystem(VectorLogSink(2))
    builder.Connect(src.GetOutputPort("road_height"), log.get_input_port(0))
    diagram = builder.Build()
    sim = Simulator(diagram)
    ctx = sim.get_mutable_context()
    integ_ctx = integ.GetMyMutableContextFromRoot(ctx)
    integ.set_integral_value(integ_ctx, src.heights(0.0))
    sim.get_mutable_integrator().set_target_accuracy(1e-8)
    sim.AdvanceTo(1.5)
    integral = integ.get_output_port(0).Eval(integ_ctx)
    assert integral == pytest.approx(src.heights(1.5), abs=1e-6)
    assert log.FindLog(ctx).data().shape[0] == 2


def test_bad_arguments():
    bump = bump_profile()
    with pytest.raises(SuspensionDataError):
        RoadProfileSource(bump, 10.0, [0.0], x_offsets_m=[0.0])
    with pytest.raises(SuspensionDataError):
        RoadProfileSource(bump, 10.0)
    with pytest.raises(SuspensionDataError):
        RoadProfileSource([bump, bump], 10.0, [0.0, 0.1, 0.2])
    with pytest.raises(SuspensionDataError):
        RoadProfileSource(bump, -1.0, [0.0])
    with pytest.raises(SuspensionDataError):
        RoadProfileSource(([0.0, 1.0], [0.0]), 1.0, [0.0])

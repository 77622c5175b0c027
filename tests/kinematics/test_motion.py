"""Velocity and acceleration analysis (RunMotionAnalysis) against finite
differences of its own position solution.

Input: Fallah et al., section 2d and section 6, prescribe a sinusoidal
vertical wheel displacement of amplitude 80 mm.  The extracted seed text is
garbled: section 2d reads ") t sin( z r 5 80 =" and section 6 reads
"Input: profile of road surface: ) 5 sin( 80 t z", which can be read as
z_r = 80 sin(5 t) or z_r = 80 sin(t/5) [mm, s].  We take 80 mm sin(5 t)
(omega = 5 rad/s, the package's CLI default) as the main case and also run
omega = 0.2 rad/s for the other reading; the checks below are identities of
rigid-body kinematics and hold for either.  (The paper's "initial velocity
p1_dot = 0" fits neither reading and is not used.)

Finite differences: 5-point stencils over one period sampled at
d(omega t) = 0.025.  Truncation ~h^4 f^(5)/30 and the position noise
(Newton to 1e-12) amplified by 1/h^2 both stay below 1e-7 relative, so
1e-6 relative to the largest magnitude over the period is the tolerance.
"""

import numpy as np
import pytest
from pydrake.multibody.tree import MultibodyForces

from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
from drake_susp.kinematics.sweep import RunKinematicSweep

AMPLITUDE_M = 0.080       # Fallah section 6: "an amplitude of 80 mm"
REL_TOL = 1e-6
CASES = [("macpherson_405", "parallel", 5.0), ("macpherson_405", "parallel", 0.2),
         ("five_link", "parallel", 5.0), ("axle_2s1c", "opposite", 5.0)]
IDS = [f"{n}-{m}-w{w}" for n, m, w in CASES]


@pytest.fixture(scope="module")
def motion(models):
    cache = {}

    def get(name, mode, omega):
        key = (name, mode, omega)
        if key not in cache:
            h = 0.025 / omega
            t = np.arange(0.0, 2 * np.pi / omega + 4 * h, h)
            z, zd, zdd = sinusoidal_travel(t, AMPLITUDE_M, omega)
            cache[key] = (h, RunMotionAnalysis(models[name], t, z, zd, zdd, mode=mode))
        return cache[key]

    return get


def _d1(x, h):
    return (x[:-4] - 8 * x[1:-3] + 8 * x[3:-1] - x[4:]) / (12 * h)


def _d2(x, h):
    return (-x[:-4] + 16 * x[1:-3] - 30 * x[2:-2] + 16 * x[3:-1] - x[4:]) / (12 * h * h)


def _rel(err, ref):
    return np.abs(err).max() / np.abs(ref).max()


def test_sinusoid_helper():
    t = np.linspace(0, 2, 7)
    z, zd, zdd = sinusoidal_travel(t, 0.08, 5.0)
    np.testing.assert_allclose(z, 0.08 * np.sin(5 * t))
    np.testing.assert_allclose(zd, 0.4 * np.cos(5 * t))
    np.testing.assert_allclose(zdd, -2.0 * np.sin(5 * t))


@pytest.mark.parametrize("name,mode,omega", CASES, ids=IDS)
def test_point_velocities_and_accelerations_match_fd(motion, name, mode, omega):
    h, res = motion(name, mode, omega)
    assert res.max_residual_m <= 1e-9
    P, V, A = res.p_m, res.v_mps, res.a_mps2
    assert len(res.point_names) >= 6
    assert _rel(_d1(P, h) - V[2:-2], V) <= REL_TOL
    assert _rel(_d2(P, h) - A[2:-2], A) <= REL_TOL
    # the link bodies' points too, not only the carrier's
    assert any(not n.startswith(f"{res.point_names[0].split('/')[0]}/") for n in res.point_names)


@pytest.mark.parametrize("name,mode,omega", CASES, ids=IDS)
def test_carrier_angular_velocity_and_acceleration_match_fd(models, geo, motion, name, mode,
                                                            omega):
    """omega^ = Rdot R^T and alpha^ = d/dt(Rdot R^T) = Rddot R^T + Rdot Rdot^T,
    with R(t) of the guided body from a fresh plant context at the solved q."""
    h, res = motion(name, mode, omega)
    model = models[name]
    ctx = model.plant.CreateDefaultContext()
    R = np.array([geo.body_pose(model, ctx, q, model.guided)[:3, :3] for q in res.q])
    Rd, Rdd, Rm = _d1(R, h), _d2(R, h), R[2:-2]
    Rt = np.transpose(Rm, (0, 2, 1))
    w_fd = geo.vee(Rd @ Rt)
    a_fd = geo.vee(Rdd @ Rt + Rd @ np.transpose(Rd, (0, 2, 1)))
    assert _rel(w_fd - res.omega_radps[2:-2], res.omega_radps) <= REL_TOL
    assert _rel(a_fd - res.alpha_radps2[2:-2], res.alpha_radps2) <= REL_TOL
    assert np.abs(res.omega_radps).max() > 1e-3 * omega      # a real rotation


@pytest.mark.parametrize("name,mode,omega", CASES, ids=IDS)
def test_wheel_centres_follow_the_prescribed_travel(models, motion, name, mode, omega):
    h, res = motion(name, mode, omega)
    model = models[name]
    gain = {"parallel": {1.0: 1.0, -1.0: 1.0}, "opposite": {1.0: 1.0, -1.0: -1.0}}[mode]
    for w in model.spec.guided.wheels:
        p, v, a = res.point(f"{model.guided}/{w.center_point}")
        g = gain[w.sigma]
        np.testing.assert_allclose(p[:, 2] - p[0, 2], g * (res.travel_m - res.travel_m[0]),
                                   rtol=0, atol=1e-12)
        np.testing.assert_allclose(v[:, 2], g * res.travel_rate_mps, rtol=0, atol=1e-12)
        np.testing.assert_allclose(a[:, 2], g * res.travel_accel_mps2, rtol=0, atol=1e-9)


@pytest.mark.parametrize("name,mode,omega", CASES, ids=IDS)
def test_kinetic_energy_rate_equals_inertial_power(models, motion, name, mode, omega):
    """dT/dt = v . (M vdot + C(q, v) v): the FD rate of the plant's kinetic
    energy equals the power of the inverse-dynamics forces (no gravity, no
    force elements: zero applied forces) at the solved (q, v, vdot)."""
    h, res = motion(name, mode, omega)
    plant = models[name].plant
    ctx = plant.CreateDefaultContext()
    forces = MultibodyForces(plant)
    plant.SetPositions(ctx, res.q[0])
    plant.SetVelocities(ctx, np.zeros(plant.num_velocities()))
    assert np.abs(plant.CalcInverseDynamics(ctx, np.zeros(plant.num_velocities()),
                                            forces)).max() == 0.0   # no gravity inside
    T, power = [], []
    for q, v, vd in zip(res.q, res.v, res.vdot):
        plant.SetPositions(ctx, q)
        plant.SetVelocities(ctx, v)
        T.append(plant.CalcKineticEnergy(ctx))
        power.append(v @ plant.CalcInverseDynamics(ctx, vd, forces))
    T, power = np.array(T), np.array(power)
    assert _rel(_d1(T, h) - power[2:-2], power) <= REL_TOL


def test_spring_rate_equals_motion_ratio_times_travel_rate(models, motion):
    """Two routes to dl_spring/dt: the motion analysis' point velocity
    projected on the spring, and the sweep's motion ratio MR(z) times z'."""
    h, res = motion("macpherson_405", "parallel", 5.0)
    model = models["macpherson_405"]
    H1 = model.spec.hardpoints["spring_chassis"]
    p, v, _ = res.point("upright/spring_upright")
    u = p - H1
    rate = np.sum(u * v, axis=1) / np.linalg.norm(u, axis=1)
    sweep = RunKinematicSweep(model, res.travel_m, poses=False)
    np.testing.assert_allclose(sweep.columns["spring_length_mm"] * 1e-3,
                               np.linalg.norm(u, axis=1), rtol=0, atol=1e-12)
    expected = sweep.columns["spring_motion_ratio"] * res.travel_rate_mps
    assert _rel(rate - expected, expected) <= 1e-9

"""Static equilibrium and exact linearisation of the vehicle plants.

Routes (all matrices in the paper's coordinate order, SI units):
  * M: MultibodyPlant.CalcMassMatrix at the design pose.
  * K, B: -d(generalized force)/dq and -d(generalized force)/dv, from
    AutoDiffXd (plant.ToAutoDiffXd()) through CalcForceElementsContribution
    and CalcInverseDynamics (exact, no finite differences), plus the
    anti-roll-bar generalized springs.
  * A, B_road: pydrake.systems.primitives.Linearize of the Diagram
    (plant + anti-roll bars + tyre road inputs) about the equilibrium.

Two plants are built from the same layout:
  * the physical one: gravity on and every spring preloaded so that the
    design pose is the static equilibrium (K = K_total);
  * the elastic one: gravity off and no preload (K = K_elastic), the
    stiffness the paper's Lagrange derivation gives.
K_geometric = K_total - K_elastic collects gravity and the preload acting
along lines of action that rotate (the "geometric stiffness").
"""

import time
from dataclasses import dataclass, field

import numpy as np
from pydrake.autodiffutils import AutoDiffXd, ExtractGradient, ExtractValue, InitializeAutoDiff
from pydrake.multibody.tree import MultibodyForces, MultibodyForces_
from pydrake.systems.framework import OutputPortSelection
from pydrake.systems.primitives import Linearize

from drake_susp.core.errors import SuspensionDataError
from drake_susp.vehicle.params import VehicleParameters, as_vehicle_parameters
from drake_susp.vehicle.plants import (
    AddTyreForces,
    MakeVehicleDiagram,
    MakeVehiclePlant,
    link_stiffness_matrix,
    point_jacobian,
    spring_length_gradient,
)

__all__ = [
    "StaticEquilibrium",
    "LinearVehicleModel",
    "SolveStaticEquilibrium",
    "LinearizeVehicle",
    "CalcGeneralizedForceJacobians",
]

# Preload solve: the residual of the least-squares preload problem, relative
# to the gravity load, above which the design pose cannot be an equilibrium.
_PRELOAD_REL_TOL = 1e-9
# Drake Linearize equilibrium check: max |xdot| at the design pose, relative
# to g [m/s^2 or rad/s^2]; the preload solve leaves about 1e-12 g.
_LINEARIZE_TOL = 1e-6
# Smallest stiffness eigenvalue relative to the largest below which a mode
# counts as a zero-frequency mechanism.
_MECHANISM_REL_TOL = 1e-9


@dataclass
class StaticEquilibrium:
    """Static equilibrium at the design pose (q = 0).

    Attributes:
        plant: the preloaded, gravity-on VehiclePlant.
        elastic: the unstressed, gravity-off VehiclePlant of the same layout.
        preloads: element name -> preload (spring tension [N], positive in
            tension; bushing force [N]).
        gravity_force: generalized gravity force at q = 0, paper order
            [N or N*m].
        residual: generalized force of all elements + gravity at q = 0,
            paper order [N or N*m] (zero for an exact equilibrium).
        residual_norm: max |residual|.
    """

    plant: object
    elastic: object
    preloads: dict
    gravity_force: np.ndarray
    residual: np.ndarray
    residual_norm: float


@dataclass
class LinearVehicleModel:
    """Linearised vehicle model about the static equilibrium.

    Attributes (paper coordinate order; n = number of DOF; n_w wheels):
        coordinates: names of q (n,).
        M: mass matrix (n, n) [kg, kg*m, kg*m^2].
        K: total stiffness (n, n) [N/m, N/rad, N*m/rad], elastic + geometric.
        K_elastic: stiffness without gravity and preload (n, n).
        K_geometric: K - K_elastic (n, n).
        B: damping matrix (n, n) [N*s/m, ...].
        A: state matrix (2n, 2n) of x = [q; v] from Drake Linearize [1/s, 1/s^2].
        B_road: input matrix (2n, 2 n_w): columns 0..n_w-1 road height
            [m] under each wheel, n_w..2n_w-1 road rate [m/s].
        wheels: wheel names (FR, FL, RR, RL, or W for the quarter car).
        wheel_x: design x of each contact point [m] (front positive).
        equilibrium: the StaticEquilibrium.
        params: VehicleParameters.
        timings: step -> seconds.
    """

    coordinates: tuple
    M: np.ndarray
    K: np.ndarray
    K_elastic: np.ndarray
    K_geometric: np.ndarray
    B: np.ndarray
    A: np.ndarray
    B_road: np.ndarray
    wheels: tuple
    wheel_x: np.ndarray
    equilibrium: StaticEquilibrium
    params: VehicleParameters
    timings: dict = field(default_factory=dict)

    @property
    def num_dof(self):
        return len(self.coordinates)

    @property
    def vehicle(self):
        return self.equilibrium.plant


def _gravity_generalized_force(vp, ctx):
    """sum_b m_b J_cm,b^T g_vec (Drake order) [N, N*m]."""
    g = np.array([0.0, 0.0, -vp.layout.gravity])
    tau = np.zeros(vp.plant.num_velocities())
    for b in vp.layout.bodies:
        if b.mass > 0.0:
            tau += b.mass * (point_jacobian(vp, ctx, b.name, b.p_com).T @ g)
    return tau


def SolveStaticEquilibrium(params):
    """Preload the springs so that the design pose (q = 0) is the static
    equilibrium under gravity.

    The unknowns are the tensions of the springs and bushings with a
    positive stiffness (a zero-stiffness element cannot carry a preload; the
    anti-roll bars and lateral tyres carry none); the generalized force
    balance tau_gravity + sum_i T_i * g_i = 0 (g_i from Drake Jacobians) is
    solved in the least-squares minimum-norm sense (the four-wheel warp load,
    which statics cannot fix, is zero). The residual is then evaluated on the
    rebuilt preloaded plant.

    Raises SuspensionDataError (naming the file and the parameter) when the
    residual, either of the preload solve or of the rebuilt plant, exceeds
    1e-9 of the largest generalized gravity load.
    """
    params = as_vehicle_parameters(params)
    elastic = MakeVehiclePlant(params, gravity=False)
    ctx = elastic.plant.CreateDefaultContext()
    tau_g = _gravity_generalized_force(elastic, ctx)
    n = elastic.plant.num_velocities()
    coord_index = dict(zip(elastic.layout.coordinates, elastic.q_index))
    cols, names, zero = [], [], []
    for s in elastic.layout.springs:
        if s.preloadable:
            g = -spring_length_gradient(elastic, ctx, s)
            if s.is_spring:
                cols.append(g)
                names.append(s.name)
            else:
                zero.append((s.parameter or s.name, g))
    for js in elastic.layout.joint_springs:
        if js.preloadable:
            e = np.zeros(n)
            e[coord_index[js.joint]] = 1.0
            if js.stiffness_N_per_m > 0:
                cols.append(e)
                names.append(js.name)
            else:
                zero.append((js.parameter or js.name, e))
    scale = max(np.max(np.abs(tau_g)), 1.0)
    tol = _PRELOAD_REL_TOL * scale
    if cols:
        G = np.column_stack(cols)
        sol, *_ = np.linalg.lstsq(G, -tau_g, rcond=None)
        miss = G @ sol + tau_g
    else:
        sol, miss = np.zeros(0), tau_g.copy()
    if np.max(np.abs(miss)) > tol:
        j = int(np.argmax(np.abs(miss[elastic.q_index])))
        worst = elastic.layout.coordinates[j]
        dj = elastic.q_index[j]
        culprits = list(dict.fromkeys(p for p, g in zero if abs(g[dj]) > 1e-12))
        text = (f"the design pose cannot be a static equilibrium: {abs(miss[dj]):.4g} "
                f"N or N*m of gravity load in {worst} is carried by no spring")
        if culprits:
            raise SuspensionDataError(
                params.path, ", ".join(culprits),
                f"zero stiffness ({', '.join(c + ' = 0' for c in culprits)}); {text}")
        raise SuspensionDataError(params.path, worst, text)
    preloads = dict(zip(names, sol))
    phys = MakeVehiclePlant(params, gravity=True, preloads=preloads)
    f0, _, _ = CalcGeneralizedForceJacobians(phys, with_gradient=False)
    i = phys.q_index
    if np.max(np.abs(f0)) > tol:
        j = int(np.argmax(np.abs(f0[i])))
        raise SuspensionDataError(
            params.path, _elements_on(phys, phys.layout.coordinates[j]),
            f"the preloaded plant is not at equilibrium: residual {abs(f0[i][j]):.4g} N or N*m "
            f"in {phys.layout.coordinates[j]} (> {_PRELOAD_REL_TOL:g} of the weight)")
    return StaticEquilibrium(phys, elastic, preloads, tau_g[i], f0[i],
                             float(np.max(np.abs(f0))))


def _elements_on(vp, coordinate):
    """Stiffness parameters of the elements that act on ``coordinate``."""
    ctx = vp.plant.CreateDefaultContext()
    k = vp.q_index[list(vp.layout.coordinates).index(coordinate)]
    out = [s.parameter for s in vp.layout.springs
           if s.parameter and abs(spring_length_gradient(vp, ctx, s)[k]) > 1e-12]
    out += [js.parameter for js in vp.layout.joint_springs if js.joint == coordinate]
    return ", ".join(dict.fromkeys(out)) or coordinate


def CalcGeneralizedForceJacobians(vp, with_gradient=True):
    """Generalized force f(q, v) of all force elements, gravity and the
    anti-roll bars at the design pose, and its exact derivatives.

    Returns (f, K, B) in Drake order: f [N, N*m] at q = v = 0 (the Coriolis
    term vanishes at v = 0), K = -df/dq, B = -df/dv (AutoDiffXd). The
    thin-disc tyres (AddTyreForces, design road) are included.
    """
    plant = vp.plant
    n = plant.num_positions()
    if not with_gradient:
        ctx = plant.CreateDefaultContext()
        forces = MultibodyForces(plant)
        plant.CalcForceElementsContribution(ctx, forces)
        AddTyreForces(vp, plant, ctx, forces)
        tau_id = plant.CalcInverseDynamics(ctx, np.zeros(n), forces)
        return -np.asarray(tau_id), None, None
    plant_ad = plant.ToAutoDiffXd()
    ctx = plant_ad.CreateDefaultContext()
    plant_ad.SetPositionsAndVelocities(ctx, InitializeAutoDiff(np.zeros(2 * n)))
    forces = MultibodyForces_[AutoDiffXd](plant_ad)
    plant_ad.CalcForceElementsContribution(ctx, forces)
    AddTyreForces(vp, plant_ad, ctx, forces)
    vdot = np.array([AutoDiffXd(0.0)] * n)
    tau_id = plant_ad.CalcInverseDynamics(ctx, vdot, forces)  # = C v - f
    grad = ExtractGradient(tau_id)
    f = -ExtractValue(tau_id).ravel()
    K = grad[:, :n] + link_stiffness_matrix(vp)
    B = grad[:, n:]
    return f, K, B


def LinearizeVehicle(params):
    """Equilibrium + exact linearisation of a scheme.

    Args: VehicleParameters or a shipped model name / file path.
    Returns: LinearVehicleModel.

    Raises SuspensionDataError (naming the file and the coordinate) for a
    singular mass matrix or an unstable equilibrium (K has a negative
    eigenvalue relative to M).
    """
    params = as_vehicle_parameters(params)
    timings = {}
    t0 = time.perf_counter()
    eq = SolveStaticEquilibrium(params)
    timings["build_and_equilibrium"] = time.perf_counter() - t0
    vp, el = eq.plant, eq.elastic
    n = vp.num_dof

    t0 = time.perf_counter()
    ctx = vp.plant.CreateDefaultContext()
    M = vp.drake_to_paper_matrix(vp.plant.CalcMassMatrix(ctx))
    _, K_d, B_d = CalcGeneralizedForceJacobians(vp)
    _, Ke_d, Be_d = CalcGeneralizedForceJacobians(el)
    timings["autodiff_K_B"] = time.perf_counter() - t0
    K = vp.drake_to_paper_matrix(K_d)
    _check_mass_matrix(params, vp.coordinates, M)
    _check_stability(params, vp.coordinates, M, 0.5 * (K + K.T))

    t0 = time.perf_counter()
    diagram, _ = MakeVehicleDiagram(vp)
    dctx = diagram.CreateDefaultContext()
    road = diagram.GetInputPort("road")
    road.FixValue(dctx, np.zeros(road.size()))
    lin = Linearize(diagram, dctx, road.get_index(), OutputPortSelection.kNoOutput,
                    equilibrium_check_tolerance=_LINEARIZE_TOL * vp.layout.gravity)
    timings["drake_linearize"] = time.perf_counter() - t0

    idx = np.concatenate([vp.q_index, n + vp.q_index])
    A = lin.A()[np.ix_(idx, idx)]
    B_road = lin.B()[idx, :]
    K_el = el.drake_to_paper_matrix(Ke_d)
    B = vp.drake_to_paper_matrix(B_d)
    wheel_x = np.array([
        vp.layout.point(s.body_B, s.p_BQ)[0]
        for w in vp.layout.wheels for s in vp.layout.springs
        if s.role == "tyre" and s.wheel == w])
    return LinearVehicleModel(
        coordinates=vp.coordinates, M=M, K=K, K_elastic=K_el, K_geometric=K - K_el, B=B, A=A,
        B_road=B_road, wheels=vp.layout.wheels, wheel_x=wheel_x,
        equilibrium=eq, params=params, timings=timings)


def _paper_M_K(params, with_K=True):
    """(M, K_sym) at the design pose, paper order (for the sensitivities)."""
    if with_K:
        eq = SolveStaticEquilibrium(params)
        vp = eq.plant
    else:
        vp = MakeVehiclePlant(params, gravity=False)
    M = vp.drake_to_paper_matrix(vp.plant.CalcMassMatrix(vp.plant.CreateDefaultContext()))
    if not with_K:
        return M, None
    K = vp.drake_to_paper_matrix(CalcGeneralizedForceJacobians(vp)[1])
    return M, 0.5 * (K + K.T)


def _most_sensitive_parameters(params, quantity, count=3):
    """Parameters ranked by |d quantity / dp| (forward finite differences).

    ``quantity(params)`` -> float. Each parameter p is raised by 1 % of |p|
    (of the median |value| of the parameters with the same unit if |p| is
    below 1e-3 of that median);
    parameters whose perturbed set cannot be evaluated are skipped. Returns
    the names of the ``count`` largest effects (largest first)."""
    from drake_susp.vehicle.params import SEAT_SYMBOLS, SYMBOLS, _SEAT_RE

    def unit(k):
        if k in SYMBOLS:
            return SYMBOLS[k][0]
        m = _SEAT_RE.match(k)
        return SEAT_SYMBOLS[m.group(1)][0] if m else ""

    vals = params.values
    refs = {}
    for k, v in vals.items():
        if v != 0.0:
            refs.setdefault(unit(k), []).append(abs(v))
    q0 = quantity(params)
    effects = []
    for k, v in vals.items():
        if k == "g":
            continue
        ref = float(np.median(refs.get(unit(k), [1.0])))
        h = 0.01 * (abs(v) if abs(v) > 1e-3 * ref else ref)   # ~0: a step of the unit's scale
        try:
            dq = quantity(params.replace(**{k: v + h})) - q0
        except (ValueError, RuntimeError):
            continue
        if np.isfinite(dq) and dq != 0.0:
            effects.append((abs(dq), k))
    effects.sort(reverse=True)
    top = [k for e, k in effects[:count] if e >= 1e-3 * effects[0][0]]
    return top


def _check_mass_matrix(params, coords, M):
    w, V = np.linalg.eigh(0.5 * (M + M.T))
    if w[0] <= 1e-12 * max(w[-1], 1e-300):
        j = int(np.argmax(np.abs(V[:, 0])))
        top = _most_sensitive_parameters(
            params, lambda p: np.linalg.eigvalsh(_paper_M_K(p, with_K=False)[0])[0])
        raise SuspensionDataError(
            params.path, ", ".join(top) or coords[j],
            f"singular mass matrix (eigenvalue {w[0]:.3g}) in coordinate {coords[j]}; "
            f"the parameters with the largest effect on it: {', '.join(top) or 'none'}")


def _check_stability(params, coords, M, K):
    import scipy.linalg

    w, V = scipy.linalg.eigh(K, M)
    if w[0] > _MECHANISM_REL_TOL * max(abs(w[-1]), 1e-300):
        return
    j = int(np.argmax(np.abs(V[:, 0]) * np.sqrt(np.diag(M))))

    def lam_min(p):
        Mp, Kp = _paper_M_K(p)
        return scipy.linalg.eigh(Kp, Mp, eigvals_only=True)[0]

    top = _most_sensitive_parameters(params, lam_min)
    names = ", ".join(top) or "none"
    if w[0] < -_MECHANISM_REL_TOL * max(abs(w[-1]), 1e-300):
        what = f"unstable equilibrium: stiffness eigenvalue {w[0]:.4g} 1/s^2 < 0"
    else:
        what = (f"zero-frequency mode (mechanism): stiffness eigenvalue {w[0]:.3g} 1/s^2, "
                "nothing restrains it")
    raise SuspensionDataError(
        params.path, ", ".join(top) or coords[j],
        f"{what}, mode dominated by coordinate {coords[j]}; parameters with the largest "
        f"effect on its eigenvalue: {names}")

"""Natural frequencies, damping ratios and labelled mode shapes.

Undamped modes: generalized symmetric eigenproblem K phi = omega^2 M phi with
the total (elastic + geometric) K of the linearisation. Damped modes:
eigenvalues lambda of Drake's linearised A; each undamped mode is paired
with the eigenvalue nearest its modal-damping estimate (optimal assignment;
mass-weighted MAC with eigenvectors where that is ambiguous, see
solve_eigenproblems), giving f_d = Im(lambda)/2pi and
zeta = -Re(lambda)/|lambda|.

Energy shares: the modal kinetic energy phi^T M phi is split body by body
(M = sum_b J_b^T I_b J_b with J_b the spatial Jacobian of body b at its CG)
and, within a body, by velocity component in the body's principal axes:
  * sprung mass: v_z -> bounce, omega_x -> roll, omega_y -> pitch,
    v_y -> lateral, omega_z -> yaw (v_x -> bounce: it only appears if the
    CG is off the rotation centre, which it is not);
  * the two arms of an axle: in-phase (mirror-symmetric) part -> <axle>_hop,
    anti-phase part -> <axle>_tramp (exact split: KE_L + KE_R = KE_sym +
    KE_anti for mirror-image arms); a beam axle: v_z, omega_y, v_x -> rear_hop,
    omega_x, v_y, omega_z -> rear_tramp; the quarter car wheel -> wheel_hop;
  * power unit -> power_unit; seats -> seat.
"""

import time
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
from scipy.optimize import linear_sum_assignment

from drake_susp.vehicle.closed_form import (
    closed_form_matrices,
    compare_with_closed_form,
    paper_assumption_parameters,
)
from drake_susp.vehicle.linearize import LinearVehicleModel, LinearizeVehicle

__all__ = [
    "ModalResult",
    "ComputeModes",
    "ENERGY_CATEGORIES",
    "solve_eigenproblems",
    "modal_energy_shares",
]

ENERGY_CATEGORIES = ("bounce", "pitch", "roll", "lateral", "yaw", "front_hop", "front_tramp",
                     "rear_hop", "rear_tramp", "wheel_hop", "power_unit", "seat")


@dataclass
class ModalResult:
    """Modal analysis of one vehicle model.

    All arrays follow ``coordinates`` (the paper's generalized coordinates,
    SI: m and rad). Modes are sorted by undamped natural frequency.

    Attributes:
        model: model name or file.
        scheme: parameter scheme.
        coordinates: generalized coordinate names (n,).
        frequencies_hz: undamped natural frequencies f_n [Hz] (n,) from the
            total K (elastic + geometric: gravity and spring preloads).
        frequencies_elastic_hz: f_n [Hz] (n,) from K_elastic alone, i.e.
            the paper's stiffness without geometric stiffness (sorted
            ascending; not paired to the modes of frequencies_hz).
        damped_frequencies_hz: damped frequencies f_d = Im(lambda)/2pi [Hz]
            (n,); 0 for an overdamped mode.
        damping_ratios: zeta = -Re(lambda)/|lambda| [-] (n,); NaN for an
            overdamped mode (real eigenvalue pair).
        eigenvalues: the paired eigenvalue lambda of A [1/s] (n,).
        mode_shapes: undamped mode shapes as columns (n, n), mass-normalised
            (phi^T M phi = 1 [kg m^2 units]), sign chosen so that the entry
            of largest |phi_j| sqrt(M_jj) is positive.
        dominant_coordinates: per mode, the coordinate with the largest
            |phi_j| sqrt(M_jj).
        labels: per mode, the energy category with the largest share.
        energy_shares: per mode, dict category -> modal kinetic-energy
            fraction (sums to 1).
        M, K, B: mass, total stiffness, damping (n, n) [SI].
        K_elastic, K_geometric: split of K (see linearize).
        A: state matrix (2n, 2n) of [q; v].
        parameters: symbol -> value [SI].
        parameter_sources: symbol -> source note.
        equilibrium_residual: max |generalized force| at the equilibrium [N, N m].
        closed_form: ClosedFormCheck at the paper-assumption configuration
            (H = Hd = 0), or None.
        closed_form_actual: ClosedFormCheck with the file's own parameters
            (lists where H != 0 makes the multibody model differ), or None.
        timings: step -> seconds.
        linear_model: the LinearVehicleModel (for ride response).
    """

    model: str
    scheme: str
    coordinates: tuple
    frequencies_hz: np.ndarray
    frequencies_elastic_hz: np.ndarray
    damped_frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    eigenvalues: np.ndarray
    mode_shapes: np.ndarray
    dominant_coordinates: list
    labels: list
    energy_shares: list
    M: np.ndarray
    K: np.ndarray
    B: np.ndarray
    K_elastic: np.ndarray
    K_geometric: np.ndarray
    A: np.ndarray
    parameters: dict
    parameter_sources: dict = field(default_factory=dict)
    equilibrium_residual: float = 0.0
    closed_form: object = None
    closed_form_actual: object = None
    timings: dict = field(default_factory=dict)
    linear_model: object = None

    @property
    def num_dof(self):
        return len(self.coordinates)


def solve_eigenproblems(M, K, B, A):
    """The eigen step: undamped modes of (K, M) and the paired damped
    eigenvalues of A.

    Returns (w2, Phi, lam): omega^2 (n,) and mass-normalised Phi (n, n) from
    the symmetric generalized eigenproblem; lam (n,) the eigenvalue of A
    (upper half plane, or real for an overdamped mode) paired with each
    undamped mode. Only the eigenvalues of A are computed. Each undamped
    mode k is paired with the eigenvalue nearest its modal-damping estimate
    lambda_k = -zeta_k w_k + i w_k sqrt(1 - zeta_k^2), zeta_k = phi_k^T B
    phi_k / (2 w_k) (optimal assignment); where that choice is ambiguous
    (another eigenvalue within twice the distance) the candidates get an
    eigenvector, the null vector of lambda^2 M + lambda B + K, and are
    paired by mass-weighted MAC instead (all modes, against all candidate
    eigenvalues, if any mode is overdamped)."""
    # LAPACK directly, info checked (dsygv: Phi^T M Phi = I; dgeev without
    # eigenvectors).  Kept by measurement (fig6, n = 17, best of 7 x 300):
    # dsygv 38 us vs scipy.linalg.eigh 50 us, dgeev 206 us vs eigvals 262 us;
    # with the wrappers benchmarks/modal.py's eigen-step ratio goes from 1.78
    # to 1.9-2.3 against its target of 2.0.  The pairing below exists for the
    # same target: eig(A) with eigenvectors (475 us) and a MAC assignment
    # gives ratio 2.2-2.5; the estimate-and-assign pairing costs 85 us.  The
    # MAC route is kept as the test of this pairing (tests/vehicle/test_modes.py).
    w2, Phi, info = scipy.linalg.lapack.dsygv(K, M)
    if info != 0:
        raise np.linalg.LinAlgError(f"eigh(K, M) failed (LAPACK dsygv info {info})")
    wr, wi, _, _, info = scipy.linalg.lapack.dgeev(A, compute_vl=0, compute_vr=0)
    if info != 0:
        raise np.linalg.LinAlgError(f"eig(A) failed (LAPACK dgeev info {info})")
    lam_all = wr + 1j * wi
    return w2, Phi, lam_all[_pair_modes(M, K, B, w2, Phi, lam_all)]


def _pair_modes(M, K, B, w2, Phi, lam):
    """Index into lam of the eigenvalue paired with each undamped mode."""
    n = len(w2)
    cand = np.nonzero(lam.imag >= 0.0)[0]        # dgeev: conjugate pairs exactly
    lc = lam[cand]
    w = np.sqrt(np.maximum(w2, 0.0))
    Bm = Phi.T @ B @ Phi                                    # modal damping
    c = Bm.diagonal().copy()                                # 2 zeta w
    disc = w2 - 0.25 * c * c
    est = -0.5 * c + np.where(disc >= 0, 1j * np.sqrt(np.abs(disc)), np.sqrt(np.abs(disc)))
    # one Newton step on the Schur complement q_k(l) - sum_j (l Bm_kj)^2 / q_j(l),
    # q_j(l) = l^2 + l Bm_jj + w_j^2: the coupling by off-diagonal modal damping
    L = est[:, None]
    q = L * L + L * c[None, :] + w2[None, :]
    np.fill_diagonal(q, 1.0)
    off = (L * Bm) ** 2 / q
    np.fill_diagonal(off, 0.0)
    est = est + off.sum(axis=1) / (2.0 * est + c)
    dist = np.abs(lc[None, :] - est[:, None]) / np.maximum(w, 1e-12)[:, None]
    rows, cols = linear_sum_assignment(dist)                # rows = 0..n-1
    out = cand[cols]
    if disc.min() < 0 or (lc[cols].imag == 0.0).any():
        modes, cols_amb = np.arange(n), np.arange(len(cand))    # overdamped
    else:
        near = dist <= 2.0 * dist[rows, cols][:, None] + 1e-9
        amb = np.nonzero(near.sum(axis=1) > 1)[0]
        if len(amb) == 0:
            return out
        cols_amb = np.union1d(np.nonzero(near[amb].any(axis=0))[0], cols[amb])
        in_amb = np.zeros(len(cand), dtype=bool)
        in_amb[cols_amb] = True
        mask = in_amb[cols]
        mask[amb] = True
        modes = np.nonzero(mask)[0]
    # eigenvectors of the candidates: one inverse-iteration step on
    # (l^2 M + l B + K) x = M phi (the null vector dominates the solution)
    rhs = M @ Phi[:, modes].sum(axis=1)
    X = np.column_stack([np.linalg.solve(l * l * M + l * B + K, rhs + 0j) for l in lc[cols_amb]])
    P = Phi[:, modes]
    mac = np.abs(P.T @ M @ X) ** 2 / np.outer(
        np.einsum("ij,ij->j", P, M @ P), np.real(np.einsum("ij,ij->j", X.conj(), M @ X)))
    r2, c2 = linear_sum_assignment(-mac)
    out[modes[r2]] = cand[cols_amb[c2]]
    return out


def _body_jacobians(vp):
    """Per massive body: (LayoutBody, 6 x n spatial Jacobian at the CG, paper order)."""
    from pydrake.multibody.tree import JacobianWrtVariable

    plant = vp.plant
    ctx = plant.CreateDefaultContext()
    out = []
    for b in vp.layout.bodies:
        if b.mass <= 0.0:
            continue
        J = plant.CalcJacobianSpatialVelocity(
            ctx, JacobianWrtVariable.kV, vp.bodies[b.name].body_frame(),
            np.asarray(b.p_com, float).reshape(3, 1), plant.world_frame(), plant.world_frame())
        out.append((b, J[:, vp.q_index]))
    return out


_MIRROR = np.array([-1.0, 1.0, -1.0, 1.0, -1.0, 1.0])   # (wx, wy, wz, vx, vy, vz) under y -> -y


def modal_energy_shares(body_jacobians, phi):
    """Energy category -> fraction of the kinetic energy of mode shape phi."""
    e = dict.fromkeys(ENERGY_CATEGORIES, 0.0)
    pairs = {}
    for b, J in body_jacobians:
        u = J @ phi                                   # (wx, wy, wz, vx, vy, vz)
        w = np.concatenate([b.inertia, [b.mass] * 3])
        if b.category == "body":
            e["roll"] += w[0] * u[0] ** 2
            e["pitch"] += w[1] * u[1] ** 2
            e["yaw"] += w[2] * u[2] ** 2
            e["bounce"] += w[3] * u[3] ** 2 + w[5] * u[5] ** 2
            e["lateral"] += w[4] * u[4] ** 2
        elif b.category == "arm" and b.side == 0:
            e["wheel_hop"] += float(w @ u ** 2)
        elif b.category == "arm":
            pairs.setdefault(b.axle, {})[b.side] = (w, u)
        elif b.category == "beam":
            e["rear_hop"] += w[1] * u[1] ** 2 + w[3] * u[3] ** 2 + w[5] * u[5] ** 2
            e["rear_tramp"] += w[0] * u[0] ** 2 + w[2] * u[2] ** 2 + w[4] * u[4] ** 2
        elif b.category == "power_unit":
            e["power_unit"] += float(w @ u ** 2)
        elif b.category == "seat":
            e["seat"] += float(w @ u ** 2)
    for axle, sides in pairs.items():
        (w, uL), (_, uR) = sides[1], sides[-1]
        s = 0.5 * (uL + _MIRROR * uR)
        a = 0.5 * (uL - _MIRROR * uR)
        e[f"{axle}_hop"] += 2.0 * float(w @ s ** 2)
        e[f"{axle}_tramp"] += 2.0 * float(w @ a ** 2)
    total = sum(e.values())
    return {k: v / total for k, v in e.items() if v / total > 1e-12}


def ComputeModes(model, *, closed_form_check=True):
    """Modal analysis of a vehicle model.

    Args:
        model: shipped model name ('kunchev_fig1' ... 'kunchev_fig6',
            'quarter_car'), a parameter file path, VehicleParameters, or an
            existing LinearVehicleModel.
        closed_form_check: also compare Drake's M, K_elastic, B with the
            paper's closed form (closed_form module), both at the
            paper-assumption configuration (H = Hd = 0) and with the file's
            own parameters.

    Returns: ModalResult.
    """
    lm = model if isinstance(model, LinearVehicleModel) else LinearizeVehicle(model)
    params = lm.params
    n = lm.num_dof
    timings = dict(lm.timings)

    t0 = time.perf_counter()
    Ksym = 0.5 * (lm.K + lm.K.T)
    w2, Phi, lam_m = solve_eigenproblems(lm.M, Ksym, lm.B, lm.A)
    w2_el = scipy.linalg.eigh(0.5 * (lm.K_elastic + lm.K_elastic.T), lm.M, eigvals_only=True,
                              check_finite=False)
    timings["eigen"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    scale = np.sqrt(np.diag(lm.M))
    dominant_index = np.argmax(np.abs(Phi) * scale[:, None], axis=0)
    Phi *= np.where(Phi[dominant_index, np.arange(n)] < 0, -1.0, 1.0)
    f_n = np.sqrt(np.maximum(w2, 0.0)) / (2 * np.pi)
    f_el = np.sqrt(np.maximum(w2_el, 0.0)) / (2 * np.pi)
    f_d = np.abs(lam_m.imag) / (2 * np.pi)
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(np.abs(lam_m.imag) > 0, -lam_m.real / np.abs(lam_m), np.nan)
    bj = _body_jacobians(lm.vehicle)
    shares = [modal_energy_shares(bj, Phi[:, k]) for k in range(n)]
    labels = [max(s, key=s.get) for s in shares]
    dominant = [lm.coordinates[int(j)] for j in dominant_index]
    timings["labelling"] = time.perf_counter() - t0

    cf = cf_actual = None
    if closed_form_check:
        t0 = time.perf_counter()
        pa = paper_assumption_parameters(params)
        lm0 = lm if pa is params else LinearizeVehicle(pa)
        cf = compare_with_closed_form(lm0.coordinates, lm0.M, lm0.K_elastic, lm0.B,
                                      closed_form_matrices(pa),
                                      note="paper assumptions: H = Hd = Hd_i = 0")
        cf_actual = compare_with_closed_form(lm.coordinates, lm.M, lm.K_elastic, lm.B,
                                             closed_form_matrices(params),
                                             note="parameters as in the file")
        timings["closed_form_check"] = time.perf_counter() - t0

    return ModalResult(
        model=str(params.path), scheme=params.scheme, coordinates=lm.coordinates,
        frequencies_hz=f_n, frequencies_elastic_hz=f_el, damped_frequencies_hz=f_d,
        damping_ratios=zeta,
        eigenvalues=lam_m, mode_shapes=Phi, dominant_coordinates=dominant, labels=labels,
        energy_shares=shares, M=lm.M, K=lm.K, B=lm.B, K_elastic=lm.K_elastic,
        K_geometric=lm.K_geometric, A=lm.A, parameters=dict(params.values),
        parameter_sources=dict(params.sources),
        equilibrium_residual=lm.equilibrium.residual_norm, closed_form=cf,
        closed_form_actual=cf_actual, timings=timings, linear_model=lm)

"""Frequency response of linear state-space models and ride response to road roughness.

Model: x' = A x + B u, y = C x + D u (continuous time, SI units). The FRF is
H(f) = C (j*omega*I - A)^-1 B + D with omega = 2*pi*f, f in Hz.

Road input: each track (wheel path) is a stationary random ISO 8608 profile;
the wheels on one track see delayed copies of it (delay tau_k = offset_k/V).
Tracks are mutually uncorrelated unless a coherence is given. The one-sided
output PSD is

    S_y(f) = G_d(f) · sum_p sum_q gamma_pq(n) · H_p(f) · conj(H_q(f))

with H_p = sum_{k in track p} H[:, k]·(j*omega)^r_k·exp(-j*omega*tau_k)
(r_k = 1 for a road-velocity input, 0 for a road-displacement input),
gamma_pp = 1, gamma_pq = coherence(n = f/V) for p != q, and G_d(f) the
temporal road PSD [m^2/Hz].
"""

from dataclasses import dataclass

import numpy as np

from drake_susp.core.errors import SuspensionDataError
from drake_susp.ride.iso2631 import weighting_response
from drake_susp.ride.iso8608 import temporal_psd

__all__ = [
    "state_space_frf",
    "road_input_frf",
    "RideResponse",
    "rms_response_to_road",
]

_SOURCE = "ride FRF"
# Above this eigenvector condition number the modal route is not trusted.
_EIG_COND_MAX = 1e8


def _as_matrices(A, B, C, D):
    """Validate shapes: A (n, n), B (n, m), C (p, n), D (p, m) (None -> zeros)."""
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.atleast_2d(np.asarray(B, dtype=float))
    C = np.atleast_2d(np.asarray(C, dtype=float))
    if D is None:
        D = np.zeros((C.shape[0], B.shape[1]))
    D = np.atleast_2d(np.asarray(D, dtype=float))
    n = A.shape[0]
    if A.shape != (n, n):
        raise SuspensionDataError(_SOURCE, "A", f"must be square, got {A.shape}")
    if B.shape[0] != n or C.shape[1] != n or D.shape != (C.shape[0], B.shape[1]):
        raise SuspensionDataError(
            _SOURCE, "B/C/D",
            f"inconsistent shapes A{A.shape} B{B.shape} C{C.shape} D{D.shape}")
    return A, B, C, D


def state_space_frf(A, B, C, D, f_hz, method="auto"):
    """FRF C(j*omega*I - A)^-1 B + D as a complex array (n_f, n_out, n_in).

    Args:
        f_hz: frequencies [Hz].
        method: "eig" (modal: one eigen-decomposition of A, then a vectorised
            sum over modes), "solve" (one batched linear solve per frequency)
            or "auto" (eig unless A is defective / ill-conditioned).
    """
    A, B, C, D = _as_matrices(A, B, C, D)
    s = 2j * np.pi * np.asarray(f_hz, dtype=float).ravel()
    if method not in ("auto", "eig", "solve"):
        raise SuspensionDataError(_SOURCE, "method", f"unknown method {method!r}")
    n = A.shape[0]
    if n == 0:
        return np.broadcast_to(D.astype(complex), (s.size,) + D.shape).copy()
    if method != "solve":
        lam, V = np.linalg.eig(A)
        if method == "eig" or np.linalg.cond(V) < _EIG_COND_MAX:
            cv = C @ V
            wb = np.linalg.solve(V, B)
            modal = 1.0 / (s[:, None] - lam[None, :])
            return np.einsum("ok,fk,ki->foi", cv, modal, wb) + D
    eye = np.eye(n)
    x = np.linalg.solve(s[:, None, None] * eye - A, np.broadcast_to(B, (s.size,) + B.shape))
    return np.einsum("ok,fki->foi", C, x) + D


def _derivative_orders(rate_inputs, n_in):
    """Input index -> order r of the road derivative it carries (0 = height)."""
    orders = np.zeros(n_in, dtype=int)
    if rate_inputs is None:
        return orders
    items = rate_inputs.items() if isinstance(rate_inputs, dict) else ((k, 1) for k in rate_inputs)
    for k, r in items:
        if not 0 <= int(k) < n_in:
            raise SuspensionDataError(_SOURCE, "rate_inputs", f"input index {k} out of range")
        orders[int(k)] = int(r)
    return orders


def road_input_frf(A, B, C, D, f_hz, delays_s, inputs=None, rate_inputs=None):
    """FRF (n_f, n_out) from one road track to the outputs.

    H_eff(f) = sum_k H[:, :, i_k](f)·(j*omega)^r_k·exp(-j*omega*tau_k).

    Args:
        delays_s: delay tau_k [s] of each track input (0 for the leading wheel,
            wheelbase/V for the one behind).
        inputs: input indices i_k matching ``delays_s`` (default 0..len-1).
        rate_inputs: inputs that carry the road *velocity* [m/s] rather than
            the height [m]: a set of indices (order 1) or a dict index -> order.
    """
    return _track_frfs(state_space_frf(A, B, C, D, f_hz), f_hz,
                       [list(np.atleast_1d(delays_s))],
                       None if inputs is None else [list(np.atleast_1d(inputs))],
                       rate_inputs)[:, :, 0]


def _track_frfs(H, f_hz, track_delays_s, track_inputs, rate_inputs):
    """Effective FRF per track, (n_f, n_out, n_tracks)."""
    n_in = H.shape[2]
    if track_inputs is None:
        start, track_inputs = 0, []
        for delays in track_delays_s:
            track_inputs.append(list(range(start, start + len(delays))))
            start += len(delays)
    if len(track_inputs) != len(track_delays_s):
        raise SuspensionDataError(_SOURCE, "track_inputs", "one input list per track needed")
    orders = _derivative_orders(rate_inputs, n_in)
    jw = 2j * np.pi * np.asarray(f_hz, dtype=float).ravel()
    out = np.zeros(H.shape[:2] + (len(track_delays_s),), dtype=complex)
    for p, (delays, idx) in enumerate(zip(track_delays_s, track_inputs)):
        if len(delays) != len(idx):
            raise SuspensionDataError(
                _SOURCE, "track_delays_s", f"track {p}: {len(delays)} delays for {len(idx)} inputs")
        for tau, i in zip(delays, idx):
            if not 0 <= int(i) < n_in:
                raise SuspensionDataError(_SOURCE, "track_inputs", f"input index {i} out of range")
            factor = jw ** orders[int(i)] * np.exp(-jw * float(tau))
            out[:, :, p] += H[:, :, int(i)] * factor[:, None]
    return out


@dataclass
class RideResponse:
    """Stationary response of a linear model to ISO 8608 road roughness.

    Attributes:
        f_hz: frequency grid [Hz], (n_f,).
        psd: one-sided output PSD [unit^2/Hz], (n_f, n_out); weighted by
            |W(f)|^2 for outputs with a weighting.
        rms: RMS per output [unit], (n_out,) = sqrt(trapezoid of psd over f_hz).
        names: output names, (n_out,).
        weighting: ISO 2631-1 weighting per output (None = unweighted).
        track_frf: effective FRF per track [unit/m], (n_f, n_out, n_tracks).
        road_psd: temporal road PSD G_d(f) [m^2/Hz], (n_f,).
        road_class, speed: the road class and speed [m/s] used.
    """

    f_hz: np.ndarray
    psd: np.ndarray
    rms: np.ndarray
    names: tuple
    weighting: tuple
    track_frf: np.ndarray
    road_psd: np.ndarray
    road_class: object
    speed: float


def rms_response_to_road(A, B, C, D, f_hz, road_class, speed, track_delays_s,
                         weighting=None, *, track_inputs=None, rate_inputs=None,
                         track_coherence=None, n_band=None, output_names=None):
    """RMS output response to a random road of an ISO 8608 class at speed V.

    Args:
        f_hz: frequency grid [Hz] (all > 0) for the trapezoidal integral; it
            must cover the response band and resolve the resonances (a log
            grid of a few thousand points is usually ample).
        road_class: class letter 'A'..'H' or G_d(n0) [m^3].
        speed: V [m/s].
        track_delays_s: per track, the delays [s] of its inputs, e.g.
            ``[[0, L/V], [0, L/V]]`` for (FL, RL) and (FR, RR).
        weighting: None, a weighting name for every output, or one entry
            (name or None) per output. Weight acceleration outputs only.
        track_inputs: per track, the input indices (default: consecutive
            inputs in the order of ``track_delays_s``). Inputs on no track
            (e.g. actuator forces) are not excited.
        rate_inputs: inputs carrying road velocity, see :func:`road_input_frf`.
        track_coherence: None (tracks uncorrelated), a number in [0, 1] or a
            callable gamma(n [cycle/m]) giving the (real) coherence between
            any two distinct tracks.
        n_band: optional (n_low, n_high) [cycle/m]; the road PSD is zero
            outside it.
        output_names: names of the outputs (default "y0", "y1", ...).
    """
    A, B, C, D = _as_matrices(A, B, C, D)
    f = np.asarray(f_hz, dtype=float).ravel()
    if f.size < 2 or np.any(f <= 0.0) or np.any(np.diff(f) <= 0.0):
        raise SuspensionDataError(_SOURCE, "f_hz", "need >= 2 increasing positive frequencies")
    speed = float(speed)
    n_out = C.shape[0]
    names = tuple(output_names) if output_names is not None else tuple(
        f"y{i}" for i in range(n_out))
    if len(names) != n_out:
        raise SuspensionDataError(_SOURCE, "output_names", f"need {n_out} names")
    if weighting is None or isinstance(weighting, str):
        weights = (weighting,) * n_out
    else:
        weights = tuple(weighting)
        if len(weights) != n_out:
            raise SuspensionDataError(_SOURCE, "weighting", f"need {n_out} entries")

    Hp = _track_frfs(state_space_frf(A, B, C, D, f), f, track_delays_s, track_inputs,
                     rate_inputs)
    road = temporal_psd(f, road_class, speed)
    n = f / speed
    if n_band is not None:
        road = np.where((n >= n_band[0]) & (n <= n_band[1]), road, 0.0)

    auto = np.sum(np.abs(Hp) ** 2, axis=2)
    if track_coherence is not None and Hp.shape[2] > 1:
        gamma = track_coherence(n) if callable(track_coherence) else track_coherence
        gamma = np.broadcast_to(np.asarray(gamma, dtype=float), f.shape)
        if np.any(gamma < 0.0) or np.any(gamma > 1.0):
            raise SuspensionDataError(_SOURCE, "track_coherence", "must lie in [0, 1]")
        total = np.sum(Hp, axis=2)
        cross = np.abs(total) ** 2 - auto  # sum over p != q of H_p conj(H_q)
        auto = auto + gamma[:, None] * cross
    psd = road[:, None] * auto
    for i, name in enumerate(weights):
        if name is not None:
            psd[:, i] *= np.abs(weighting_response(f, name)) ** 2
    rms = np.sqrt(np.trapezoid(psd, f, axis=0))
    return RideResponse(f_hz=f, psd=psd, rms=rms, names=names, weighting=weights,
                        track_frf=Hp, road_psd=road, road_class=road_class, speed=speed)

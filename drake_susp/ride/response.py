"""Road-input frequency response and ISO 8608 random-road RMS of the
linearised vehicle models, through the drake_susp.ride module.

Inputs (from Drake Linearize of the vehicle Diagram, see plants and
linearize): the road height u_k [m] under each wheel k followed by its rate
du_k/dt [m/s]. The rate inputs only matter where the tyre has damping.

Outputs (SI, ISO 8855 axes, paper sign conventions):
  * ``bounce_acc`` z0'' [m/s^2], ``pitch_acc`` psi0'' (nose up) [rad/s^2],
    ``roll_acc`` phi0'' [rad/s^2] of the sprung mass at its CG (those that
    exist in the model);
  * ``travel_<wheel>``: main spring compression (bump positive) [m];
  * ``tyre_load_<wheel>``: dynamic tyre load, increase of the vertical
    contact force [N].

Random road: each wheel track (left: FL, RL; right: FR, RR) is an ISO 8608
profile of the given class; the rear wheel sees the front one delayed by
wheelbase / V; the two tracks are uncorrelated (or with the coherence
given). ISO 2631-1 Wk weighting is applied to the bounce acceleration.

The time-domain ride simulation is drake_susp.dynamics.vehicle_ride.
"""

from dataclasses import dataclass

import numpy as np

from drake_susp.vehicle.plants import spring_length_gradient
from drake_susp.ride.frf import rms_response_to_road, state_space_frf
from drake_susp.ride.iso8608 import ISO8608_BAND

__all__ = [
    "RoadInputModel",
    "MakeRoadInputModel",
    "road_frf",
    "heave_transmissibility",
    "RideRms",
    "ride_rms",
    "wheel_offsets",
]

# Default ride_rms grid over the ISO 8608 band, log-spaced points per decade
# (the RMS of the lightly damped Fig. 6 bushing modes converges to ~3e-4).
_POINTS_PER_DECADE = 2000


def wheel_offsets(wheel_x):
    """Distance [m] each contact point trails the foremost one; divided by
    the speed V it is the delay with which the wheel sees the road."""
    wheel_x = np.asarray(wheel_x, float)
    return np.max(wheel_x) - wheel_x


@dataclass
class RoadInputModel:
    """State-space model x' = A x + B u, y = C x + D u of the road response.

    Attributes:
        A: (2n, 2n) state matrix of x = [q; v] (paper order).
        B: (2n, 2 n_w) input matrix: road heights [m] then rates [m/s].
        C, D: output matrices (n_out, 2n), (n_out, 2 n_w).
        output_names, output_units: per output.
        wheels: wheel names (FR, FL, RR, RL / W).
        wheel_x: design x of each contact point [m].
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    output_names: tuple
    output_units: tuple
    wheels: tuple
    wheel_x: np.ndarray

    @property
    def num_wheels(self):
        return len(self.wheels)

    def wheelbase(self):
        """Front-to-rear contact distance [m] (0 for the quarter car)."""
        return float(np.max(self.wheel_x) - np.min(self.wheel_x))

    def tracks(self, speed):
        """(track_delays_s, track_inputs, rate_inputs) for the ride module."""
        nw = self.num_wheels
        rate = set(range(nw, 2 * nw))
        if nw == 1:
            return [[0.0, 0.0]], [[0, 1]], rate
        delay = wheel_offsets(self.wheel_x) / speed
        delays, inputs = [], []
        for side in ("L", "R"):
            ks = [k for k, w in enumerate(self.wheels) if w.endswith(side)]
            tau = [float(delay[k]) for k in ks]
            delays.append(tau + tau)
            inputs.append(ks + [nw + k for k in ks])
        return delays, inputs, rate


def MakeRoadInputModel(linear_model):
    """Road-input state-space model of a LinearVehicleModel."""
    lm = linear_model
    vp = lm.vehicle
    n = lm.num_dof
    nw = len(lm.wheels)
    ctx = vp.plant.CreateDefaultContext()
    rows, drows, names, units = [], [], [], []
    for coord, name, unit in (("z0", "bounce_acc", "m/s^2"), ("z_s", "bounce_acc", "m/s^2"),
                              ("psi0", "pitch_acc", "rad/s^2"),
                              ("phi0", "roll_acc", "rad/s^2")):
        if coord in lm.coordinates:
            i = lm.coordinates.index(coord)
            rows.append(lm.A[n + i])
            drows.append(lm.B_road[n + i])
            names.append(name)
            units.append(unit)
    for s in vp.layout.springs:
        if s.role == "spring":
            g = spring_length_gradient(vp, ctx, s)[vp.q_index]
            rows.append(np.concatenate([-g, np.zeros(n)]))
            drows.append(np.zeros(2 * nw))
            names.append(f"travel_{s.name.split('_')[-1]}")
            units.append("m")
    for s in vp.layout.springs:
        if s.role == "tyre":
            g = spring_length_gradient(vp, ctx, s)[vp.q_index]
            k = lm.wheels.index(s.wheel)
            d = np.zeros(2 * nw)
            d[k], d[nw + k] = s.stiffness_N_per_m, s.damping_N_s_per_m
            rows.append(np.concatenate([-s.stiffness_N_per_m * g, -s.damping_N_s_per_m * g]))
            drows.append(d)
            names.append(f"tyre_load_{s.wheel}")
            units.append("N")
    return RoadInputModel(lm.A, lm.B_road, np.array(rows), np.array(drows), tuple(names),
                          tuple(units), lm.wheels, lm.wheel_x)


def road_frf(rim, f_hz):
    """FRF (n_f, n_out, n_w) from the road height under each wheel [m] to the
    outputs, the road rate input being the derivative of the height."""
    H = state_space_frf(rim.A, rim.B, rim.C, rim.D, f_hz)
    nw = rim.num_wheels
    jw = 2j * np.pi * np.asarray(f_hz, float).ravel()
    return H[:, :, :nw] + H[:, :, nw:] * jw[:, None, None]


def heave_transmissibility(rim, f_hz, speed=None):
    """FRF (n_f, n_out) for the same road height under every wheel; with a
    speed V [m/s] the rear wheels see it delayed by wheelbase / V."""
    H = road_frf(rim, f_hz)
    jw = 2j * np.pi * np.asarray(f_hz, float).ravel()
    out = np.zeros(H.shape[:2], dtype=complex)
    delay = np.zeros(rim.num_wheels) if speed is None else \
        wheel_offsets(rim.wheel_x) / float(speed)
    for k in range(rim.num_wheels):
        out += H[:, :, k] * np.exp(-jw * delay[k])[:, None]
    return out


@dataclass
class RideRms:
    """RMS response to an ISO 8608 road.

    Attributes:
        road_class: class letter.
        speed: V [m/s].
        rms: output name -> RMS [output unit]; ``bounce_acc_Wk`` is the
            ISO 2631-1 Wk-weighted RMS vertical acceleration a_w [m/s^2].
        units: output name -> unit.
        response: the drake_susp.ride RideResponse (weighted run).
    """

    road_class: str
    speed: float
    rms: dict
    units: dict
    response: object


def _band_grid(speed):
    """Log grid [Hz] over the ISO 8608 band at speed V: n_low V .. n_high V,
    _POINTS_PER_DECADE per decade; the ends are moved inwards by 1e-12 so
    that f / V stays inside the band after rounding."""
    lo, hi = (n * speed for n in ISO8608_BAND)
    num = int(np.ceil(_POINTS_PER_DECADE * np.log10(hi / lo))) + 1
    return np.geomspace(lo * (1.0 + 1e-12), hi * (1.0 - 1e-12), num)


def ride_rms(rim, road_class="C", speed=20.0, f_hz=None, track_coherence=None):
    """RMS of every output and the Wk-weighted bounce acceleration.

    ``f_hz``: integration grid [Hz]; default: the ISO 8608 band (road PSD
    non-zero) at this speed, 2000 log-spaced points per decade."""
    f = _band_grid(float(speed)) if f_hz is None else np.asarray(f_hz, float)
    delays, inputs, rate = rim.tracks(float(speed))
    names = list(rim.output_names)
    C, D = rim.C, rim.D
    weights = [None] * len(names)
    units = dict(zip(rim.output_names, rim.output_units))
    if "bounce_acc" in names:
        i = names.index("bounce_acc")
        C = np.vstack([C, C[i]])
        D = np.vstack([D, D[i]])
        names.append("bounce_acc_Wk")
        weights.append("Wk")
        units["bounce_acc_Wk"] = "m/s^2"
    resp = rms_response_to_road(rim.A, rim.B, C, D, f, road_class, float(speed), delays,
                                weighting=weights, track_inputs=inputs, rate_inputs=rate,
                                track_coherence=track_coherence, n_band=ISO8608_BAND,
                                output_names=names)
    return RideRms(str(road_class), float(speed), dict(zip(names, map(float, resp.rms))), units,
                   resp)

"""Road-input FRFs and ISO 8608 RMS through the ride module."""

import functools

import numpy as np
import pytest

from drake_susp.vehicle import LinearizeVehicle, load_vehicle_parameters
from drake_susp.ride.response import MakeRoadInputModel, heave_transmissibility, ride_rms, road_frf
from drake_susp.ride.iso2631 import weighting_response
from drake_susp.ride.iso8608 import ISO8608_BAND, temporal_psd

@functools.lru_cache(maxsize=None)
def linear_model(name):
    return LinearizeVehicle(load_vehicle_parameters(name))


def _quarter_closed_form(v, f):
    """Body acceleration and tyre load per road height, solved by hand."""
    s = 2j * np.pi * f
    ms, mu, ks, cs, kt, ct = (v[k] for k in ("m_s", "m_u", "k_s", "c_s", "k_t", "c_t"))
    a11, a12 = ms * s ** 2 + cs * s + ks, -(cs * s + ks)
    a22 = mu * s ** 2 + (cs + ct) * s + ks + kt
    rhs = ct * s + kt
    det = a11 * a22 - a12 * a12
    zs = -a12 * rhs / det
    zu = a11 * rhs / det
    return s ** 2 * zs, zs - zu, (kt + ct * s) * (1.0 - zu)


def test_quarter_car_frf_matches_hand_solution():
    lm = linear_model("quarter_car")
    rim = MakeRoadInputModel(lm)
    f = np.logspace(-1, 2, 200)
    H = road_frf(rim, f)[:, :, 0]
    acc, travel, load = _quarter_closed_form(lm.params.values, f)
    names = rim.output_names
    assert np.allclose(H[:, names.index("bounce_acc")], acc, rtol=1e-9)
    # travel = compression = z_u - z_s
    assert np.allclose(H[:, names.index("travel_W")], -travel, rtol=1e-9)
    assert np.allclose(H[:, names.index("tyre_load_W")], load, rtol=1e-9)


def test_quarter_car_rms_matches_direct_integral():
    lm = linear_model("quarter_car")
    rim = MakeRoadInputModel(lm)
    f = np.logspace(-1, 2, 4000)
    V = 25.0
    out = ride_rms(rim, "D", V, f_hz=f)
    acc, _, _ = _quarter_closed_form(lm.params.values, f)
    n = f / V
    G = np.where((n >= ISO8608_BAND[0]) & (n <= ISO8608_BAND[1]), temporal_psd(f, "D", V), 0.0)
    direct = np.sqrt(np.trapezoid(np.abs(acc) ** 2 * G, f))
    direct_w = np.sqrt(np.trapezoid(np.abs(acc * weighting_response(f, "Wk")) ** 2 * G, f))
    assert out.rms["bounce_acc"] == pytest.approx(direct, rel=1e-9)
    assert out.rms["bounce_acc_Wk"] == pytest.approx(direct_w, rel=1e-9)
    # one road class up is 4x the PSD: RMS doubles
    assert ride_rms(rim, "E", V, f_hz=f).rms["bounce_acc"] == pytest.approx(2 * direct, rel=1e-9)


def test_identical_tracks_do_not_excite_roll():
    lm = linear_model("kunchev_fig2")
    rim = MakeRoadInputModel(lm)
    f = np.logspace(-1, 2, 800)
    coherent = ride_rms(rim, "C", 20.0, f_hz=f, track_coherence=1.0)
    independent = ride_rms(rim, "C", 20.0, f_hz=f)
    assert coherent.rms["roll_acc"] < 1e-9 * independent.rms["roll_acc"]
    assert coherent.rms["bounce_acc"] > independent.rms["bounce_acc"]


def test_heave_input_static_limits():
    """Very slow equal road rise: no suspension travel, no dynamic tyre load
    (the car moves up rigidly); one wheel alone loads the diagonal (warp)."""
    lm = linear_model("kunchev_fig1")
    rim = MakeRoadInputModel(lm)
    f = np.array([1e-4])
    H = heave_transmissibility(rim, f)
    for i, name in enumerate(rim.output_names):
        if name.startswith(("travel_", "tyre_load_")):
            assert abs(H[0, i]) < 1e-5 * (1.0 if name.startswith("travel") else 2e5)
    Hw = road_frf(rim, f)[0]
    k = rim.wheels.index("FL")
    loads = {w: Hw[rim.output_names.index(f"tyre_load_{w}"), k].real for w in rim.wheels}
    assert loads["FL"] > 0 and loads["RR"] > 0 and loads["FR"] < 0 and loads["RL"] < 0
    assert sum(loads.values()) == pytest.approx(0.0, abs=1e-3 * loads["FL"])

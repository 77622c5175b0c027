"""Ride simulation of the vehicle models: full plant vs linearisation,
time-domain vs frequency-domain comfort, determinism."""

import numpy as np
import pytest

from drake_susp.core.errors import UsageError
from drake_susp.dynamics.vehicle_ride import RunRideSimulation, iso_road_spec
from drake_susp.ride.response import MakeRoadInputModel, ride_rms
from drake_susp.vehicle.linearize import LinearizeVehicle


@pytest.fixture(scope="module")
def quarter():
    return LinearizeVehicle("quarter_car")


def test_quarter_car_full_plant_equals_linear_system(quarter):
    """Vertical quarter car on a class C road at 20 m/s: every element is
    linear along a fixed vertical line and the tyre never lifts off, so the
    preloaded MultibodyPlant with the thin-disc tyre and the LinearSystem
    from Drake's Linearize give the same logged trajectory."""
    road = iso_road_spec("C", 3, fade_m=2.0)
    full = RunRideSimulation("quarter_car", road, 20.0, 0.5, "full", linear_model=quarter,
                             integrator={"integrator": "runge_kutta5", "accuracy": 1e-9})
    lin = RunRideSimulation("quarter_car", road, 20.0, 0.5, "linear", linear_model=quarter,
                            integrator={"integrator": "runge_kutta5", "accuracy": 1e-9})
    assert np.array_equal(full.log.t_s, lin.log.t_s)
    assert np.max(np.abs(full.log["road_z_W_m"])) > 1e-3          # the road really moves
    for col in ("z_s_m", "z_u_m", "bounce_acc_mps2", "tyre_load_W_N", "travel_W_m"):
        a, b = full.log[col], lin.log[col]
        assert np.max(np.abs(a - b)) < 1e-5 * np.max(np.abs(b)), col
    assert np.all(full.log["in_contact_W_1"] == 1.0)


def test_time_domain_comfort_matches_the_psd_route(quarter):
    """a_w of the bounce acceleration from a 60 s class C run agrees with the
    frequency-domain ride_rms of the same linear model to sampling error
    (one realisation: a few per cent)."""
    res = RunRideSimulation("quarter_car", iso_road_spec("C", 1, fade_m=0.0), 20.0, 60.0,
                            "linear", linear_model=quarter)
    psd = ride_rms(MakeRoadInputModel(quarter), "C", 20.0)
    # drop the first 10 s (the Wk filter's 0.4 Hz start-up) from the time route
    from drake_susp.ride.iso2631 import weight_time_signal
    aw = weight_time_signal(res.log.t_s, res.log["bounce_acc_mps2"], "Wk")[10000:]
    assert np.sqrt(np.mean(aw**2)) == pytest.approx(psd.rms["bounce_acc_Wk"], rel=0.1)
    assert res.metrics.a_w_mps2 == pytest.approx(psd.rms["bounce_acc_Wk"], rel=0.15)
    load = res.log["tyre_load_W_N"]
    assert np.std(load) == pytest.approx(psd.rms["tyre_load_W"], rel=0.1)


def test_bad_ride_arguments(quarter):
    for kw in ({"speed_mps": -1.0}, {"duration_s": -2.0}, {"model": "cubic"}):
        args = dict(vehicle="quarter_car", road="flat", speed_mps=10.0, duration_s=1.0,
                    linear_model=quarter)
        args.update(kw)
        with pytest.raises(UsageError):
            RunRideSimulation(**args)

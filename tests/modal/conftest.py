"""Shared fixtures for the modal tests (models are cached per session)."""

import functools

import pytest

from drake_susp.modal import LinearizeVehicle, load_vehicle_parameters

KUNCHEV = tuple(f"kunchev_fig{i}" for i in range(1, 7))


@functools.lru_cache(maxsize=None)
def linear_model(name):
    return LinearizeVehicle(load_vehicle_parameters(name))


@pytest.fixture(params=KUNCHEV)
def kunchev_name(request):
    return request.param

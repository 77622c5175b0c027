"""sweep._gradient_stencil (dMR/ds of the wheel rate) against numpy's own
route: np.unique of the sweep parameters, then np.gradient(edge_order=2)."""

import numpy as np
import pytest

from drake_susp.kinematics.sweep import _gradient_stencil


def numpy_route(s, y):
    s_unique, inverse = np.unique(s, return_inverse=True)
    if len(s_unique) < 3:
        return np.full(len(s), np.nan)
    y_unique = np.zeros(len(s_unique))
    y_unique[inverse] = y
    return np.gradient(y_unique, s_unique, edge_order=2)[inverse]


@pytest.mark.parametrize("case", ["sweep", "descending", "random", "repeats", "two values"])
def test_stencil_matches_unique_then_gradient(case):
    rng = np.random.default_rng(3)
    s = {"sweep": np.concatenate([[0.0], np.linspace(-0.08, 0.08, 101)]),
         "descending": np.concatenate([[0.0], np.linspace(0.05, -0.03, 40)]),
         "random": rng.normal(size=25),
         "repeats": np.array([0.0, 0.3, 0.3, -0.1, 0.0, 0.2, -0.1]),
         "two values": np.array([0.0, 1.0, 1.0, 0.0])}[case]
    y = np.sin(7.0 * s) + 0.1 * rng.normal(size=len(s))
    # repeated parameters carry one value (the sweep's repeated points agree)
    first = {v: y[i] for i, v in reversed(list(enumerate(s)))}
    y = np.array([first[v] for v in s])
    got, ref = _gradient_stencil(s)(y), numpy_route(s, y)
    if case == "two values":
        assert np.all(np.isnan(got)) and np.all(np.isnan(ref))
    else:
        np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12)
        assert np.all(np.isfinite(got))


def test_stencil_is_exact_on_a_parabola():
    """Second-order stencils differentiate a quadratic exactly, ends included."""
    s = np.concatenate([[0.0], np.sort(np.random.default_rng(5).uniform(-1, 1, 30))])
    np.testing.assert_allclose(_gradient_stencil(s)(3 * s ** 2 - s + 2), 6 * s - 1, atol=1e-10)

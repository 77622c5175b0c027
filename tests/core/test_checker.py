"""Checker.numbers (its one-pass common case) accepts and refuses exactly
what Checker.number accepts and refuses element by element."""

import math

import pytest
from hypothesis import given, settings, strategies as st

from drake_susp.core.errors import SuspensionDataError
from drake_susp.core.schema import MAX_INTEGER, Checker

_edge = st.sampled_from([0, -0.0, 1e308, -1e308, math.inf, -math.inf, math.nan,
                         MAX_INTEGER, MAX_INTEGER + 1, -MAX_INTEGER - 1, 10 ** 400,
                         True, False, None, "1.0", [1.0], 1e4, 1e5, -2e5])
_value = st.floats(allow_nan=True) | st.integers() | _edge


def _one_by_one(checker, values, quantity, scale):
    try:
        return [checker.number(v, f"p[{i}]", quantity, scale) for i, v in enumerate(values)]
    except SuspensionDataError as exc:
        return str(exc)


@settings(max_examples=300, deadline=None)
@given(values=st.lists(_value, min_size=3, max_size=3),
       quantity=st.sampled_from(["length", "mass", "factor", "stiffness"]),
       scale=st.sampled_from([1.0, 1e-3, 1e3]))
def test_numbers_agrees_with_number(values, quantity, scale):
    checker = Checker("f.yaml")
    expected = _one_by_one(checker, values, quantity, scale)
    try:
        got = checker.numbers(values, "p", 3, quantity, scale)
    except SuspensionDataError as exc:
        got = str(exc)
    assert got == expected


def test_numbers_names_the_element():
    with pytest.raises(SuspensionDataError, match=r"p\[1\].*expected a finite number"):
        Checker("f.yaml").numbers([1.0, math.nan, 2.0], "p", 3, "length", 1e-3)

"""Range options close at their end point."""

import numpy as np
import pytest

from drake_susp.cli.common import parse_range


def test_range_that_the_step_divides():
    notes = []
    v = parse_range("-80:80:1", note=notes.append)
    assert len(v) == 161 and v[0] == -80 and v[-1] == 80 and not notes
    v = parse_range("0:0.3:0.1", note=notes.append)
    assert v[-1] == 0.3 and len(v) == 4 and not notes       # round-off: no extra point


def test_range_closes_at_its_end_with_a_shorter_step():
    """The issue's --roll -6.676:6.676:0.1: 134 steps of 0.1 then 0.052."""
    notes = []
    v = parse_range("-6.676:6.676:0.1", "roll", note=notes.append)
    assert v[-1] == 6.676 and len(v) == 135
    np.testing.assert_allclose(np.diff(v)[:-1], 0.1)
    assert np.diff(v)[-1] == pytest.approx(0.052)
    assert len(notes) == 1 and "0.052" in notes[0] and "--roll" in notes[0]

"""The one-pass reader agrees with PyYAML's own SafeLoader constructor
(the independent route) on every shipped file, on YAML 1.1's odd scalars
and on random documents in every dump style; anything unusual is left to
the full route, whose messages are unchanged."""

import math
from importlib import resources

import pytest
import yaml
from hypothesis import given, settings, strategies as st

from drake_susp.core.errors import SuspensionDataError
from drake_susp.core.yamlio import _Fallback, _fast_parse, parse_yaml_text

REFERENCE = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _same(a, b):
    """Equal, with the same types all the way down (NaN equals NaN)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and math.isnan(a):
        return math.isnan(b)
    return a == b


def _shipped():
    root = resources.files("drake_susp") / "data"
    return sorted(str(p) for kind in root.iterdir() if kind.is_dir()
                  for p in kind.iterdir() if p.name.endswith(".yaml"))


@pytest.mark.parametrize("path", _shipped(), ids=lambda p: p.rsplit("/", 1)[-1])
def test_shipped_files_read_as_pyyaml_reads_them(path):
    text = open(path, encoding="utf-8").read()
    assert _same(_fast_parse(text, 32), yaml.load(text, Loader=REFERENCE))


ODD = """
dec: 12
neg: -2
plus: +3
octal: 0o17
old_octal: 010
hex: 0x1F
under: 1_000
sexagesimal: 1:30
float: 1.5
exp_no_dot: 1e3
exp_unsigned: 1.0e3
exp_signed: 1.0e+3
trailing_dot: 2.
leading_dot: .5
ninf: -.inf
nan: .nan
zero: 0
negzero: -0
word_yes: yes
word_off: Off
tilde: ~
null_word: NULL
empty:
date: 2001-12-14
quoted_float: '1.5'
quoted_bool: "yes"
flow: [1, 2.5, x, {y: 2}]
1: int key
2.5: float key
? explicit
: key
"""


def test_yaml_1_1_odd_scalars_resolve_as_pyyaml_resolves_them():
    assert _same(_fast_parse(ODD, 32), yaml.load(ODD, Loader=REFERENCE))


_scalar = (st.integers(-10**6, 10**6) | st.floats(allow_nan=True) | st.booleans()
           | st.none() | st.text(max_size=8))
_doc = st.recursive(_scalar, lambda kids: st.lists(kids, max_size=4)
                    | st.dictionaries(st.text(max_size=6) | st.integers(0, 9), kids,
                                      max_size=4), max_leaves=20)


@settings(max_examples=150, deadline=None)
@given(doc=st.dictionaries(st.text(min_size=1, max_size=6), _doc, max_size=5),
       flow=st.sampled_from([None, True, False]), style=st.sampled_from([None, "'", '"']))
def test_random_documents_in_every_style(doc, flow, style):
    text = yaml.safe_dump(doc, default_flow_style=flow, default_style=style)
    reference = yaml.load(text, Loader=REFERENCE)
    assert _same(parse_yaml_text(text, "f.yaml"), reference)
    if style is None and not _special_words(doc):
        # plain style: no explicit tags, so no fallback
        assert _same(_fast_parse(text, 32), reference)


def _special_words(doc):
    """Whether ``doc`` holds the plain words YAML 1.1 gives a tag of its own
    ('<<' merge, '=' value), which the fast path leaves to the full route."""
    if isinstance(doc, dict):
        return any(_special_words(k) or _special_words(v) for k, v in doc.items())
    if isinstance(doc, list):
        return any(_special_words(x) for x in doc)
    return doc in ("<<", "=")


@pytest.mark.parametrize("text", ["<<: null\n", "a: =\n", "a: 1\na: 2\n", "a: &x 1\nb: *x\n", "a: !!str 1\n",
                                  "<<: {a: 1}\n", "a: 1\n---\nb: 2\n", "- [", "[[[[1]]]]"])
def test_unusual_input_is_left_to_the_full_route(text):
    with pytest.raises(_Fallback):
        _fast_parse(text, 3)


def test_full_route_keeps_its_messages():
    with pytest.raises(SuspensionDataError, match=r"given twice \(lines 1 and 2\)"):
        parse_yaml_text("a: 1\na: 2\n", "f.yaml")
    assert parse_yaml_text("a: !!str 1\n", "f.yaml") == {"a": "1"}

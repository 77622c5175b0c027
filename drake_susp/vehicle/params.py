"""Vehicle parameter files for the modal models (Kunchev-Pavlov schemes, quarter car).

A parameter file is YAML with these top-level keys:

    scheme:      one of SCHEMES (kunchev_fig1 ... kunchev_fig6, quarter_car)
    units:       must be "SI" (kg, m, s, N, N/m, N*s/m, kg*m^2)
    extends:     optional base file (beside this one, or a shipped name) whose
                 parameters and sources are loaded first and then overridden;
                 ``base`` is accepted as an alias (the key of older files)
    description: free text
    sources:     mapping tag -> bibliographic reference
    parameters:  mapping symbol -> number (SI), or -> {value, source, note,
                 unit}; ``unit`` is any unit of the symbol's quantity in
                 drake_susp.core.units (e.g. ``N/mm`` for a stiffness), and
                 the value is converted to SI
    layout:      (Fig. 5 only) seat_rows: [front|rear, ...],
                 seat_sides: [left|right, ...], one entry per seat

Parameter keys are the paper's symbols (Kunchev & Pavlov), e.g. ``m0``,
``Jpxf``, ``Lcf``, ``betarf``. A few keys the paper needs but does not list
(``Jpzf``, ``Jpzb``, ``Jgrx``, ``Jgry``, seat inertias ``Jd1..``) and a few
model-only keys (lengths of the lines of action of the springs, which only
affect the preload geometric stiffness) are documented in ``SYMBOLS``.

Body axes (ISO 8855): x forward, y left, z up, origin at the sprung-mass
centre of gravity at the design pose.
"""

import re
from dataclasses import dataclass, field
from pathlib import Path

from drake_susp.core.errors import SuspensionDataError
from drake_susp.core.schema import Checker, describe_value
from drake_susp.core.units import UNITS, to_si
from drake_susp.core.yamlio import (INHERIT_ALIASES, INHERIT_KEY, read_with_extends,
                                    resolve_data_file, shipped_names)

__all__ = [
    "SCHEMES",
    "SYMBOLS",
    "VehicleParameters",
    "load_vehicle_parameters",
    "vehicle_parameters_from_dict",
    "resolve_vehicle_file",
    "shipped_vehicle_names",
    "as_vehicle_parameters",
    "COORDINATES",
    "paper_coordinates",
    "seat_position",
]

DATA_DIR = Path(__file__).resolve().parent.parent / "data" / "vehicles"

# kind -> validation rule
_POSITIVE = "positive"        # masses, inertias, radii, lines of action: > 0
_NONNEG = "nonnegative"       # stiffness, damping, distances: >= 0
_SIGNED = "signed"            # signed vertical coordinates

# symbol -> (unit, rule, description)
SYMBOLS = {
    "g": ("m/s^2", _POSITIVE, "gravitational acceleration"),
    "m0": ("kg", _POSITIVE, "sprung (suspended) mass"),
    "mp": ("kg", _POSITIVE, "non-suspended mass of one arm with its wheel"),
    "mgr": ("kg", _POSITIVE, "rear rigid beam axle with wheels (Fig. 3)"),
    "J0x": ("kg*m^2", _POSITIVE, "sprung-mass roll inertia about its CG"),
    "J0y": ("kg*m^2", _POSITIVE, "sprung-mass pitch inertia about its CG"),
    "J0z": ("kg*m^2", _POSITIVE, "sprung-mass yaw inertia about its CG"),
    "Jpxf": ("kg*m^2", _POSITIVE, "front arm+wheel inertia about x through its CG"),
    "Jpyf": ("kg*m^2", _POSITIVE, "front arm+wheel inertia about y through its CG"),
    "Jpzf": ("kg*m^2", _POSITIVE, "front arm+wheel inertia about z through its CG"),
    "Jpxb": ("kg*m^2", _POSITIVE, "rear arm+wheel inertia about x through its CG"),
    "Jpyb": ("kg*m^2", _POSITIVE, "rear arm+wheel inertia about y through its CG"),
    "Jpzb": ("kg*m^2", _POSITIVE, "rear arm+wheel inertia about z through its CG"),
    "Jgrx": ("kg*m^2", _POSITIVE, "rear beam axle roll inertia (Fig. 3)"),
    "Jgry": ("kg*m^2", _POSITIVE, "rear beam axle pitch inertia (Fig. 3)"),
    "Lf": ("m", _NONNEG, "sprung CG to front arm pivots, along x"),
    "Lb": ("m", _NONNEG, "sprung CG to rear arm pivots (Fig. 3: rear axle), along x"),
    "bf": ("m", _NONNEG, "centre plane to front arm pivot, along y"),
    "bb": ("m", _NONNEG, "centre plane to rear arm pivot, along y"),
    "bkf": ("m", _NONNEG, "front transverse arm length: pivot to wheel contact, along y"),
    "bkb": ("m", _NONNEG, "rear: pivot to contact along y (Fig. 3: half track)"),
    "Lkb": ("m", _NONNEG, "rear trailing arm length, pivot to contact along x (Fig. 1)"),
    "Lmpf": ("m", _NONNEG, "front arm pivot to arm+wheel CG"),
    "Lmpb": ("m", _NONNEG, "rear arm pivot to arm+wheel CG"),
    "Lcf": ("m", _NONNEG, "front arm pivot to spring/damper seat"),
    "Lcb": ("m", _NONNEG, "rear arm pivot to spring/damper seat (Fig. 3: from centre plane)"),
    "Lsf": ("m", _NONNEG, "front arm pivot to anti-roll-bar link"),
    "Lsb": ("m", _NONNEG, "rear arm pivot to anti-roll-bar link (Fig. 3: from centre plane)"),
    "Rkf": ("m", _POSITIVE, "front wheel (loaded) radius"),
    "Rkb": ("m", _POSITIVE, "rear wheel (loaded) radius"),
    "H": ("m", _SIGNED, "depth of the arm pivots (and arm CGs) below the sprung CG"),
    "hcf": ("m", _POSITIVE, "front spring line of action length (model only)"),
    "hcb": ("m", _POSITIVE, "rear spring line of action length (model only)"),
    "crf": ("N/m", _NONNEG, "front main spring stiffness"),
    "crb": ("N/m", _NONNEG, "rear main spring stiffness"),
    "csf": ("N/m", _NONNEG, "front anti-roll bar equivalent link stiffness"),
    "csb": ("N/m", _NONNEG, "rear anti-roll bar equivalent link stiffness"),
    "cgz": ("N/m", _NONNEG, "tyre vertical stiffness"),
    "cgy": ("N/m", _NONNEG, "tyre lateral stiffness (Fig. 6)"),
    "Lgz": ("m", _POSITIVE, "vertical tyre spring line of action length (model only)"),
    "Lgy": ("m", _POSITIVE, "lateral tyre spring line of action length (model only)"),
    "betarf": ("N*s/m", _NONNEG, "front damper coefficient"),
    "betarb": ("N*s/m", _NONNEG, "rear damper coefficient"),
    "md": ("kg", _POSITIVE, "power unit mass (Fig. 4)"),
    "Jd": ("kg*m^2", _POSITIVE, "power unit inertia about x and about y (Fig. 4)"),
    "Hd": ("m", _SIGNED, "power unit CG height above the sprung CG (Fig. 4)"),
    "Ld": ("m", _SIGNED, "sprung CG to power unit CG along x, forward positive (Fig. 4)"),
    "ld": ("m", _NONNEG, "power unit CG to mounts along x (Fig. 4)"),
    "bd": ("m", _NONNEG, "power unit CG to mounts along y (Fig. 4)"),
    "hde": ("m", _POSITIVE, "power unit mount line of action length (model only)"),
    "cde": ("N/m", _NONNEG, "stiffness of one power unit mount (Fig. 4)"),
    "betade": ("N*s/m", _NONNEG, "damping of one power unit mount (Fig. 4)"),
    "Ldf": ("m", _NONNEG, "sprung CG to front seats along x (Fig. 5)"),
    "Ldb": ("m", _NONNEG, "sprung CG to rear seats along x (Fig. 5)"),
    "hds": ("m", _POSITIVE, "seat spring line of action length (model only)"),
    "ct": ("N/m", _NONNEG, "rubber-metal bushing stiffness, radial and vertical (Fig. 6)"),
    # quarter car
    "m_s": ("kg", _POSITIVE, "quarter car sprung mass"),
    "m_u": ("kg", _POSITIVE, "quarter car unsprung mass"),
    "k_s": ("N/m", _NONNEG, "quarter car suspension (wheel-rate) spring"),
    "c_s": ("N*s/m", _NONNEG, "quarter car suspension damper"),
    "k_t": ("N/m", _NONNEG, "quarter car tyre vertical stiffness"),
    "c_t": ("N*s/m", _NONNEG, "quarter car tyre damping"),
    "L_s": ("m", _POSITIVE, "quarter car spring line of action length (model only)"),
    "L_t": ("m", _POSITIVE, "quarter car tyre line of action length (model only)"),
}

# Seat parameters (Fig. 5): symbol prefix + seat number (1, 2, 3, ...).
SEAT_SYMBOLS = {
    "md": ("kg", _POSITIVE, "seat {i} mass (seat + occupant)"),
    "Jd": ("kg*m^2", _POSITIVE, "seat {i} inertia about x and y through its CG"),
    "bd": ("m", _NONNEG, "centre plane to seat {i} CG along y"),
    "Hd": ("m", _SIGNED, "seat {i} CG height above the sprung CG"),
    "cd": ("N/m", _NONNEG, "seat {i} support stiffness"),
    "betad": ("N*s/m", _NONNEG, "seat {i} support damping"),
}
_SEAT_RE = re.compile(r"^(md|Jd|bd|Hd|cd|betad)([1-9][0-9]*)$")

_BASE = ("g", "m0", "J0x", "J0y", "J0z", "Lf", "Lb", "H", "crf", "crb", "csf", "csb",
         "cgz", "betarf", "betarb", "Rkf", "Rkb", "hcf", "hcb", "Lgz")
_FRONT = ("mp", "Jpxf", "Jpyf", "Jpzf", "bf", "bkf", "Lmpf", "Lcf", "Lsf")
_REAR_ARMS = ("Jpxb", "Jpyb", "Jpzb", "bb", "bkb", "Lmpb", "Lcb", "Lsb")

# scheme -> required keys (seats of Fig. 5 are checked separately)
SCHEMES = {
    "kunchev_fig1": _BASE + _FRONT + _REAR_ARMS + ("Lkb",),
    "kunchev_fig2": _BASE + _FRONT + _REAR_ARMS,
    "kunchev_fig3": _BASE + _FRONT + ("mgr", "Jgrx", "Jgry", "bkb", "Lcb", "Lsb"),
    "kunchev_fig4": _BASE + _FRONT + _REAR_ARMS + ("Lkb", "md", "Jd", "Hd", "Ld", "ld", "bd",
                                                   "cde", "betade", "hde"),
    "kunchev_fig5": _BASE + _FRONT + _REAR_ARMS + ("Lkb", "Ldf", "Ldb", "hds"),
    "kunchev_fig6": _BASE + _FRONT + _REAR_ARMS + ("cgy", "ct", "Lgy"),
    "quarter_car": ("g", "m_s", "m_u", "k_s", "c_s", "k_t", "c_t", "L_s", "L_t"),
}

# scheme -> generalized coordinates in the paper's order (Fig. 5: those of
# Fig. 1 followed by zd1..zdN, one per seat, see paper_coordinates)
COORDINATES = {
    "kunchev_fig1": ("z0", "phi0", "psi0", "phi1", "phi2", "psi3", "psi4"),
    "kunchev_fig2": ("z0", "phi0", "psi0", "phi1", "phi2", "phi3", "phi4"),
    "kunchev_fig3": ("z0", "phi0", "psi0", "phi1", "phi2", "phi3", "z3"),
    "kunchev_fig4": ("z0", "phi0", "psi0", "phi1", "phi2", "psi3", "psi4", "zd", "phid", "psid"),
    "kunchev_fig6": ("z0", "phi0", "psi0", "phi1", "phi2", "phi3", "phi4", "y0", "theta0",
                     "z1", "z2", "z3", "z4", "y1", "y2", "y3", "y4"),
    "quarter_car": ("z_s", "z_u"),
}

_TOP_KEYS = {"scheme", "units", "description", "sources", "parameters", "layout",
             INHERIT_KEY, *INHERIT_ALIASES}
_KIND = "vehicles"
#: Lengths that are the distance between two distinct points of a model
#: (arm lengths, lines of action): zero is a degenerate link, refused.
_NONZERO_LENGTHS = {"bkf", "bkb", "Lkb"}


@dataclass
class VehicleParameters:
    """A validated parameter set.

    Attributes:
        scheme: model scheme, a key of ``SCHEMES``.
        values: symbol -> value in SI units (see ``SYMBOLS`` for the unit).
        sources: symbol -> source text (citation tag or note) per parameter.
        references: citation tag -> full reference.
        seats: (Fig. 5) list of dicts with keys md, Jd, bd, Hd, cd, betad
            (SI), row ('front'|'rear') and side ('left'|'right'); empty else.
        path: the file it came from (or a label for in-memory sets).
        description: free text from the file.
    """

    scheme: str
    values: dict
    sources: dict = field(default_factory=dict)
    references: dict = field(default_factory=dict)
    seats: list = field(default_factory=list)
    path: str = "<memory>"
    description: str = ""

    def __getitem__(self, key):
        return self.values[key]

    def replace(self, **overrides):
        """A copy with some values replaced (validated again)."""
        values = dict(self.values)
        values.update(overrides)
        raw = {"scheme": self.scheme, "units": "SI", "parameters": values,
               "layout": {"seat_rows": [s["row"] for s in self.seats],
                          "seat_sides": [s["side"] for s in self.seats]}}
        out = vehicle_parameters_from_dict(raw, source=self.path)
        out.sources = dict(self.sources)
        out.references = dict(self.references)
        out.description = self.description
        return out


def as_vehicle_parameters(params):
    """VehicleParameters as given, or loaded from a shipped name / file path."""
    return params if isinstance(params, VehicleParameters) else load_vehicle_parameters(params)


def paper_coordinates(params):
    """Generalized coordinates of a VehicleParameters set, in the paper's order."""
    if params.scheme == "kunchev_fig5":
        return COORDINATES["kunchev_fig1"] + tuple(
            f"zd{i}" for i in range(1, len(params.seats) + 1))
    return COORDINATES[params.scheme]


def seat_position(values, seat):
    """(x, y) [m] of a Fig. 5 seat CG in body axes: x = Ldf (front row) or
    -Ldb (rear row), y = +bd (left) or -bd (right)."""
    x = values["Ldf"] if seat["row"] == "front" else -values["Ldb"]
    y = seat["bd"] if seat["side"] == "left" else -seat["bd"]
    return x, y


def shipped_vehicle_names():
    """Names of the parameter files shipped in drake_susp/data/vehicles
    (base files, ``*_base``, left out)."""
    return shipped_names(_KIND, hidden_suffix="_base")


def resolve_vehicle_file(name_or_path):
    """A shipped model name (e.g. 'kunchev_fig1') or a path -> Path."""
    return resolve_data_file(name_or_path, _KIND, listed=shipped_vehicle_names())


def _merged_raw(path):
    """The file's chain of ``extends`` merged, base first."""
    merged = {"parameters": {}, "sources": {}, "layout": {}, "inherited": set()}
    for i, (file, raw) in enumerate(read_with_extends(path, _KIND)):
        check = Checker(file)
        check.mapping(raw, "", _TOP_KEYS)
        if raw.get("units") != "SI":
            check.fail("units", f"must be 'SI', got {describe_value(raw.get('units'))} (a "
                       "parameter may name its own unit: {value: 30, unit: N/mm})")
        params = check.mapping(raw.get("parameters") or {}, "parameters")
        sources = check.mapping(raw.get("sources") or {}, "sources")
        for key, value in sources.items():
            check.text(value, f"sources.{key}")
        layout = check.mapping(raw.get("layout") or {}, "layout",
                               {"seat_rows", "seat_sides"})
        if i > 0:
            merged["inherited"] = set(merged["parameters"])
        merged["inherited"] -= set(params)
        merged["parameters"].update(params)
        merged["sources"].update(sources)
        merged["layout"].update(layout)
        for key in ("scheme", "description"):
            if key in raw:
                merged[key] = raw[key]
    merged["units"] = "SI"
    return merged


def load_vehicle_parameters(name_or_path):
    """Load and validate a vehicle parameter file (shipped name or path).

    Raises SuspensionDataError naming the file and the parameter for: unknown
    keys, missing parameters, non-numeric values, negative masses, inertias,
    stiffnesses or damping, and malformed seat layouts.
    """
    path = resolve_vehicle_file(name_or_path)
    raw = _merged_raw(path)
    inherited = raw.pop("inherited")
    return vehicle_parameters_from_dict(raw, source=str(path), inherited=inherited)


def _number(source, key, entry, unit, rule):
    """SI value of parameter ``key`` (declared ``unit``, sign ``rule``) from
    its file entry: a number, or {value, source, note, unit}."""
    check = Checker(source)
    value, given_unit = entry, unit
    if isinstance(entry, dict):
        check.mapping(entry, key, {"value", "source", "note", "unit"}, required=("value",))
        for k in ("source", "note"):
            if entry.get(k) is not None:
                check.text(entry[k], f"{key}.{k}")
        value = entry["value"]
        if "unit" in entry:
            given_unit = check.text(entry["unit"], f"{key}.unit", example=unit)
    if isinstance(value, str):
        try:                        # PyYAML reads 1.0e6 (no sign after e) as a string
            value = float(value.strip())
        except ValueError:
            check.fail(key, f"value must be a number, got {describe_value(value)}")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        check.fail(key, f"value must be a number, got {describe_value(value)}")
    quantity = UNITS[unit][1]
    try:
        scale = to_si(1.0, given_unit, quantity)
    except ValueError as exc:
        check.fail(f"{key}.unit", f"{exc} (the unit of {key} is {unit!r} in SI)")
    if isinstance(value, float) and value != value or value in (float("inf"), float("-inf")):
        check.fail(key, "value must be finite")
    value = check.number(value, key, quantity, scale, unit_text=given_unit)
    if rule == _POSITIVE and not value > 0.0:
        check.fail(key, f"must be > 0, got {value:g}")
    if rule == _NONNEG and value < 0.0:
        check.fail(key, f"must be >= 0, got {value:g}")
    if key in _NONZERO_LENGTHS and value == 0.0:
        check.fail(key, "must be > 0: a zero-length arm is degenerate (zero-length links are "
                   "refused everywhere)")
    return value


def _used_by(scheme, key):
    if key in SCHEMES[scheme]:
        return True
    return scheme == "kunchev_fig5" and bool(_SEAT_RE.match(key)) and key not in SYMBOLS


def vehicle_parameters_from_dict(raw, source="<memory>", inherited=()):
    """Validate an already-parsed parameter mapping (same layout as a file).

    A key the scheme does not use is an error naming ``source`` and the key,
    unless it is listed in ``inherited`` (keys that came from a base file):
    those are dropped silently, so they appear neither in ``values`` nor in
    the report."""
    check = Checker(source)
    scheme = raw.get("scheme")
    if not isinstance(scheme, str):
        check.fail("scheme", f"expected a scheme name such as 'quarter_car', "
                   f"got {describe_value(scheme)}")
    if scheme not in SCHEMES:
        check.fail("scheme", f"unknown scheme {scheme!r} (known: {', '.join(SCHEMES)})")
    params = check.mapping(raw.get("parameters") or {}, "parameters")
    values, sources, seat_values = {}, {}, {}
    for key, entry in params.items():
        m = _SEAT_RE.match(key)
        if key in SYMBOLS:
            unit, rule = SYMBOLS[key][:2]
        elif m:
            unit, rule = SEAT_SYMBOLS[m.group(1)][:2]
        else:
            raise SuspensionDataError(source, key, "unknown parameter key")
        if not _used_by(scheme, key):
            if key in inherited:
                continue
            raise SuspensionDataError(source, key, f"not used by scheme {scheme}; remove it")
        value = _number(source, key, entry, unit, rule)
        if m and key not in SYMBOLS:
            seat_values[key] = value
        else:
            values[key] = value
        if isinstance(entry, dict) and entry.get("source"):
            sources[key] = str(entry["source"])
    for key in SCHEMES[scheme]:
        if key not in values:
            raise SuspensionDataError(source, key, f"missing (required by {scheme})")
    _check_inertia_triangles(check, values)
    seats = []
    if scheme == "kunchev_fig5":
        seats = _seats(source, seat_values, check.mapping(raw.get("layout") or {}, "layout"))
        for i, s in enumerate(seats, start=1):
            for prefix in SEAT_SYMBOLS:
                values[f"{prefix}{i}"] = s[prefix]
    refs = {k: check.text(v, f"sources.{k}")
            for k, v in check.mapping(raw.get("sources") or {}, "sources").items()}
    if raw.get("description") is not None:
        check.text(raw["description"], "description")
    return VehicleParameters(scheme=scheme, values=values, sources=sources, references=refs,
                             seats=seats, path=str(source),
                             description=str(raw.get("description", "")).strip())


#: Central principal moments (x, y, z) of each body the schemes build.
_INERTIA_TRIPLES = (("J0x", "J0y", "J0z"), ("Jpxf", "Jpyf", "Jpzf"), ("Jpxb", "Jpyb", "Jpzb"),
                    ("Jgrx", "Jgry", "Jgrx"))


def _check_inertia_triangles(check, values):
    """Principal moments of a rigid body obey the triangle inequality
    (each at most the sum of the other two); refuse them by name before
    Drake does."""
    for keys in _INERTIA_TRIPLES:
        if not all(k in values for k in keys):
            continue
        J = [values[k] for k in keys]
        for i in range(3):
            if J[i] > (J[(i + 1) % 3] + J[(i + 2) % 3]) * (1 + 1e-12):
                names = ", ".join(dict.fromkeys(keys))
                check.fail(names, f"principal moments {tuple(J)} kg*m^2 are not those of a "
                           f"rigid body: {keys[i]} exceeds the sum of the other two")


def _seats(source, seat_values, layout):
    numbers = sorted({int(_SEAT_RE.match(k).group(2)) for k in seat_values})
    if not numbers:
        raise SuspensionDataError(source, "md1", "missing (kunchev_fig5 needs at least one seat)")
    if numbers != list(range(1, len(numbers) + 1)):
        raise SuspensionDataError(source, f"md{len(numbers)}", "seats must be numbered 1..N")
    unknown = set(layout) - {"seat_rows", "seat_sides"}
    if unknown:
        raise SuspensionDataError(source, f"layout.{sorted(unknown)[0]}", "unknown layout key")
    check = Checker(source)
    rows = check.sequence(layout.get("seat_rows") or [], "layout.seat_rows", what="rows")
    sides = check.sequence(layout.get("seat_sides") or [], "layout.seat_sides", what="sides")
    seats = []
    for i in numbers:
        seat = {}
        for prefix in SEAT_SYMBOLS:
            key = f"{prefix}{i}"
            if key not in seat_values:
                raise SuspensionDataError(source, key, "missing (every seat needs md, Jd, bd, "
                                          "Hd, cd, betad)")
            seat[prefix] = seat_values[key]
        if len(rows) < i or rows[i - 1] not in ("front", "rear"):
            raise SuspensionDataError(source, "layout.seat_rows",
                                      f"seat {i}: need 'front' or 'rear'")
        if len(sides) < i or sides[i - 1] not in ("left", "right"):
            raise SuspensionDataError(source, "layout.seat_sides",
                                      f"seat {i}: need 'left' or 'right'")
        seat["row"], seat["side"] = rows[i - 1], sides[i - 1]
        seats.append(seat)
    if len(rows) != len(numbers) or len(sides) != len(numbers):
        raise SuspensionDataError(source, "layout.seat_rows",
                                  f"{len(rows)} rows / {len(sides)} sides for {len(numbers)} seats")
    return seats

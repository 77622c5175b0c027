"""Markdown and JSON output of modal results, and the scheme comparison table.

All numbers are SI; frequencies in Hz. Matrices are printed with the
paper's coordinate names on rows and columns.
"""

import json

import numpy as np

from drake_susp.core.tables import to_jsonable
from drake_susp.vehicle.modes import ENERGY_CATEGORIES

__all__ = [
    "modal_report_markdown",
    "modal_result_json",
    "compare_markdown",
    "comparison_rows",
]


def _fmt(x, digits=4):
    if x is None or (isinstance(x, float) and np.isnan(x)):
        return "-"
    return f"{x:.{digits}g}"


def _matrix_md(name, A, coords, unit_note=""):
    lines = [f"### {name}" + (f" ({unit_note})" if unit_note else ""), "",
             "| | " + " | ".join(coords) + " |",
             "|---|" + "---|" * len(coords)]
    for i, c in enumerate(coords):
        lines.append(f"| **{c}** | " + " | ".join(
            "0" if A[i, j] == 0 else f"{A[i, j]:.6g}" for j in range(len(coords))) + " |")
    return "\n".join(lines) + "\n"


def _shares_text(shares, k=3):
    top = sorted(shares.items(), key=lambda t: -t[1])[:k]
    return ", ".join(f"{c} {100 * v:.0f}%" for c, v in top if v >= 0.005)


def _check_md(title, chk):
    if chk is None:
        return ""
    out = [f"### {title}", "", f"{chk.note}. Stiffness compared: {chk.stiffness} "
           "(gravity and preload off); tolerance "
           f"{chk.tol:g} relative to the largest entry of each matrix.", "",
           "| matrix | max relative difference |", "|---|---|"]
    out += [f"| {k} | {v:.3e} |" for k, v in chk.max_rel.items()]
    if chk.differences:
        out += ["", "Entries where the multibody model differs from the closed form:", "",
                "| matrix | row | column | Drake | closed form | difference |",
                "|---|---|---|---|---|---|"]
        out += [f"| {m} | {r} | {c} | {d:.6g} | {cf:.6g} | {dd:+.4g} |"
                for m, r, c, d, cf, dd in chk.differences]
    else:
        out += ["", "All entries agree within the tolerance."]
    return "\n".join(out) + "\n"


def modal_report_markdown(result, ride=None):
    """Markdown report of a ModalResult (optionally with a RideRms)."""
    r = result
    coords = list(r.coordinates)
    n = r.num_dof
    out = [f"# Modal analysis: {r.scheme}", "",
           f"Model file: `{r.model}`  ", f"Degrees of freedom: {n}  ",
           "Axes: ISO 8855 (x forward, y left, z up), origin at the sprung CG; the "
           "coordinates follow Kunchev & Pavlov (psi nose-up about -y, theta about -z, "
           "zd/zdi down relative to the body). Units: SI (m, rad, kg, N, s).  ",
           f"Static equilibrium residual (max generalized force at the design pose): "
           f"{r.equilibrium_residual:.3e} N or N*m", "",
           "## Modes", "",
           "f_n: undamped, generalized eigenproblem of (K, M) with the total K (elastic + "
           "geometric: gravity and spring preloads). f_n elastic: the same with K_elastic "
           "only (the paper's stiffness), k-th lowest, not paired by shape. f_d and "
           "zeta: eigenvalues of Drake's linearised A, paired to the undamped modes by "
           "their modal-damping estimate (MAC where ambiguous). Energy shares: modal "
           "kinetic energy.", "",
           "| # | f_n [Hz] | f_n elastic [Hz] | f_d [Hz] | zeta | dominant coordinate | label "
           "| energy shares |",
           "|---|---|---|---|---|---|---|---|"]
    for k in range(n):
        out.append(f"| {k + 1} | {r.frequencies_hz[k]:.4f} | {r.frequencies_elastic_hz[k]:.4f} "
                   f"| {r.damped_frequencies_hz[k]:.4f} "
                   f"| {_fmt(r.damping_ratios[k], 3)} | {r.dominant_coordinates[k]} "
                   f"| {r.labels[k]} | {_shares_text(r.energy_shares[k])} |")
    out += ["", "### Mode shapes (mass-normalised, columns = modes)", "",
            "| | " + " | ".join(f"{f:.3g} Hz" for f in r.frequencies_hz) + " |",
            "|---|" + "---|" * n]
    for i, c in enumerate(coords):
        out.append(f"| **{c}** | " + " | ".join(f"{r.mode_shapes[i, k]:.4g}"
                                                 for k in range(n)) + " |")
    out.append("")
    if ride is not None:
        out += [f"## Ride response: ISO 8608 class {ride.road_class} road at "
                f"{ride.speed:g} m/s", "",
                "Tracks uncorrelated, rear wheels delayed by wheelbase/V. "
                "bounce_acc_Wk is the ISO 2631-1 Wk-weighted RMS vertical acceleration.", "",
                "| output | RMS | unit |", "|---|---|---|"]
        out += [f"| {k} | {v:.4g} | {ride.units.get(k, '')} |" for k, v in ride.rms.items()]
        out.append("")
    out += ["## Matrices", "",
            _matrix_md("M, mass matrix", r.M, coords, "kg, kg m, kg m^2"),
            _matrix_md("K, total stiffness (elastic + geometric)", r.K, coords,
                       "N/m, N/rad, N m/rad"),
            _matrix_md("B, damping matrix", r.B, coords, "N s/m, N s, N m s"),
            _matrix_md("K_elastic (no gravity, no preload)", r.K_elastic, coords)]
    G = r.K_geometric
    gi, gj = np.unravel_index(np.argmax(np.abs(G)), G.shape)
    kmax = float(np.max(np.abs(r.K_elastic)))
    out += ["### Geometric stiffness K_geometric = K - K_elastic", "",
            "Gravity and spring preload acting along lines of action that rotate; "
            "the paper's K omits it.", "",
            f"* largest entry: {G[gi, gj]:.5g} at ({coords[gi]}, {coords[gj]}), "
            f"{100 * abs(G[gi, gj]) / max(abs(r.K_elastic[gi, gi]), 1e-300):.3g} % of "
            f"K_elastic({coords[gi]}, {coords[gi]}); "
            f"{abs(G[gi, gj]) / kmax:.3e} of max |K_elastic|", ""]
    if r.closed_form is not None:
        out += ["## Closed-form check (Kunchev & Pavlov)", "",
                _check_md("Paper-assumption configuration", r.closed_form),
                _check_md("Parameters as in the file", r.closed_form_actual)]
    out += ["## Parameters", "", "| symbol | value (SI) | source |", "|---|---|---|"]
    for k, v in r.parameters.items():
        out.append(f"| {k} | {v:.6g} | {r.parameter_sources.get(k, '')} |")
    out += ["", "## Timings", "", "| step | ms |", "|---|---|"]
    out += [f"| {k} | {1e3 * v:.2f} |" for k, v in r.timings.items()]
    return "\n".join(out) + "\n"


def _check_json(chk):
    if chk is None:
        return None
    return {"max_rel": chk.max_rel, "tol": chk.tol, "passed": chk.passed, "note": chk.note,
            "stiffness": chk.stiffness,
            "differences": [dict(zip(("matrix", "row", "column", "drake", "closed_form",
                                      "difference"), d)) for d in chk.differences]}


def modal_result_json(result, ride=None):
    """JSON-ready dict (non-finite numbers become null, by
    drake_susp.core.tables.to_jsonable). Keys: frequencies_hz,
    damping_ratios, modes, coordinates, M, K, B, parameters, plus
    frequencies_elastic_hz (f_n from K_elastic alone),
    damped_frequencies_hz, K_elastic, K_geometric, equilibrium_residual,
    closed_form, ride (if given)."""
    r = result
    modes = []
    for k in range(r.num_dof):
        modes.append({
            "index": k + 1,
            "frequency_hz": r.frequencies_hz[k],
            "damped_frequency_hz": r.damped_frequencies_hz[k],
            "damping_ratio": r.damping_ratios[k],
            "eigenvalue": [r.eigenvalues[k].real, r.eigenvalues[k].imag],
            "dominant_coordinate": r.dominant_coordinates[k],
            "label": r.labels[k],
            "energy_shares": dict(r.energy_shares[k]),
            "shape": r.mode_shapes[:, k],
        })
    out = {
        "model": r.model, "scheme": r.scheme, "units": "SI",
        "coordinates": list(r.coordinates),
        "frequencies_hz": r.frequencies_hz,
        "frequencies_elastic_hz": r.frequencies_elastic_hz,
        "damped_frequencies_hz": r.damped_frequencies_hz,
        "damping_ratios": r.damping_ratios,
        "modes": modes,
        "M": r.M, "K": r.K, "B": r.B,
        "K_elastic": r.K_elastic, "K_geometric": r.K_geometric,
        "parameters": dict(r.parameters),
        "parameter_sources": dict(r.parameter_sources),
        "equilibrium_residual": r.equilibrium_residual,
        "closed_form": {"paper_assumptions": _check_json(r.closed_form),
                        "as_file": _check_json(r.closed_form_actual)},
    }
    if ride is not None:
        out["ride"] = {"road_class": ride.road_class, "speed": ride.speed, "rms": ride.rms,
                       "units": ride.units}
    out = to_jsonable(out)
    json.dumps(out)  # fail here, not half way through a file, if not serialisable
    return out


# the energy categories, less the quarter car's wheel_hop
_COMPARE_CATEGORIES = tuple(c for c in ENERGY_CATEGORIES if c != "wheel_hop")


def comparison_rows(results):
    """category -> list (per result) of (f_n, zeta) of the lowest mode with that
    label, or None."""
    rows = {}
    for cat in _COMPARE_CATEGORIES:
        vals = []
        for r in results:
            ks = [k for k in range(r.num_dof) if r.labels[k] == cat]
            vals.append((float(r.frequencies_hz[ks[0]]), float(r.damping_ratios[ks[0]]))
                        if ks else None)
        if any(v is not None for v in vals):
            rows[cat] = vals
    return rows


def compare_markdown(results, rides=None):
    """Side-by-side table of several schemes (lowest mode of each label)."""
    names = [r.scheme for r in results]
    out = ["# Comparison of vehicle schemes", "",
           "Undamped natural frequency f_n [Hz] and damping ratio zeta of the lowest mode "
           "carrying each label (label = energy category with the largest modal "
           "kinetic-energy share).", "",
           "| | " + " | ".join(names) + " |", "|---|" + "---|" * len(names),
           "| DOF | " + " | ".join(str(r.num_dof) for r in results) + " |"]
    for cat, vals in comparison_rows(results).items():
        out.append(f"| {cat} | " + " | ".join(
            "-" if v is None else f"{v[0]:.3f} Hz (zeta {_fmt(v[1], 2)})" for v in vals) + " |")
    out.append("| modes (all) | " + " | ".join(
        ", ".join(f"{f:.2f}" for f in r.frequencies_hz) for r in results) + " |")
    out.append("| closed-form max rel. diff. (H=0) | " + " | ".join(
        "-" if r.closed_form is None else f"{max(r.closed_form.max_rel.values()):.1e}"
        for r in results) + " |")
    if rides is not None:
        keys = ["bounce_acc_Wk", "bounce_acc", "pitch_acc", "roll_acc"]
        ride0 = next((x for x in rides if x is not None), None)
        if ride0 is not None:
            out.append("")
            out.append(f"RMS on an ISO 8608 class {ride0.road_class} road at {ride0.speed:g} m/s:")
            out.append("")
            out += ["| | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
            for k in keys:
                out.append(f"| {k} [{ride0.units.get(k, '')}] | " + " | ".join(
                    "-" if x is None or k not in x.rms else f"{x.rms[k]:.4g}" for x in rides)
                    + " |")
    return "\n".join(out) + "\n"

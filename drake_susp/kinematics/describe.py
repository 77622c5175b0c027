"""A JSON-ready description of a suspension model: plant structure, DOF
(the rank of the loop-closure Jacobian at the assembled design pose),
hardpoints in the file's units and axes and in ISO SI, links, parameters."""

import numpy as np

from drake_susp.core.geometry import rs_arm_frame
from drake_susp.kinematics.assembly import AssembleModel

__all__ = ["describe_model"]


def _link_length(spec, link):
    """SS: rod length; RS: arm radius (apex to hinge line); SC: top mount to
    the lower strut point, at the design pose [m]."""
    P = [spec.point(n) for n in link.chassis]
    G = [spec.point(n) for n in link.guided]
    if link.type == "RS":
        return rs_arm_frame(P[0], P[1], G[0])[1]
    return float(np.linalg.norm(G[0] - P[0]))


def describe_model(model):
    """Dict with bodies, joints, constraints, DOF, hardpoints, links and
    force-element parameters of ``model`` (a SuspensionModel)."""
    spec = model.spec
    out = {"name": spec.name, "source_file": spec.source_file, "template": spec.template,
           "description": spec.description, "citation": spec.citation,
           "choices": spec.choices, "units": spec.units, "axes": spec.axes,
           "route": model.route}
    out.update(model.structure())
    _, report = AssembleModel(model)
    out.update({"dof": report.mobility, "declared_mobility": spec.mobility,
                "constraint_rank": report.constraint_rank,
                "design_residual_m": report.design_residual_m,
                "assembled_residual_m": report.residual_m})
    out["hardpoints"] = {
        name: {f"file_{spec.units['length']}": spec.hardpoints_source[name].tolist(),
               "iso_m": spec.hardpoints[name].tolist()}
        for name in spec.hardpoints}
    out["links"] = [{"name": l.name, "type": l.type, "chassis": list(l.chassis),
                     "guided": list(l.guided), "mass_kg": l.mass, "com_m": l.com.tolist(),
                     "inertia_kgm2": l.inertia.tolist(), "steer": l.steer,
                     "length_m": _link_length(spec, l)}
                    for l in spec.links]
    g = spec.guided
    out["guided_body"] = {
        "name": g.name, "origin_m": g.origin.tolist(),
        "mass_kg": sum(m.mass for m in g.mass_elements),
        "wheels": [{"side": w.side, "wheel_center": w.center_point,
                    "spin_axis": w.spin_axis.tolist(), "loaded_radius_m": w.loaded_radius}
                   for w in g.wheels],
        "kingpin": list(g.kingpin) if g.kingpin else None}
    out["parameters"] = [{"name": f.name, "type": f.type, "chassis": f.chassis,
                          "body": f.body, "point": f.point, "link": f.link,
                          "stiffness_SI": f.stiffness, "free_length_m": f.free_length,
                          "damping_Nspm": f.damping} for f in spec.force_elements]
    return out

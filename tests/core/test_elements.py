"""One force-element type per concept, shared by both halves, and the
Drake force elements built from them carry exactly their numbers."""

import numpy as np
import pytest
from pydrake.multibody.tree import ForceElementIndex, LinearSpringDamper, PrismaticSpring

from drake_susp.core.elements import AntiRollBar, Bushing, JointSpring, SpringDamper
from drake_susp.suspension.model import MakeSuspensionModel
from drake_susp.suspension.topology import MakeTopology
from drake_susp.vehicle.plants import MakeVehicleLayout, MakeVehiclePlant
from drake_susp.vehicle.params import load_vehicle_parameters


def _drake_elements(plant, cls):
    out = []
    for i in range(plant.num_force_elements()):
        e = plant.get_force_element(ForceElementIndex(i))
        if isinstance(e, cls):
            out.append(e)
    return out


@pytest.mark.parametrize("name", ["macpherson_405", "five_link"])
def test_suspension_springs_are_the_shared_type(name):
    model = MakeSuspensionModel(name)
    assert model.springs and all(isinstance(s, SpringDamper) for s in model.springs)
    drake = _drake_elements(model.plant, LinearSpringDamper)
    assert len(drake) == len(model.springs)
    for s, d in zip(model.springs, drake):
        assert d.stiffness() == s.stiffness_N_per_m and d.damping() == s.damping_N_s_per_m
        assert d.free_length() == s.free_length_m
        assert s.is_spring == (s.stiffness_N_per_m > 0)
        # the spec's force element, in SI, is what the element carries
        f = next(f for f in model.spec.force_elements if f.name == s.name)
        assert (f.stiffness, f.damping) == (s.stiffness_N_per_m, s.damping_N_s_per_m)


def test_top_mount_is_a_bushing_with_torque_stiffness_only():
    topo = MakeTopology(MakeSuspensionModel("macpherson_405").spec)
    (b,) = topo.top_mount_springs
    assert isinstance(b, Bushing)
    k = b.torque_stiffness_N_m_per_rad
    assert k[0] == k[1] > 0 and k[2] == 0.0 and not any(b.force_stiffness_N_per_m)


def test_vehicle_layout_uses_the_same_types():
    vp_params = load_vehicle_parameters("kunchev_fig6")
    layout = MakeVehicleLayout(vp_params)
    assert all(isinstance(s, SpringDamper) for s in layout.springs)
    assert all(isinstance(j, JointSpring) for j in layout.joint_springs)
    assert all(isinstance(a, AntiRollBar) for a in layout.links)
    tyres = [s for s in layout.springs if s.role == "tyre"]
    assert sorted(s.wheel for s in tyres) == ["FL", "FR", "RL", "RR"]
    assert all(s.stiffness_N_per_m == vp_params["cgz"] for s in tyres)
    vp = MakeVehiclePlant(vp_params)
    lines = [s for s in layout.springs if s.role != "tyre"]   # tyres: thin-disc model
    drake = _drake_elements(vp.plant, LinearSpringDamper)
    assert [(d.stiffness(), d.damping()) for d in drake] == \
        [(s.stiffness_N_per_m, s.damping_N_s_per_m) for s in lines]
    assert sorted(w.params.radial_stiffness_N_per_m for w in vp.tyres) == \
        sorted(s.stiffness_N_per_m for s in tyres)
    # unstressed build: each free length is the design length of its line
    for s, d in zip(lines, drake):
        L = np.linalg.norm(layout.point(s.body_B, s.p_BQ) - layout.point(s.body_A, s.p_AP))
        assert d.free_length() == pytest.approx(L, rel=1e-14)
    assert len(_drake_elements(vp.plant, PrismaticSpring)) == len(layout.joint_springs)

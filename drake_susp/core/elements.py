"""Force elements shared by the suspension and vehicle halves.

Drake-free descriptions, one type per concept, in SI with the unit in each
scalar field's name; points and poses follow the monogram notation (``p_AP``
is point P in body A's frame [m]; ``X_AF`` the pose of frame F in A).

* :class:`SpringDamper` -- a linear spring and/or damper along the line
  between two body points (Drake ``LinearSpringDamper``).  A damper is a
  SpringDamper with zero stiffness.
* :class:`JointSpring` -- a linear spring on a prismatic joint's coordinate
  (Drake ``PrismaticSpring``).
* :class:`Bushing` -- a linear roll-pitch-yaw bushing between two frames
  (Drake ``LinearBushingRollPitchYaw``); the strut top-mount torsional
  spring is one with zero force stiffness.
* :class:`AntiRollBar` -- an equivalent link spring on the relative
  vertical deflection of two body points.
* :class:`TravelStop` -- a bump or rebound stop: a one-sided (optionally
  progressive) spring past a clearance along the line of two body points
  (drake_susp.dynamics.stops applies it).
"""

from dataclasses import dataclass

__all__ = ["SpringDamper", "JointSpring", "Bushing", "AntiRollBar", "TravelStop"]


@dataclass(frozen=True, eq=False)
class SpringDamper:
    """Linear spring-damper between point P of ``body_A`` and Q of ``body_B``.

    ``p_AP``, ``p_BQ`` [m] in the body frames.  ``free_length_m`` None means
    "set by the preload" (the vehicle half computes it from the static
    equilibrium).  ``role`` says what it models (spring, damper,
    spring_damper, tyre, tyre_lateral, mount, seat); ``wheel`` names the
    wheel of a tyre and ``radius_m`` its loaded radius [m] (the wheel centre
    sits that far above p_BQ); ``parameter`` the data-file field of the stiffness;
    ``preloadable``: may carry a preload at the design pose."""
    name: str
    body_A: str
    p_AP: tuple
    body_B: str
    p_BQ: tuple
    stiffness_N_per_m: float = 0.0
    damping_N_s_per_m: float = 0.0
    free_length_m: float = None
    role: str = "spring"
    preloadable: bool = True
    wheel: str = ""
    parameter: str = ""
    radius_m: float = 0.0               # tyres: loaded radius, wheel centre above p_BQ

    @property
    def is_spring(self):
        """True if it has stiffness (else it is a pure damper)."""
        return self.stiffness_N_per_m > 0



@dataclass(frozen=True, eq=False)
class JointSpring:
    """Linear spring on the coordinate of the prismatic joint ``joint``:
    force = -stiffness_N_per_m * (q - nominal)."""
    name: str
    joint: str
    stiffness_N_per_m: float
    preloadable: bool = True
    parameter: str = ""


@dataclass(frozen=True, eq=False)
class Bushing:
    """Linear roll-pitch-yaw bushing between frame F (pose ``X_AF`` in
    ``body_A``) and frame M (pose ``X_BM`` in ``body_B``): torque stiffness
    [N*m/rad] and damping [N*m*s/rad] about, force stiffness [N/m] and
    damping [N*s/m] along, the three bushing axes."""
    name: str
    body_A: str
    X_AF: object                          # 4x4 array
    body_B: str
    X_BM: object                          # 4x4 array
    torque_stiffness_N_m_per_rad: tuple = (0.0, 0.0, 0.0)
    torque_damping_N_m_s_per_rad: tuple = (0.0, 0.0, 0.0)
    force_stiffness_N_per_m: tuple = (0.0, 0.0, 0.0)
    force_damping_N_s_per_m: tuple = (0.0, 0.0, 0.0)


@dataclass(frozen=True, eq=False)
class AntiRollBar:
    """Anti-roll bar as an equivalent link spring: its deflection is
    (p_1 - p_2) . z_body [m], p_1 on ``body_1`` and p_2 on ``body_2`` [m in
    the body frames]; stiffness [N/m] on that deflection."""
    name: str
    body_1: str
    p_1: tuple
    body_2: str
    p_2: tuple
    stiffness_N_per_m: float


@dataclass(frozen=True)
class TravelStop:
    """A bump stop (``kind`` "bump": acts in compression L0 - L) or rebound
    stop ("rebound": in extension L - L0) between point P of ``body_A`` and
    Q of ``body_B`` (names or body indices; ``p_AP``, ``p_BQ`` [m] in the
    body frames): force k*e + k3*e^3 [N] with e the deflection past
    ``clearance_m`` [m]; ``stiffness_N_per_m`` k > 0, ``progressive_N_per_m3``
    k3 >= 0; ``design_length_m`` L0 (None: the length at the default pose)."""
    name: str
    kind: str
    clearance_m: float
    stiffness_N_per_m: float
    progressive_N_per_m3: float = 0.0
    body_A: object = None
    p_AP: tuple = (0.0, 0.0, 0.0)
    body_B: object = None
    p_BQ: tuple = (0.0, 0.0, 0.0)
    design_length_m: float = None

"""Suspension data model: the content of a hardpoint file, in SI and ISO 8855.

A *template* fixes the topology (a guided body joined to the chassis by
binary links); the data file supplies the numbers.  All arrays here are SI
(m, kg, kg*m^2, N/m, N*s/m, N*m/rad) in ISO 8855 vehicle axes (x forward,
y left, z up), expressed in the world (= chassis) frame at the design pose.
"""

from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "MassElement", "Wheel", "GuidedBody", "Link", "ForceElement",
    "SuspensionSpec", "LINK_TYPES", "FORCE_TYPES",
]

#: Binary link types: SS rod, RS arm, SC strut.
LINK_TYPES = ("SS", "RS", "SC")
#: Force element types.
FORCE_TYPES = ("spring", "damper", "spring_damper", "torsional_spring")


@dataclass(frozen=True)
class MassElement:
    """A rigid mass: ``mass`` [kg], ``com`` [m, world], ``inertia`` [kg*m^2]
    about the COM in world axes."""
    name: str
    mass: float
    com: np.ndarray
    inertia: np.ndarray


@dataclass(frozen=True)
class Wheel:
    """A wheel on the guided body.

    ``side`` 'left'/'right' and ``sigma`` +1/-1; ``center`` [m, world];
    ``spin_axis`` unit vector pointing outboard; ``loaded_radius`` [m]."""
    side: str
    sigma: float
    center_point: str
    center: np.ndarray
    spin_axis: np.ndarray
    loaded_radius: float


@dataclass(frozen=True)
class GuidedBody:
    """The wheel carrier, spindle or rigid axle.

    ``origin`` [m, world] is the body-frame origin (wheel centre or axle
    centre); the body frame is world-aligned at the design pose."""
    name: str
    origin: np.ndarray
    wheels: tuple
    mass_elements: tuple
    kingpin: tuple = None                 # (lower point, upper point) names
    track_alteration_point: str = None


@dataclass(frozen=True)
class Link:
    """A binary connection between chassis and guided body.

    SS: ``chassis`` = (point,), ``guided`` = (point,).
    RS: ``chassis`` = (axis point 1, axis point 2), ``guided`` = (apex,).
    SC: ``chassis`` = (top mount,), ``guided`` = (lower, upper) points on the
    guided body's strut axis.
    ``mass`` [kg], ``com`` [m, world], ``inertia`` [kg*m^2] about the COM in
    world axes.  ``steer``: the chassis end sits on the steering rack."""
    name: str
    type: str
    chassis: tuple
    guided: tuple
    mass: float
    com: np.ndarray
    inertia: np.ndarray
    steer: bool = False
    top_mount: str = "universal"


@dataclass(frozen=True)
class ForceElement:
    """A force element.

    spring/damper/spring_damper act along the line from the chassis point to
    ``point`` on ``body``: stiffness [N/m], free_length [m], damping
    [N*s/m].  torsional_spring acts on ``link``'s top mount: stiffness
    [N*m/rad] on the angular displacement from the design direction."""
    name: str
    type: str
    chassis: str = None
    body: str = None
    point: str = None
    link: str = None
    stiffness: float = 0.0
    free_length: float = 0.0
    damping: float = 0.0


@dataclass
class SuspensionSpec:
    """A loaded suspension data file.

    ``hardpoints`` [m, ISO world]; ``hardpoints_source`` as written in the
    file (its ``units`` and ``axes``); ``T_source`` maps source axes to ISO
    (p_ISO = T_source @ p_source * length_scale)."""
    name: str
    source_file: str
    template: str
    mobility: int
    hardpoints: dict
    hardpoints_source: dict
    units: dict
    axes: dict
    T_source: np.ndarray
    length_scale: float
    guided: GuidedBody
    links: tuple
    force_elements: tuple
    rack_direction: np.ndarray = None
    description: str = ""
    citation: str = ""
    choices: str = ""
    extra: dict = field(default_factory=dict)

    def point(self, name):
        """Hardpoint ``name`` [m, ISO world]."""
        return self.hardpoints[name]

    @property
    def steerable(self):
        return any(link.steer for link in self.links)

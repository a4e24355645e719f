"""The thesis's presets: R, r, W and the three fingertips of tables 3 and 4.

They are shared by the CLI, the plots, the reproduction and the examples.

The general API has no thesis-specific defaults; the thesis's case is one argument away::

    from softgrasp_rs import thesis
    sg.theta_max([tip.mu for tip in thesis.FINGERTIPS], [0.4], thesis.RADIUS)

Units as in the thesis: lengths in cm, forces in newtons, the measured slip angles in degrees
(as printed in table 4; the API itself speaks radians).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from softgrasp_rs.errors import ArgumentError

__all__ = [
    "CYLINDER_MASS_KG",
    "FINGERTIPS",
    "FINGERTIP_NAMES",
    "FINGER_RADIUS",
    "GRAVITY",
    "RADIUS",
    "WEIGHT",
    "Fingertip",
    "fingertip",
]

#: Radius R of the grasped cylinder (and of the planar disk), cm (setup.csv, section 6).
RADIUS: float = 3.0
#: Radius r of the ball fingertips, cm (20 mm fingertips).
FINGER_RADIUS: float = 1.0
#: Mass of the cylinder, kg (setup.csv).
CYLINDER_MASS_KG: float = 0.0255
#: Gravitational acceleration used throughout the thesis, m/s².
GRAVITY: float = 9.81
#: Weight W of the cylinder, N: 0.0255 kg × 9.81 m/s² = 0.2502 N (every printed force uses it).
WEIGHT: float = CYLINDER_MASS_KG * GRAVITY


@dataclass(frozen=True)
class Fingertip:
    """One of the thesis's fingertips, with its printed values.

    Attributes:
        name: ``"PLA"`` (hard), ``"30A"`` or ``"15A"`` (shore hardness of the silicone).
        mu: coefficient of static friction, table 3.
        arc_length: mean contact arc length s, cm, table 4 (PLA: a point contact, s = 0).
        slip_angle_deg: mean measured slip angle, degrees, table 4.
    """

    name: str
    mu: float
    arc_length: float
    slip_angle_deg: float

    @property
    def slip_angle(self) -> float:
        """The measured slip angle in radians."""
        return math.radians(self.slip_angle_deg)


#: The three fingertips of tables 3 and 4, hardest first.
FINGERTIPS: tuple[Fingertip, ...] = (
    Fingertip("PLA", 0.11687, 0.0, 6.4),
    Fingertip("30A", 0.8310, 0.399, 17.2),
    Fingertip("15A", 1.1509, 0.634, 24.5),
)

#: Their names, in the same order (also the materials of the raw-data tables).
FINGERTIP_NAMES: tuple[str, ...] = tuple(tip.name for tip in FINGERTIPS)


def fingertip(name: str) -> Fingertip:
    """The fingertip called ``name`` (``"PLA"``, ``"30A"`` or ``"15A"``)."""
    for tip in FINGERTIPS:
        if tip.name == name:
            return tip
    raise ArgumentError(f"unknown fingertip {name!r}: expected one of {FINGERTIP_NAMES}")

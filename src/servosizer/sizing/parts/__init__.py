"""The parts a drive train is built of, as catalog entries: motor, amplifier, ball screw, gearhead, resistor.

Each part carries its ``source`` (document title, address, page); a figure its source does not
publish is absent (``None``), and the check that needs it says so.
"""

from .amplifier import Amplifier, Resistor
from .base import Part, Source, TransmissionPart
from .gearhead import Gearhead
from .motor import CURVE_RULE, Motor
from .screw import STEEL_DENSITY_KG_M3, Screw

__all__ = [
    "CURVE_RULE",
    "STEEL_DENSITY_KG_M3",
    "Amplifier",
    "Gearhead",
    "Motor",
    "Part",
    "Resistor",
    "Screw",
    "Source",
    "TransmissionPart",
]

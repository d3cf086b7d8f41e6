"""
The rig as plain data: what every writer and evaluator reads.

A :class:`Region` is a rectangle of latlong texels; a :class:`DistantLight`
holds physical quantities (direction, E⊥, angle) and the region of the
environment it stands for; how it was found is not its concern, and it knows
nothing of USD.

:func:`named_lights` fixes the order and names every writer uses, and
:func:`rounded` the precision every writer rounds to, so that the USD
layer, the JSON and the MaxScript describe the same rig light by light:

=============  ==========================
quantity       precision
=============  ==========================
intensity, E⊥  7 significant digits
colour         7 decimals (max channel 1)
angle          1e-4 degree
direction      1e-9
=============  ==========================
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

__all__ = ["Region", "DistantLight", "named_lights", "light_names", "rotated", "significant", "rounded"]


class Region(NamedTuple):
    """Texels ``[row0, row1) × [col0, col1)`` of a latlong grid."""

    row0: int
    row1: int
    col0: int
    col1: int

    @property
    def height(self) -> int:
        return self.row1 - self.row0

    @property
    def width(self) -> int:
        return self.col1 - self.col0


@dataclass(frozen=True)
class DistantLight:
    """
    A distant light, in the world frame.

    Attributes
    ----------
    direction
        Unit vector pointing from the scene towards the light.
    illuminance
        RGB illuminance E⊥ on a surface facing the light (lux).
    angle
        Angular diameter in degrees (``inputs:angle``).
    region
        Texels of the latlong map the light stands for.
    energy_fraction
        Luminance share of the whole environment.
    """

    direction: np.ndarray
    illuminance: np.ndarray
    angle: float
    region: Region
    energy_fraction: float

    @property
    def intensity(self) -> float:
        """``inputs:intensity``: the largest channel of E⊥."""
        return float(np.max(self.illuminance))

    @property
    def color(self) -> np.ndarray:
        """``inputs:color``: E⊥ over its largest channel."""
        peak = self.intensity
        return self.illuminance / peak if peak > 0 else np.ones(3)


def rotated(light: DistantLight, rotation: np.ndarray) -> DistantLight:
    """
    ``light`` with its direction turned by the 3×3 ``rotation``.

    Examples
    --------
    >>> quarter = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    >>> light = DistantLight(np.array([1.0, 0.0, 0.0]), np.ones(3), 0.0, Region(0, 1, 0, 1), 1.0)
    >>> rotated(light, quarter).direction.tolist()
    [0.0, 1.0, 0.0]
    """
    direction = np.asarray(rotation, np.float64) @ light.direction
    return replace(light, direction=direction / np.linalg.norm(direction))


def light_names(count: int) -> list[str]:
    """``light_000`` … with at least three digits, as many as ``count`` needs."""
    width = max(3, len(str(max(count - 1, 0))))
    return [f"light_{index:0{width}d}" for index in range(count)]


def named_lights(lights) -> list[tuple[str, DistantLight]]:
    """
    The lights in decreasing energy, then by region position (row, column),
    with their names.

    Examples
    --------
    >>> a = DistantLight(np.zeros(3), np.ones(3), 0.0, Region(0, 1, 1, 2), 0.25)
    >>> b = DistantLight(np.zeros(3), np.ones(3), 0.0, Region(0, 1, 0, 1), 0.25)
    >>> c = DistantLight(np.zeros(3), np.ones(3), 0.0, Region(1, 2, 0, 1), 0.5)
    >>> [(name, tuple(light.region)[2]) for name, light in named_lights([a, b, c])]
    [('light_000', 0), ('light_001', 0), ('light_002', 1)]
    """
    ordered = sorted(lights, key=lambda light: (-light.energy_fraction, tuple(light.region)))
    return list(zip(light_names(len(ordered)), ordered))


def significant(value: float, digits: int = 7) -> float:
    """``value`` rounded to ``digits`` significant digits (``+0.0`` for zero)."""
    return float(f"{value:.{digits}g}") + 0.0


def rounded(light: DistantLight) -> dict:
    """The light's quantities at the documented precision, as plain floats."""
    return {
        "direction": [round(float(c), 9) + 0.0 for c in light.direction],
        "illuminance": [significant(float(c)) for c in light.illuminance],
        "color": [round(float(c), 7) + 0.0 for c in light.color],
        "intensity": significant(light.intensity),
        "angle": round(float(light.angle), 4) + 0.0,
    }

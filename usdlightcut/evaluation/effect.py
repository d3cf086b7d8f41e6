"""
What every effect of the evaluator is made of
=============================================

An effect of :class:`usdlightcut.evaluation.DomeReference` is a class,
named in its table of effects, that

-   is made from a :class:`Dome` and a fraction of its default block count
    (``cells``): it computes the dome's truth once, and its
    ``aggregation``, or None if it has none: a certified truth refines its
    cells until its ``bound`` is at most :attr:`Dome.accuracy` (and says
    ``certified``); another says what a quarter of its blocks changes
    (``quarterBlocksChange``, an estimate); both say how many texels a
    block of their grid holds;
-   ``saved()``: its result (arrays, and the ``aggregation``), which
    ``__init__`` takes back as ``saved`` instead of computing it again (a
    cache of truths: :meth:`DomeReference.saved`);
-   ``measure(rig, report)``: the error of a :class:`RigLighting` against
    that truth, as entries of the report (the report so far is given, so
    that the render cost can read the diffuse error just measured).

This module knows nothing of USD.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from usdlightcut.core.rig import DistantLight
from usdlightcut.evaluation.blocks import BlockSums

__all__ = ["Dome", "RigLighting", "Truth"]


@dataclass(frozen=True)
class Dome:
    """What every truth is computed from."""

    rgb: np.ndarray  #: ``(H, W, 3)`` latlong texture
    scale: np.ndarray  #: RGB factor from texture to radiance
    rotation: np.ndarray  #: dome-to-world rotation
    luminance_weights: np.ndarray  #: of the texture's colour space
    sums: BlockSums  #: the map's block sums, shared by every truth
    up: np.ndarray  #: the world's up (the ground normal of the shadow case)
    glossy_alpha: tuple  #: GGX roughnesses α of the glossy effect
    accuracy: float = 1e-3  #: the certified bound a certified truth refines to, relative

    @property
    def options(self) -> dict:
        """The keywords that every ``environment_*`` truth function takes."""
        return dict(scale=self.scale, rotation=self.rotation, luminance_weights=self.luminance_weights,
                    sums=self.sums)


@dataclass(frozen=True)
class RigLighting:
    """What a renderer adds up on a surface: the rig's lights and what of the dome still lights."""

    lights: list[DistantLight]  #: as they light diffuse surfaces
    specular_lights: list[DistantLight]  #: as they light glossy surfaces
    dome_diffuse: float = 0.0  #: the dome's own diffuse multiplier beside the rig
    dome_specular: float = 0.0  #: the dome's own specular multiplier beside the rig
    #: Whether the renderer occludes the dome's light (a path tracer does; a rasterizer's
    #: prefiltered dome casts no shadow). Without, the dome's share and the last
    #: ``dome_lights`` of ``lights`` (light the dome lost, as negative lights) light unoccluded.
    dome_shadows: bool = True
    dome_lights: int = 0


class Truth(Protocol):
    """The dome's truth of one effect, against which rigs are measured."""

    cells: int
    certified: bool  #: whether ``aggregation`` holds a certified ``bound`` (refined to the dome's accuracy)
    aggregation: dict | None

    def __init__(self, dome: Dome, fraction: float, saved: dict | None = None) -> None: ...

    def saved(self) -> dict: ...

    def measure(self, rig: RigLighting, report: dict) -> dict: ...

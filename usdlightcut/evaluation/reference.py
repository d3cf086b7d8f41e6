"""
The dome's truth, once, and any number of rigs against it
=========================================================

-   :class:`DomeReference`: the truth of each effect asked, computed once;
    :meth:`DomeReference.evaluate` measures a rig against it.
-   :data:`TRUTHS`: the table of effects — which truths each effect
    computes and measures, in the report's order.
-   :func:`evaluate_lights`: both in one call.

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.effects import EFFECTS
from usdlightcut.core.irradiance import block_size
from usdlightcut.core.projection.latlong import row_solid_angles
from usdlightcut.core.rig import DistantLight
from usdlightcut.evaluation.blocks import BlockSums
from usdlightcut.evaluation.diffuse import DiffuseTruth
from usdlightcut.evaluation.effect import Dome, RigLighting
from usdlightcut.evaluation.glossy import GLOSSY_ROUGHNESS, GlossyTruth
from usdlightcut.evaluation.render_cost import RenderCostTruth
from usdlightcut.evaluation.shadow import ShadowTruth

__all__ = ["TRUTHS", "DomeReference", "evaluate_lights"]

#: Each effect of :data:`usdlightcut.core.effects.EFFECTS` and its truths
#: (:class:`usdlightcut.evaluation.effect.Truth`), computed and measured in
#: this order; the first is the effect's own, whose block count ``cells``
#: the ``blocks`` fraction scales. The diffuse effect also says what dome
#: sampling would cost for its error.
TRUTHS = {
    "diffuse": (DiffuseTruth, RenderCostTruth),
    "glossy": (GlossyTruth,),
    "shadow": (ShadowTruth,),
}


class DomeReference:
    """
    The dome's truth for each of ``effects``, computed once, against which
    any number of rigs are then measured with :meth:`evaluate`.

    Parameters
    ----------
    rgb
        ``(H, W, 3)`` latlong texture.
    scale
        RGB factor from texture to radiance.
    rotation
        Dome-to-world rotation.
    luminance_weights
        Of the texture's colour space.
    up
        The world's up (the ground normal of the shadow case).
    effects
        Some of :data:`EFFECTS`.
    glossy_alpha
        GGX roughnesses α of the glossy effect (default
        :data:`GLOSSY_ROUGHNESS`; a scene's, see :mod:`usdlightcut.budget`).
    blocks
        Fraction of the default block counts (:data:`DIFFUSE_CELLS`, …),
        or a dict of them by effect: ``0.25`` is 4× faster and leaves about
        2× the aggregation error, which ``aggregation`` reports as always,
        with ``texelsPerBlock`` (1: the truth is the texture's own texels).

    The diffuse truth uses float32 products (rounding 1e-7 relative).
    """

    def __init__(
        self,
        rgb: np.ndarray,
        *,
        scale: np.ndarray,
        rotation: np.ndarray,
        luminance_weights: np.ndarray = BT709_LUMINANCE,
        up: np.ndarray = np.array([0.0, 1.0, 0.0]),
        effects=EFFECTS,
        glossy_alpha=GLOSSY_ROUGHNESS,
        blocks: float | dict = 1.0,
    ):
        unknown = sorted(set(effects) - set(EFFECTS))
        if unknown:
            raise ValueError(f"unknown effect {unknown[0]!r}; choose from {', '.join(EFFECTS)}")
        self.effects = tuple(effect for effect in EFFECTS if effect in effects)
        self.weights = np.asarray(luminance_weights, np.float64)
        scale = np.asarray(scale, np.float64)
        height, width = rgb.shape[:2]
        fraction = blocks if isinstance(blocks, dict) else dict.fromkeys(EFFECTS, blocks)
        fraction = {effect: float(fraction.get(effect, 1.0)) for effect in EFFECTS}
        # One pass over the texels at the finest block any truth needs; the rest are sums of those.
        sums = BlockSums(rgb)
        if self.effects:
            sums(min(block_size(height, width, int(TRUTHS[effect][0].cells * fraction[effect]))
                     for effect in self.effects))
        # In float64 from the texels: the energy ratio is checked to 1e-6.
        totals = row_solid_angles(height, width) @ rgb.sum(axis=1, dtype=np.float64)
        self.energy = float(totals @ (scale * self.weights))
        dome = Dome(rgb, scale, np.asarray(rotation, np.float64), self.weights, sums, self.energy,
                    np.asarray(up, np.float64), tuple(glossy_alpha))
        self.truths = {effect: tuple(truth(dome, fraction[effect]) for truth in TRUTHS[effect])
                       for effect in self.effects}
        self.aggregation = {effect: truths[0].aggregation for effect, truths in self.truths.items()}

    def evaluate(
        self,
        lights: list[DistantLight],
        *,
        specular_lights: list[DistantLight] | None = None,
        dome_diffuse: float = 0.0,
        dome_specular: float = 0.0,
    ) -> dict:
        """
        The rig's error for each effect: the approximation is what a
        renderer adds up, the lights plus what of the dome still lights.

        Parameters
        ----------
        lights
            The rig as it lights diffuse surfaces (E⊥ times each light's
            ``inputs:diffuse``, over the source dome's).
        specular_lights
            The rig as it lights glossy surfaces (``inputs:specular``);
            ``lights`` if None. Hybrid mode: none.
        dome_diffuse, dome_specular
            The dome's own multipliers beside the rig, over the source
            dome's: 0 when the rig replaces it, 1 for specular in hybrid
            mode, 1 for both in add mode (its light counted twice).

        Returns
        -------
        dict
            ``{"energy": Σ E⊥ / ∫ L dω (luminance), "diffuse": {...},
            "renderCost": {...}, "glossy": {"0.2": {...}, …},
            "shadow": {...}, "aggregation": {...}}`` for the effects of the
            reference; each error as :func:`irradiance_error` gives it.
        """
        rig = RigLighting(lights, lights if specular_lights is None else specular_lights, dome_diffuse, dome_specular)
        carried = sum(float(light.illuminance @ self.weights) for light in lights)
        report: dict = {"energy": carried / self.energy if self.energy > 0 else math.nan}
        for truths in self.truths.values():
            for truth in truths:
                report.update(truth.measure(rig, report))
        report["aggregation"] = self.aggregation
        return report


def evaluate_lights(rgb: np.ndarray, lights: list[DistantLight], *, effects=EFFECTS, **options) -> dict:
    """
    :meth:`DomeReference.evaluate` of ``lights`` against a reference made
    for them (keyword options go to whichever takes them).

    Examples
    --------
    One light that is the whole environment:

    >>> from usdlightcut.core.rig import Region
    >>> from usdlightcut.core.projection.latlong import texel_directions
    >>> rgb = np.zeros((32, 64, 3), np.float32); rgb[8, 20] = 1000.0
    >>> e = 1000.0 * row_solid_angles(32, 64)[8]
    >>> light = DistantLight(texel_directions(32, 64)[8, 20], np.full(3, e), 0.0, Region(8, 9, 20, 21), 1.0)
    >>> report = evaluate_lights(rgb, [light], scale=np.ones(3), rotation=np.eye(3), effects=("diffuse",))
    >>> report["diffuse"]["relRMS"] < 1e-6, round(report["energy"], 12)
    (True, 1.0)
    """
    evaluate_keys = {"specular_lights", "dome_diffuse", "dome_specular"}
    reference = DomeReference(rgb, effects=effects, **{k: v for k, v in options.items() if k not in evaluate_keys})
    return reference.evaluate(lights, **{k: v for k, v in options.items() if k in evaluate_keys})

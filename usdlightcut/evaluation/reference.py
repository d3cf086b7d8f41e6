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

import json
import math
from typing import Callable

import numpy as np

from usdlightcut.core.background import Background, each_beside
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.effects import EFFECTS
from usdlightcut.core.irradiance import block_size
from usdlightcut.core.lights import emitted_energy
from usdlightcut.core.projection.latlong import row_solid_angles
from usdlightcut.core.rig import DistantLight
from usdlightcut.evaluation.blocks import BlockSums
from usdlightcut.evaluation.cells import PYRAMID_CELLS
from usdlightcut.evaluation.diffuse import DiffuseTruth
from usdlightcut.evaluation.effect import Dome, RigLighting
from usdlightcut.evaluation.glossy import GLOSSY_ROUGHNESS, GlossyTruth
from usdlightcut.evaluation.render_cost import RenderCostTruth
from usdlightcut.evaluation.shadow import ShadowTruth

__all__ = ["TRUTHS", "REPORT_ACCURACY", "REPORT_SHARE", "FINEST_ACCURACY", "DomeReference", "evaluate_lights"]

#: The certified bound the truths start from, relative: coarse, as a report
#: then tightens each to the error it measures (the budget asks a tenth of
#: its tolerance instead).
REPORT_ACCURACY = 1e-2

#: Measuring a rig (``--report``, ``evaluate``), a certified truth is refined
#: until its bound is at most this share of the error it reports, so that
#: the error's digits that are printed are the rig's, not the truth's ...
REPORT_SHARE = 0.1

#: ... but not below this bound: a rig as good as the texels themselves is
#: reported as such.
FINEST_ACCURACY = 1e-5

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


def _unpacked(saved: dict, effects: tuple) -> dict:
    """:meth:`DomeReference.saved`'s arrays back by effect and truth; ValueError if some are missing."""
    restored: dict = {"energy": float(np.asarray(saved["energy"]).ravel()[0])} if "energy" in saved else {}
    for effect in effects:
        restored[effect] = [{} for _ in TRUTHS[effect]]
    for key, value in saved.items():
        effect, _, rest = key.partition("/")
        if effect in restored and effect != "energy":
            index, _, name = rest.partition("/")
            restored[effect][int(index)][name] = (json.loads(bytes(value).decode()) if name == "aggregation"
                                                  else value)
    if "energy" not in restored or any(not part or "aggregation" not in part and index == 0
                                       for effect in effects for index, part in enumerate(restored[effect])):
        raise ValueError("the saved truths do not hold every effect asked")
    return restored


def _texel_energy(rgb: np.ndarray, weights: np.ndarray) -> float:
    """``Σ w·L Δω`` over the texels in float64 (``weights``: the scale times the luminance weights)."""
    height, width = rgb.shape[:2]
    return float((row_solid_angles(height, width) @ rgb.sum(axis=1, dtype=np.float64)) @ weights)


def _matches(reuse, rgb, scale, rotation, weights, up, finest: int) -> bool:
    """Whether ``reuse`` (a :class:`DomeReference` or None) holds truths of this very dome, from the same sums."""
    if reuse is None or reuse._dome.rgb is not rgb or reuse.sums.finest != finest:
        return False
    mine = (scale, rotation, weights, up)
    theirs = (reuse._dome.scale, reuse._dome.rotation, reuse._dome.luminance_weights, reuse._dome.up)
    return all(np.array_equal(np.asarray(a, np.float64), b) for a, b in zip(mine, theirs))


def _taken(reuse, effect: str, index: int, accuracy: float):
    """
    The truth ``index`` of ``effect`` that ``reuse`` (matched already, or
    None) gives this reference, or None: a certified one taken up from its
    grid (:meth:`~usdlightcut.evaluation.refinement.CertifiedTruth.adopted`),
    one that is the same at any block fraction (``shared``) as it is.
    """
    truths = reuse.truths.get(effect) if reuse is not None else None
    if truths is None:
        return None
    truth = truths[index]
    if getattr(truth, "adoptable", False):
        return truth.adopted(accuracy)
    return truth if getattr(truth, "shared", False) else None


def _cells(truth, fraction: float) -> int:
    """The block count a truth's grid starts from: a certified truth's own, refined as it needs."""
    return truth.cells if getattr(truth, "certified", False) else int(truth.cells * fraction)


class DomeReference:
    """
    The dome's truth for each of ``effects``, computed once, against which
    any number of rigs are then measured with :meth:`evaluate`. Each
    effect's truths are made, and measured, beside the others' (threads:
    :func:`usdlightcut.core.background.each_beside`), with the numbers they
    have one after the other (``tests/test_determinism.py``).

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
    accuracy
        The certified bound (relative) to which the diffuse and shadow
        truths refine their cells (:mod:`usdlightcut.evaluation.cells`);
        ``aggregation`` reports the bound each reached.
    blocks
        For the truths without a certified bound (glossy): a fraction of
        their default block count (:data:`GLOSSY_CELLS`), or a dict of them
        by effect: ``0.25`` is 4× faster and leaves about 2× the aggregation
        error, which ``aggregation`` estimates (``quarterBlocksChange``),
        with ``texelsPerBlock`` (1: the truth is the texture's own texels).

    tighten
        When measuring a rig, refine each certified truth until its bound
        is at most this share of the error it reports (down to
        :data:`FINEST_ACCURACY`); None: the bound stays ``accuracy``'s.
    energy
        The dome's luminance ``∫ Y dω`` when the caller has it in float64
        already (an energy table's total), or a function giving it when a
        rig is first measured (a table not yet made: the truths need not
        wait for it), instead of another pass over the texels.
    saved
        What :meth:`saved` gave for the same dome and options (a cache's
        entry): the truths are taken from it instead of computed. Raises
        ValueError if it does not hold them.
    reuse
        Another reference of the same map (the same array), scale,
        rotation, luminance weights and up (the budget's, for
        ``--report``): its certified truths of the effects asked, and its
        block sums, are taken up instead of computed again — each truth
        what this reference would compute alone, the same numbers, its
        rounds of refinement made once (:meth:`CertifiedTruth.adopted
        <usdlightcut.evaluation.refinement.CertifiedTruth.adopted>`).
        Ignored where it does not match.

    The diffuse truth's dense sums use float32 products (rounding 1e-7
    relative).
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
        accuracy: float = REPORT_ACCURACY,
        blocks: float | dict = 1.0,
        saved: dict | None = None,
        tighten: float | None = REPORT_SHARE,
        energy: float | Callable[[], float] | None = None,
        reuse: "DomeReference | None" = None,
    ):
        unknown = sorted(set(effects) - set(EFFECTS))
        if unknown:
            raise ValueError(f"unknown effect {unknown[0]!r}; choose from {', '.join(EFFECTS)}")
        self.effects = tuple(effect for effect in EFFECTS if effect in effects)
        self.tighten = tighten
        self.weights = np.asarray(luminance_weights, np.float64)
        scale = np.asarray(scale, np.float64)
        height, width = rgb.shape[:2]
        fraction = blocks if isinstance(blocks, dict) else dict.fromkeys(EFFECTS, blocks)
        fraction = {effect: float(fraction.get(effect, 1.0)) for effect in EFFECTS}
        if not accuracy > 0:
            raise ValueError(f"accuracy must be positive, got {accuracy}")
        restored = _unpacked(saved, self.effects) if saved is not None else None
        # One pass over the texels, at the finest block any truth starts from or refines through
        # (the certified truths' quarters come from the blocks down to PYRAMID_CELLS); every coarser
        # block is summed from it, so a truth's sums never depend on which other effects were asked.
        finest = min([block_size(height, width, PYRAMID_CELLS)]
                     + [block_size(height, width, _cells(TRUTHS[effect][0], fraction[effect]))
                        for effect in self.effects])
        if restored is not None or not _matches(reuse, rgb, scale, rotation, self.weights, up, finest):
            reuse = None
        sums = reuse.sums if reuse is not None else BlockSums(rgb)
        if restored is None:
            if self.effects:
                sums(finest)
            # In float64 from the texels (the energy ratio is checked to 1e-6), beside the truths: only a
            # rig's measure needs it.
            self._energy = energy if callable(energy) else (float(energy), 0.0) if energy is not None else \
                Background(_texel_energy, rgb, scale * self.weights)
        else:
            self._energy = (restored.pop("energy"), 0.0)
        dome = Dome(rgb, scale, np.asarray(rotation, np.float64), self.weights, sums,
                    np.asarray(up, np.float64), tuple(glossy_alpha), float(accuracy))
        self.sums = sums
        self._dome = dome

        def made(effect: str) -> tuple:
            return tuple(_taken(reuse, effect, index, dome.accuracy)
                         or truth(dome, fraction[effect], None if restored is None else restored[effect][index])
                         for index, truth in enumerate(TRUTHS[effect]))

        try:  # each effect's truths beside the others' (each reads only the shared block sums)
            self.truths = dict(zip(self.effects, each_beside(made, self.effects)))
        except KeyError as missing:
            raise ValueError(f"the saved truths lack {missing}") from None

    @property
    def energy(self) -> float:
        """The dome's luminance ``∫ Y dω`` (float64)."""
        if isinstance(self._energy, Background):
            self._energy = self._energy.result()
        elif callable(self._energy):
            self._energy = (float(self._energy()), 0.0)
        return self._energy[0]

    @property
    def aggregation(self) -> dict:
        """Each effect's truth's own error (its ``aggregation``), as refined so far."""
        return {effect: truths[0].aggregation for effect, truths in self.truths.items()}

    @classmethod
    def restored(cls, rgb: np.ndarray, saved: dict | None, **options) -> "DomeReference | None":
        """
        The reference a cache's entry ``saved`` holds (:meth:`saved`) for
        ``rgb`` and ``options``, or None when there is none or it does not
        hold these truths: such an entry is made again, never trusted.
        """
        if saved is None:
            return None
        try:
            return cls(rgb, **options, saved=saved)
        except ValueError:
            return None

    def saved(self) -> dict[str, np.ndarray]:
        """
        Every truth's result as named numeric arrays (a cache's entry; its
        ``aggregation`` as JSON bytes), which ``saved=`` takes back.
        """
        arrays = {"energy": np.array([self.energy])}
        for effect, truths in self.truths.items():
            for index, truth in enumerate(truths):
                for name, value in truth.saved().items():
                    key = f"{effect}/{index}/{name}"
                    arrays[key] = (np.frombuffer(json.dumps(value, sort_keys=True).encode(), np.uint8)
                                   if name == "aggregation" else np.asarray(value, np.float64))
        return arrays

    def evaluate(
        self,
        lights: list[DistantLight],
        *,
        specular_lights: list[DistantLight] | None = None,
        dome_diffuse: float = 0.0,
        dome_specular: float = 0.0,
        dome_shadows: bool = True,
        dome_lights: int = 0,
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
        dome_shadows, dome_lights
            Whether the renderer occludes the dome's light (a rasterizer's
            prefiltered dome does not); without, the dome's share and the
            last ``dome_lights`` of ``lights`` (what the dome lost, as
            negative lights: keys + residual) light the shadow case
            unoccluded.

        Returns
        -------
        dict
            ``{"energy": what the lights emit, Σ E⊥·2/(1 + cos θ), over
            ∫ L dω (luminance; with ``dome_lights``, the kept dome's light
            included), "diffuse": {...},
            "renderCost": {...}, "glossy": {"0.2": {...}, …},
            "shadow": {...}, "aggregation": {...}}`` for the effects of the
            reference; each error as :func:`irradiance_error` gives it.
        """
        rig = RigLighting(lights, lights if specular_lights is None else specular_lights, dome_diffuse, dome_specular,
                          dome_shadows, dome_lights)
        # The rig's lights as a renderer reads them; the last dome_lights stand for texels (E⊥ = their energy).
        shown = len(lights) - dome_lights
        carried = sum(float((emitted_energy(light) if index < shown else light.illuminance) @ self.weights)
                      for index, light in enumerate(lights))
        report: dict = {"energy": math.nan}  # first in the report; the dome's is asked last (made beside)

        def measured(effect: str) -> dict:
            truths, part = self.truths[effect], dict(report)
            for truth in truths:
                part.update(truth.measure(rig, part))
            for _ in range(3):  # a round or two: the error moves by less than the bound it had
                target = self._tightened(truths[0], part.get(effect))
                if target is None or not truths[0].tighten(target):
                    break
                for truth in truths:
                    part.update(truth.measure(rig, part))
            return {key: value for key, value in part.items() if key not in report}

        for part in each_beside(measured, self.effects):  # each effect beside the others, reported in order
            report.update(part)
        if dome_lights:  # a kept dome of another texture: its light (the source's less what it lacks) is carried too
            carried += dome_diffuse * self.energy
        report["energy"] = carried / self.energy if self.energy > 0 else math.nan
        report["aggregation"] = self.aggregation
        return report

    def _tightened(self, truth, error: dict | None) -> float | None:
        """The accuracy a certified truth must be refined to for the error it measured, or None."""
        if not (self.tighten and getattr(truth, "certified", False) and error and "relRMS" in error):
            return None
        target = max(self.tighten * error["relRMS"], FINEST_ACCURACY)
        return 0.9 * target if truth.aggregation["bound"] > target else None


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
    evaluate_keys = {"specular_lights", "dome_diffuse", "dome_specular", "dome_shadows", "dome_lights"}
    reference = DomeReference(rgb, effects=effects, **{k: v for k, v in options.items() if k not in evaluate_keys})
    return reference.evaluate(lights, **{k: v for k, v in options.items() if k in evaluate_keys})

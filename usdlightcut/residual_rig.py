"""
Key lights and a residual dome: the rig of ``--dome-mode residual``
===================================================================

The environment's compact bright sources (:mod:`usdlightcut.core.keys`)
become DistantLights, each with its energy above the local background; the
dome keeps the rest as a residual texture (:mod:`usdlightcut.writers.residual`)
that the rig layer points the dome at. Per RGB channel what the keys emit as
a renderer reads a ``normalize = true`` cone (``E⊥·2/(1 + cos θ)``, their E⊥
the energy's facing fraction) plus the residual's ∫ L dω is the dome's
∫ L dω, with the residual's values as the file stores them (half or float,
like the source).

The residual is written in the latlong layout the conversion reads; a source
in another layout gets ``inputs:texture:format = "latlong"`` beside it.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from usdlightcut.budget import Plan
from usdlightcut.budget.residual import excess_lights, residual_choice, residual_errors, residual_wanted
from usdlightcut.budget.search import budget_truth, error_bound, truth_error
from usdlightcut.core.cut import CutResult
from usdlightcut.core.keys import KeyExtraction, extract_keys
from usdlightcut.core.lights import facing_fraction
from usdlightcut.core.profiles import Profile
from usdlightcut.core.projection.latlong import direction_to_uv, uv_to_direction
from usdlightcut.core.rig import DistantLight, Region, rotated
from usdlightcut.environment import Environment
from usdlightcut.errors import BadInputError
from usdlightcut.progress import Progress
from usdlightcut.usd.dome import DomeSource
from usdlightcut.writers.residual import stored_values

__all__ = ["ResidualRig", "residual_rig", "residual_digest", "considered", "consider_residual"]

#: The dome cache's kind of a ``-n auto`` weighing that kept the replace rig (:func:`consider_residual`).
KEPT_REPLACE_KIND = "residual-declined"


@dataclass
class ResidualRig:
    """The key lights (as a :class:`CutResult`) and the residual texture the dome keeps."""

    result: CutResult
    residual: np.ndarray  #: ``(H, W, 3)`` float32, the values the file holds
    extraction: KeyExtraction
    pixel_type: str  #: ``half`` or ``float``, the source's
    chromaticities: tuple | None  #: the source's, written in the residual's header
    texture_format: str | None  #: ``latlong`` when the source's layout was another

    @cached_property
    def digest(self) -> str:
        """:func:`residual_digest` of the residual, once (every output that names the residual records it)."""
        return residual_digest(self.residual)

    def report(self) -> dict:
        """The keys and the rule that chose them, for ``--json`` and the summary."""
        return {
            "keys": len(self.result.lights),
            "candidates": self.extraction.candidates,
            "rule": self.extraction.rule,
            "shares": [round(float(key.share), 6) for key in self.extraction.keys],
            "angles": [round(float(key.angle), 4) for key in self.extraction.keys],
            "pixelType": self.pixel_type,
        }


def residual_digest(residual: np.ndarray) -> str:
    """SHA-256 of a residual's stored values (shape and float32 bytes): what ``check`` compares."""
    values = np.ascontiguousarray(residual, np.float32)
    digest = hashlib.sha256(repr(values.shape).encode())
    digest.update(values.tobytes())
    return digest.hexdigest()


def _key_regions(rgb: np.ndarray, residual: np.ndarray, keys) -> list[Region]:
    """
    Each key's rows and columns: the bounding rectangle of the texels the
    residual changed nearest to it (all columns where they wrap the seam),
    else the texel it points at. It names the light's texels in the layer.
    """
    height, width = rgb.shape[:2]
    rows, columns = np.nonzero(np.any(residual != rgb, axis=-1))
    changed = uv_to_direction((columns + 0.5) / width, (rows + 0.5) / height)
    regions = []
    nearest = (np.argmax(changed @ np.stack([key.direction for key in keys]).T, axis=1)
               if len(rows) else np.zeros(0, int))
    for index, key in enumerate(keys):
        mine = nearest == index
        if not mine.any():
            u, v = direction_to_uv(np.asarray(key.direction, np.float64)[None])
            row, column = min(int(v[0] * height), height - 1), min(int(u[0] * width), width - 1)
            regions.append(Region(row, row + 1, column, column + 1))
            continue
        r, c = rows[mine], columns[mine]
        wraps = c.max() - c.min() > width // 2
        regions.append(Region(int(r.min()), int(r.max()) + 1, 0 if wraps else int(c.min()),
                              width if wraps else int(c.max()) + 1))
    return regions


def residual_rig(environment: Environment, dome: DomeSource, *, weights: np.ndarray, total_energy: float,
                 count: int | None = None, angle: float | None = None, required: bool = True) -> ResidualRig:
    """
    The key lights of ``environment`` (the dome's texture as the conversion
    reads it) and its residual. ``count``: ``--keys``; ``angle``: ``--angle``
    (else each key's measured angular diameter). ``required``: no key is an
    error (else a rig of no lights).

    Raises
    ------
    BadInputError
        No compact bright source (``required``): there is no key to take
        out of the dome.
    """
    texture = environment.texture
    rgb = np.asarray(texture.rgb, np.float32)
    pixel_type = texture.pixel_type if environment.layout == "latlong" else "float"
    extraction = extract_keys(rgb, scale=dome.radiance_scale, luminance_weights=weights, count=count,
                              stored=stored_values(pixel_type))
    if not extraction.keys and required:
        raise BadInputError(f"{dome.path}: {extraction.message or 'no compact bright source'}; "
                            "--dome-mode residual has no key light to take out of it (use replace)")
    lights = []
    regions = _key_regions(rgb, extraction.residual, extraction.keys) if extraction.keys else []
    for key, region in zip(extraction.keys, regions):
        # A fixed --angle: the E⊥ at which that cone emits the key's energy (its facing fraction), as the key's own.
        light = DistantLight(direction=np.asarray(key.direction, np.float64),
                             illuminance=np.asarray(key.illuminance if angle is None
                                                    else key.energy * facing_fraction(angle), np.float64),
                             angle=float(key.angle if angle is None else angle),
                             region=region, energy_fraction=float(key.share))
        lights.append(rotated(light, dome.rotation) if dome.rotation is not None else light)
    result = CutResult(lights=lights, regions=[light.region for light in lights], total_energy=total_energy,
                       luminance_weights=np.asarray(weights, np.float64))
    return ResidualRig(result, extraction.residual, extraction, pixel_type, texture.chromaticities,
                       None if environment.layout == "latlong" else "latlong")


def considered(profile: Profile) -> bool:
    """Whether ``-n auto`` weighs keys + residual for this renderer: one that path-traces domes or caps its lights."""
    return profile.dome_lighting == "sampled" or profile.max_lights is not None


def consider_residual(environment: Environment, dome: DomeSource, plan: Plan, *, profile: Profile,
                      weights: np.ndarray, table, up: np.ndarray, tolerance: float, max_n: int,
                      replace_budget: dict | None, cache=None, key: dict | None = None,
                      progress: Progress | None = None, angle: float | None = None,
                      truth: dict | None = None) -> tuple[ResidualRig | None, dict]:
    """
    ``-n auto`` weighing keys + residual dome
    (:func:`usdlightcut.budget.residual.residual_choice`): the residual rig
    if chosen (else None), and the budget's report of it, or of why not.
    ``plan``: the plan of a residual rig (its effects are measured against
    the dome's certified truth, the same a replace rig's search uses: the
    search's own, ``truth["reference"]``, when it left one).
    """
    progress = progress or Progress(enabled=False)
    # A weighing that kept the replace rig is kept in the dome cache: a warm run then extracts no keys (nor
    # decodes the texture for them). One that chose keys + residual needs the rig, so is made again.
    kept_key = None if cache is None or key is None else {
        **key, "plan": plan.signature(), "tolerance": float(tolerance), "maxN": int(max_n), "angle": angle,
        "replace": None if replace_budget is None else {
            name: replace_budget[name] for name in ("met", "tolerance", "n", "bound") if name in replace_budget}}
    kept = None if kept_key is None else cache.get(KEPT_REPLACE_KIND, kept_key)
    if kept is not None:
        return None, json.loads(bytes(kept["choice"]).decode())
    rig = residual_rig(environment, dome, weights=weights, total_energy=table.total, angle=angle, required=False)
    keys = rig.result.lights
    share = sum(key.share for key in rig.extraction.keys)
    measured = None
    if residual_wanted(profile, len(keys), replace_budget, share):
        measured = _measured(rig, environment, dome, plan, weights=weights, table=table, up=up, tolerance=tolerance,
                             cache=cache, key=key, progress=progress, dome_shadows=profile.dome_lighting != "filtered",
                             reference=(truth or {}).get("reference"))
    chosen, reason = residual_choice(profile, len(keys), share, replace_budget,
                                     None if measured is None else measured["bound"])
    choice = {"considered": "residual", "chosen": chosen, "reason": reason, "keys": len(keys)}
    if measured is not None:
        choice["errors"] = measured["errors"]
    if not chosen:
        if kept_key is not None:
            cache.put(KEPT_REPLACE_KIND, kept_key,
                      {"choice": np.frombuffer(json.dumps(choice, sort_keys=True).encode(), np.uint8)})
        return None, choice
    replaced = None if replace_budget is None else {
        name: replace_budget[name] for name in ("n", "met", "errors", "bound") if name in replace_budget}
    return rig, {"tolerance": tolerance, "maxN": int(max_n), "met": bool(measured["bound"] <= tolerance),
                 "n": len(keys), "errors": measured["errors"], "bound": measured["bound"], "steps": [],
                 "evaluatorError": measured["margins"], "domeModeChoice": choice, "replaceRig": replaced,
                 "cache": "none", **{name: measured[name] for name in ("samplingErrors",) if name in measured}}


def _measured(rig: ResidualRig, environment: Environment, dome: DomeSource, plan: Plan, *, weights, table, up,
              tolerance: float, cache, key, progress: Progress, dome_shadows: bool, reference=None) -> dict:
    """
    The residual rig's errors against the dome's certified truth
    (``reference``, else made or read from the cache), their bound and the
    truth's margins.
    """
    rgb = environment.texture.rgb
    if reference is None:
        reference, _ = budget_truth(rgb, plan, tolerance, cache, key, progress, energy=table.total,
                                    scale=dome.radiance_scale, rotation=dome.rotation, luminance_weights=weights,
                                    up=up)
    margins = {} if reference is None else {effect: truth_error(value) for effect, value in reference.aggregation.items()}
    excess = excess_lights(rgb, rig.residual, len(rig.result.lights), scale=dome.radiance_scale,
                           rotation=dome.rotation, luminance_weights=weights)
    errors, sampling = residual_errors(reference, rig.result.lights, excess, plan, dome_shadows=dome_shadows)
    return {"errors": errors, "bound": error_bound(errors, margins, sampling), "margins": margins,
            **({"samplingErrors": sampling} if sampling else {})}

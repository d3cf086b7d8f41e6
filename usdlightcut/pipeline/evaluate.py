"""
How close any rig layer is to its dome: :func:`evaluate_rig`
============================================================

``usdlightcut evaluate STAGE [RIG]``: the rig composed over its stage
(:func:`usdlightcut.pipeline.compose_rig`) is graded against the dome it
stands for, effect by effect (:mod:`usdlightcut.evaluation`).
"""

from __future__ import annotations

import hashlib
from dataclasses import replace

import numpy as np
from threadpoolctl import threadpool_limits

from usdlightcut.budget.residual import difference_lights
from usdlightcut.core.effects import EFFECTS
from usdlightcut.core.geometry import world_up
from usdlightcut.environment import load_environment, texture_hash
from usdlightcut.errors import BadInputError
from usdlightcut.evaluation import GLOSSY_ROUGHNESS, DomeReference
from usdlightcut.pipeline.compose import compose_rig
from usdlightcut.version import code_digest

__all__ = ["evaluate_rig", "KEPT_DOME_REGIONS", "REPORT_TRUTH"]

#: Regions of the difference between the source dome and a dome the rig
#: points at another texture, as lights (a residual's difference is its keys'
#: sources: a few thousand texels, which 1024 regions cut finely).
KEPT_DOME_REGIONS = 1024


def _divided(lights: list, factor: float) -> list:
    """The lights with E⊥ over ``factor``; none where ``factor`` is 0 (nothing to be relative to)."""
    return [replace(light, illuminance=light.illuminance / factor) for light in lights] if factor > 0 else []


def _scaled(lights: list, factor: float) -> list:
    """The lights with E⊥ times ``factor`` (the dome's share they belong to); none where it is 0."""
    return [replace(light, illuminance=light.illuminance * factor) for light in lights] if factor > 0 else []


def _kept_dome_difference(rig, environment, bad_texels: str, colorspace: str | None) -> list:
    """
    A rig that points the dome at another texture (``--dome-mode residual``):
    what that dome lacks of the source's, as lights
    (:func:`usdlightcut.budget.residual.difference_lights`), so that the dome
    kept is measured as the source's dome plus them. None otherwise.
    """
    if not rig.texture_overridden:
        return []
    kept = load_environment(rig.composed_dome, bad_texels=bad_texels, colorspace=colorspace).texture.rgb
    rgb = environment.texture.rgb
    if kept.shape != rgb.shape:
        raise BadInputError(f"the rig points {rig.source.path} at a {kept.shape[1]}x{kept.shape[0]} texture, the "
                            f"source's is {rgb.shape[1]}x{rgb.shape[0]}: evaluate compares them texel by texel")
    scale, own = np.asarray(rig.dome_scale, np.float64), np.asarray(rig.composed_dome_scale, np.float64)
    # The kept dome's radiance in the source texture's units (the reference's scale).
    kept = kept * np.where(scale > 0, own / np.where(scale > 0, scale, 1.0), 0.0).astype(np.float32)
    return difference_lights(rgb, kept, KEPT_DOME_REGIONS, scale=scale, rotation=rig.source.rotation,
                             luminance_weights=environment.color_space[1])


def _measured(rig, environment, bad_texels: str, colorspace: str | None) -> dict:
    """What :meth:`DomeReference.evaluate` measures of ``rig``: its lights and the dome's own share beside them."""
    # Relative to what the dome gave in the source stage.
    dome_diffuse = rig.dome_diffuse / rig.source_diffuse if rig.source_diffuse > 0 else 0.0
    dome_specular = rig.dome_specular / rig.source_specular if rig.source_specular > 0 else 0.0
    lacks = _kept_dome_difference(rig, environment, bad_texels, colorspace)
    return dict(
        lights=_divided(rig.diffuse, rig.source_diffuse) + _scaled(lacks, dome_diffuse),
        specular_lights=_divided(rig.specular, rig.source_specular) + _scaled(lacks, dome_specular),
        dome_diffuse=dome_diffuse,
        dome_specular=dome_specular,
        dome_shadows=rig.profile.dome_lighting != "filtered",
        dome_lights=len(lacks) if dome_diffuse else 0,
    )


#: The dome cache's kind for the truths a report reached (:func:`evaluate_rig`'s ``cache``).
REPORT_TRUTH = "report-truth"


def _truth_key(environment, dome: dict, measured: dict, bad_texels: str, colorspace: str | None,
               layer: str | None) -> dict:
    """
    What the truths a report reached depend on: the map (the texture's bytes
    and how they were read), the dome, the effects, the code, and the lights
    measured (a report refines its truths to the error it measures).
    """
    lights = hashlib.sha256()
    for name in ("lights", "specular_lights"):
        for light in measured[name]:
            lights.update(np.asarray([*light.direction, *light.illuminance, light.angle], np.float64).tobytes())
        lights.update(b"|")
    others = {name: value for name, value in measured.items() if name not in ("lights", "specular_lights")}
    # The layout too: the same bytes read as another layout (inputs:texture:format) are another latlong map.
    return {"texture": environment.digest, "badTexels": bad_texels, "colorspace": colorspace, "layer": layer,
            "layout": environment.layout, "size": list(environment.texture.shape), "lights": lights.hexdigest(),
            "measure": {name: float(value) for name, value in others.items()}, "effects": list(dome["effects"]),
            **{name: np.asarray(dome[name], np.float64).ravel().tolist()
               for name in ("scale", "rotation", "luminance_weights", "up", "glossy_alpha")},
            "code": code_digest()}


# One BLAS thread, as in a conversion: the truths' products then round alike whatever the cores, so that a
# report reusing the budget's truth (made so) and a fresh evaluation give the same digits.
@threadpool_limits.wrap(limits=1, user_api="blas")
def evaluate_rig(
    stage_path: str,
    rig_path: str | None = None,
    *,
    dome: str | None = None,
    effects=None,
    bad_texels: str = "zero",
    colorspace: str | None = None,
    layer: str | None = None,
    time: float | None = None,
    glossy_alpha=None,
    profile: str = "usd",
    environment=None,
    reference: DomeReference | None = None,
    cache=None,
) -> dict:
    """
    Errors of the rig layer ``rig_path`` (any rig: ours or not) against the
    dome of ``stage_path``, effect by effect (:mod:`usdlightcut.evaluation`).

    The rig is sublayered over the stage and read as a renderer reads
    UsdLux: its DistantLights beside the dome (``<dome>_lightcut``) and
    whatever of the dome still lights in the composition (hybrid mode keeps
    its specular; add mode all of it). ``glossy_alpha``: the GGX α of the
    glossy effect (default :data:`usdlightcut.evaluation.GLOSSY_ROUGHNESS`).
    ``profile``: read the rig, and the dome, as that renderer does
    (:mod:`usdlightcut.core.profiles`; default the UsdLux spec).
    ``environment``: the source dome's texture as
    :func:`usdlightcut.environment.load_environment` read it with these
    ``bad_texels``, ``colorspace`` and ``layer`` (the conversion's, for
    ``--report``): used, not read again, when its bytes are the source's
    (their hash). ``reference``: a truth already made of that texture (the
    budget's, for ``--report``): its certified truths are taken up where
    they are of the same dome (``DomeReference(reuse=…)``), the report's
    numbers the same as without it, their refinement not made again.
    ``cache``: a :class:`usdlightcut.cache.ArrayCache` that keeps the
    truths the report reached, by the texture's bytes, how it was read,
    the dome, the effects, the lights measured and the code: the same rig
    measured again (a warm ``--report``) costs a lookup, with the same
    numbers.

    Raises
    ------
    BadInputError
        An unknown effect, or anything :func:`usdlightcut.pipeline.compose_rig`
        or the texture's reading refuses.
    """
    effects = EFFECTS if effects is None else tuple(effects)
    unknown = sorted(set(effects) - set(EFFECTS))
    if unknown:
        raise BadInputError(f"unknown effect {unknown[0]!r}; choose from {', '.join(EFFECTS)}")
    rig = compose_rig(stage_path, rig_path, dome=dome, time=time, profile=profile)
    source = rig.source
    if environment is None or environment.digest != texture_hash(source):
        environment = load_environment(source, bad_texels=bad_texels, colorspace=colorspace, layer=layer)
    if not (np.any(environment.texture.rgb > 0) and np.any(np.asarray(rig.dome_scale) > 0)):
        raise BadInputError(f"{source.path} gives no light: there is nothing to measure a rig against")
    dome = dict(scale=rig.dome_scale, rotation=source.rotation, luminance_weights=environment.color_space[1],
                up=world_up(source.up_axis), effects=effects,
                glossy_alpha=GLOSSY_ROUGHNESS if glossy_alpha is None else tuple(glossy_alpha))
    measured = _measured(rig, environment, bad_texels, colorspace)
    key = None if cache is None else _truth_key(environment, dome, measured, bad_texels, colorspace, layer)
    restored = DomeReference.restored(environment.texture.rgb, cache.get(REPORT_TRUTH, key) if key is not None
                                      else None, **dome)
    truth = restored if restored is not None else DomeReference(environment.texture.rgb, **dome, reuse=reference)
    report = truth.evaluate(measured.pop("lights"), **measured)
    if key is not None and restored is None:  # none kept, or one refused: the truths made here replace it
        cache.put(REPORT_TRUTH, key, truth.saved())
    report["rig"] = rig.rig_path
    report["dome"] = source.path
    report["profile"] = rig.profile.name
    return report

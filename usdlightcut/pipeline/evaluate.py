"""
How close any rig layer is to its dome: :func:`evaluate_rig`
============================================================

``usdlightcut evaluate STAGE [RIG]``: the rig composed over its stage
(:func:`usdlightcut.pipeline.compose_rig`) is graded against the dome it
stands for, effect by effect (:mod:`usdlightcut.evaluation`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from usdlightcut.core.effects import EFFECTS
from usdlightcut.core.geometry import world_up
from usdlightcut.environment import load_environment
from usdlightcut.errors import BadInputError
from usdlightcut.evaluation import GLOSSY_ROUGHNESS, DomeReference
from usdlightcut.pipeline.compose import compose_rig

__all__ = ["evaluate_rig"]


def _divided(lights: list, factor: float) -> list:
    """The lights with E⊥ over ``factor``; none where ``factor`` is 0 (nothing to be relative to)."""
    return [replace(light, illuminance=light.illuminance / factor) for light in lights] if factor > 0 else []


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
    environment = load_environment(source, bad_texels=bad_texels, colorspace=colorspace, layer=layer)
    if not (np.any(environment.texture.rgb > 0) and np.any(np.asarray(rig.dome_scale) > 0)):
        raise BadInputError(f"{source.path} gives no light: there is nothing to measure a rig against")
    reference = DomeReference(
        environment.texture.rgb,
        scale=rig.dome_scale,
        rotation=source.rotation,
        luminance_weights=environment.color_space[1],
        up=world_up(source.up_axis),
        effects=effects,
        glossy_alpha=GLOSSY_ROUGHNESS if glossy_alpha is None else tuple(glossy_alpha),
    )
    # Relative to what the dome gave in the source stage.
    report = reference.evaluate(
        _divided(rig.diffuse, rig.source_diffuse),
        specular_lights=_divided(rig.specular, rig.source_specular),
        dome_diffuse=rig.dome_diffuse / rig.source_diffuse if rig.source_diffuse > 0 else 0.0,
        dome_specular=rig.dome_specular / rig.source_specular if rig.source_specular > 0 else 0.0,
    )
    report["rig"] = rig.rig_path
    report["dome"] = source.path
    report["profile"] = rig.profile.name
    return report

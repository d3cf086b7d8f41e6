"""
A rig over its stage, as a renderer composes them: :func:`compose_rig`
======================================================================

The one way :func:`usdlightcut.pipeline.evaluate_rig` and the render check
read a rig: the rig layer is sublayered over the source stage, its
DistantLights beside the dome are read as the renderer reads UsdLux
(:func:`usdlightcut.usd.rig_reader.read_distant_lights`), and so is what of
the dome still lights in the composition (hybrid mode keeps its specular,
add mode all of it).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from pxr import Sdf, Tf, Usd

from usdlightcut.core.profiles import Profile, profile_named
from usdlightcut.errors import BadInputError, require_file
from usdlightcut.paths import default_output_path
from usdlightcut.usd.dome import DomeSource, default_time, read_dome
from usdlightcut.usd.layer import rig_scope_path
from usdlightcut.usd.rig_reader import dome_share, read_distant_lights
from usdlightcut.usd.stage import open_stage

__all__ = ["ComposedRig", "compose_rig"]


@dataclass
class ComposedRig:
    """A rig layer sublayered over its source stage, as a renderer composes them (:func:`compose_rig`)."""

    rig_path: str
    source: DomeSource  #: the source stage's dome
    stage: Usd.Stage  #: the source stage
    composed: Usd.Stage  #: rig over source
    time: Usd.TimeCode  #: the time code the dome is read at
    profile: Profile  #: the renderer the rig is read for
    diffuse: list  #: the rig's lights on diffuse surfaces (:class:`usdlightcut.core.rig.DistantLight`)
    specular: list  #: and on glossy ones
    dome_diffuse: float  #: what of the dome still lights beside the rig (:func:`~usdlightcut.usd.rig_reader.dome_share`)
    dome_specular: float
    source_diffuse: float  #: the dome's multipliers in the source stage, as the renderer reads them
    source_specular: float

    @property
    def dome_scale(self):
        """The RGB factor the renderer puts on the dome's texture."""
        return self.profile.dome_scale_of(self.source)


def _rig_layer(stage_path: str, rig_path: str | None) -> str:
    """The rig layer's path (default ``<stage>.lightcut.usda``), once both files are known to open."""
    require_file(stage_path, "stage")
    rig_path = rig_path or default_output_path(stage_path)
    require_file(rig_path, "rig layer")
    try:
        rig_layer = Sdf.Layer.FindOrOpen(rig_path)
    except Tf.ErrorException:
        rig_layer = None
    if rig_layer is None:  # a bad sublayer is only a warning to USD: refuse it here
        raise BadInputError(f"cannot open rig layer {rig_path!r}")
    return rig_path


def compose_rig(stage_path: str, rig_path: str | None, *, dome: str | None = None, time: float | None = None,
                profile: str = "usd") -> ComposedRig:
    """
    Open ``stage_path`` and the rig layer ``rig_path`` (default
    ``<stage>.lightcut.usda``), sublayer the rig over the stage and read
    the rig's lights and what of the dome still lights, as ``profile``'s
    renderer does.

    Raises
    ------
    BadInputError
        A missing or unreadable stage or rig, an unknown profile, a rig
        without DistantLights beside the dome.
    """
    try:
        renderer = profile_named(profile)
    except ValueError as error:
        raise BadInputError(str(error)) from None
    rig_path = _rig_layer(stage_path, rig_path)
    stage = open_stage(stage_path)
    source = read_dome(stage, dome, time)
    when = default_time(stage) if source.time is None else Usd.TimeCode(source.time)
    root = Sdf.Layer.CreateAnonymous(".usda")
    root.subLayerPaths.append(os.path.abspath(rig_path))
    root.subLayerPaths.append(stage.GetRootLayer().identifier)
    composed = Usd.Stage.Open(root)  # both layers are known to open
    scope = str(rig_scope_path(source.path))
    lights = read_distant_lights(composed, scope, when, renderer)
    diffuse = [read.on_diffuse() for read in lights if read.diffuse > 0]
    specular = [read.on_specular() for read in lights if read.specular > 0]
    if not diffuse and not specular:
        raise BadInputError(f"{rig_path!r} has no DistantLights under {scope}")
    dome_diffuse, dome_specular = dome_share(composed, source.path, when, renderer)
    source_diffuse, source_specular = ((source.diffuse, source.specular) if renderer.dome_multipliers
                                       else (1.0, 1.0))
    return ComposedRig(rig_path, source, stage, composed, when, renderer, diffuse, specular,
                       dome_diffuse, dome_specular, source_diffuse, source_specular)

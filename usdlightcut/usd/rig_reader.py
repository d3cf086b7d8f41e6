"""
Reading DistantLights back as a renderer reads UsdLux
=====================================================

The one reader of authored DistantLights: the evaluation of a rig over its
stage (:func:`usdlightcut.pipeline.compose_rig`), the render check and
``usdlightcut diff`` all see a light through :func:`read_distant_lights`.

-   :func:`read_distant_lights`: every light under a prim that a renderer
    draws (active, visible, not in a ``class``), with its E⊥, cone angle,
    direction and its ``inputs:diffuse`` / ``inputs:specular`` factors.
-   :func:`dome_share`: what of a DomeLight still lights in a composed stage.

A light's E⊥ follows the UsdLux specification: ``intensity · 2^exposure ·
color`` (· the blackbody colour where ``enableColorTemperature`` is on), and
times π·sin²(angle/2) where ``normalize`` is off (then ``intensity`` is the
radiance of the light's disc, not its illuminance). Its direction is its
prim's +Z axis in the world. A renderer profile (any object with
``read(illuminance, angle)``, :class:`usdlightcut.core.profiles.Profile`)
turns those into what that renderer makes of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pxr import Gf, Sdf, Usd, UsdGeom, UsdLux

from usdlightcut.core.rig import DistantLight, Region
from usdlightcut.errors import BadInputError
from usdlightcut.usd.dome import blackbody_rgb, value_at

__all__ = ["ReadLight", "read_distant_lights", "dome_share"]

#: The prims a renderer composes and draws: ``over`` ancestors count (a rig
#: layer opened alone holds its lights under ``over`` prims), ``class``
#: prims and inactive or unloaded ones do not.
_DRAWN = Usd.PrimIsActive & Usd.PrimIsLoaded & ~Usd.PrimIsAbstract

#: The region of a light read back: the texels it stood for are not authored
#: on the light itself, so the whole map.
_WHOLE_MAP = Region(0, 1, 0, 1)


@dataclass(frozen=True)
class ReadLight:
    """One authored DistantLight as a renderer reads it."""

    path: str  #: the prim's path in the stage read
    #: its direction (unit, toward the light, world frame), E⊥ (RGB) and cone angle (degrees)
    light: DistantLight
    diffuse: float  #: its ``inputs:diffuse`` factor
    specular: float  #: its ``inputs:specular`` factor

    @property
    def name(self) -> str:
        return Sdf.Path(self.path).name

    def on_diffuse(self) -> DistantLight:
        """The light on diffuse surfaces: E⊥ times its ``inputs:diffuse``."""
        return _scaled(self.light, self.diffuse)

    def on_specular(self) -> DistantLight:
        """The light on glossy surfaces: E⊥ times its ``inputs:specular``."""
        return _scaled(self.light, self.specular)


def _scaled(light: DistantLight, factor: float) -> DistantLight:
    return DistantLight(light.direction, light.illuminance * factor, light.angle, light.region, 0.0)


#: The UsdLux inputs every DistantLight is read by, each with the value it takes where it
#: resolves to none (blocked), in the order :func:`_inputs` gives them.
_INPUTS = (("inputs:angle", 0.53), ("inputs:intensity", 1.0), ("inputs:exposure", 0.0),
           ("inputs:color", (1.0, 1.0, 1.0)), ("inputs:enableColorTemperature", False),
           ("inputs:normalize", False), ("inputs:diffuse", 1.0), ("inputs:specular", 1.0))


def _inputs(prim: Usd.Prim, time: Usd.TimeCode) -> list:
    """The values of :data:`_INPUTS` at ``time``, read by name on the prim (the schema's getters cost as much again)."""
    attribute = prim.GetAttribute
    return [value_at(attribute(name), time, fallback) for name, fallback in _INPUTS]


def _illuminance(prim: Usd.Prim, angle: float, time: Usd.TimeCode, inputs: list) -> list[float]:
    """E⊥ (RGB) of a DistantLight of cone ``angle`` by the UsdLux specification, from its :func:`_inputs`."""
    _, intensity, exposure, color, temperature_on, normalize = inputs[:6]
    value = float(intensity) * 2.0 ** float(exposure)
    # Indexed: iterating a Gf vector costs ten times as much.
    rgb = [value * float(color[0]), value * float(color[1]), value * float(color[2])]
    if temperature_on:
        kelvin = float(value_at(prim.GetAttribute("inputs:colorTemperature"), time, 6500.0))
        if not math.isfinite(kelvin):  # usd-core's blackbody crashes the process on NaN
            raise BadInputError(f"{prim.GetPath()}: inputs:colorTemperature is {kelvin}; it must be finite")
        rgb = [channel * float(factor) for channel, factor in zip(rgb, blackbody_rgb(kelvin))]
    if angle > 0 and not normalize:
        # Not normalized: intensity is the disc's radiance L, and E⊥ = L · π·sin²(angle/2),
        # the disc's projected solid angle.
        square = math.sin(math.radians(min(angle, 180.0)) / 2.0) ** 2
        rgb = [channel * math.pi * square for channel in rgb]
    return rgb


def _read_one(prim: Usd.Prim, time: Usd.TimeCode, profile, transforms: UsdGeom.XformCache) -> ReadLight:
    inputs = _inputs(prim, time)
    angle = float(inputs[0])
    rgb = _illuminance(prim, angle, time, inputs)
    z = transforms.GetLocalToWorldTransform(prim).TransformDir(Gf.Vec3d(0.0, 0.0, 1.0))
    length = z.GetLength()
    # Checked on the three floats themselves: numpy on a 3-vector costs more than the reading (usdlightcut diff).
    if not (all(math.isfinite(value) and value >= 0 for value in rgb) and math.isfinite(angle)
            and length > 0 and math.isfinite(length)):
        raise BadInputError(
            f"{prim.GetPath()}: E⊥ {rgb}, angle {angle} or its transform is not a finite, non-negative light"
        )
    rgb = np.array(rgb)
    if profile is not None:
        rgb, angle = profile.read(rgb, angle)
    return ReadLight(
        path=str(prim.GetPath()),
        light=DistantLight(np.array((z[0], z[1], z[2])) / length, rgb, angle, _WHOLE_MAP, 0.0),
        diffuse=float(inputs[6]),
        specular=float(inputs[7]),
    )


def read_distant_lights(stage: Usd.Stage, root: str | None = None, time: Usd.TimeCode | None = None,
                        profile=None) -> list[ReadLight]:
    """
    The DistantLights under ``root`` (default: the whole stage) that a
    renderer draws, in traversal order, read at ``time`` (default: the
    default time code).

    A light is drawn when it and its ancestors are active, loaded and not
    abstract, it is ``def`` (its ancestors may be ``over``) and it is not
    invisible. ``profile``: read as that renderer does (see the module
    docstring); None, the UsdLux specification.

    Raises
    ------
    BadInputError
        A light whose E⊥ or angle is not finite and non-negative, or whose
        transform has no direction.

    Examples
    --------
    >>> stage = Usd.Stage.CreateInMemory()
    >>> light = UsdLux.DistantLight.Define(stage, "/Rig/Sun")
    >>> _ = light.CreateIntensityAttr(2.0), light.CreateNormalizeAttr(True)
    >>> (sun,) = read_distant_lights(stage)
    >>> sun.name, sun.light.illuminance.tolist(), sun.light.direction.tolist()
    ('Sun', [2.0, 2.0, 2.0], [0.0, 0.0, 1.0])
    >>> _ = UsdGeom.Imageable(light.GetPrim()).MakeInvisible()
    >>> read_distant_lights(stage)
    []
    """
    time = Usd.TimeCode.Default() if time is None else time
    start = stage.GetPseudoRoot() if root is None else stage.GetPrimAtPath(root)
    if not start:
        return []
    read = []
    transforms = UsdGeom.XformCache(time)  # the rig scope's transform composed once, not once per light
    for prim in Usd.PrimRange(start, _DRAWN):
        if not prim.IsA(UsdLux.DistantLight) or not prim.HasDefiningSpecifier():
            continue
        if UsdGeom.Imageable(prim).ComputeVisibility(time) == UsdGeom.Tokens.invisible:
            continue
        read.append(_read_one(prim, time, profile, transforms))
    return read


def dome_share(stage: Usd.Stage, dome_path: str, time: Usd.TimeCode, profile=None) -> tuple[float, float]:
    """
    What of the DomeLight at ``dome_path`` still lights in ``stage``: its
    ``inputs:diffuse`` and ``inputs:specular`` factors, 0 and 0 when it is
    inactive or invisible; 1 and 1 while it is drawn for a ``profile`` whose
    renderer ignores those factors (``profile.dome_multipliers`` false).
    """
    prim = stage.GetPrimAtPath(dome_path)
    if not prim or not prim.IsActive() or UsdGeom.Imageable(prim).ComputeVisibility(time) == UsdGeom.Tokens.invisible:
        return 0.0, 0.0
    if profile is not None and not profile.dome_multipliers:
        return 1.0, 1.0
    light = UsdLux.LightAPI(prim)
    return float(value_at(light.GetDiffuseAttr(), time, 1.0)), float(value_at(light.GetSpecularAttr(), time, 1.0))

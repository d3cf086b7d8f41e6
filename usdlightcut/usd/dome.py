"""
The dome, as plain data
=======================

-   :func:`read_dome`: what the converter needs of one dome (found by
    :mod:`usdlightcut.usd.domes`), at one time, as a :class:`DomeSource`.
-   :func:`dome_inputs_hash`: every input a conversion reads besides the
    texture's bytes, hashed (what ``check`` compares).

The texture path is resolved by USD's asset resolution, relative to the layer
that authored ``inputs:texture:file`` (``Sdf.AssetPath.resolvedPath``).
The dome's rotation is its local-to-world transform with scale and shear
removed (the orthogonal polar factor). Values are read at the conversion's
time by USD's own value resolution (layer offsets, interpolation, clips).

This module knows USD and nothing of the median cut.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass

import numpy as np
from pxr import Sdf, Usd, UsdGeom, UsdLux

from usdlightcut.errors import BadInputError
from usdlightcut.markers import LAYER_KEY
from usdlightcut.usd.domes import pick_dome
from usdlightcut.usd.transforms import linear_part, orthogonal_factor, pole_axis_rotation

__all__ = [
    "DomeSource",
    "read_dome",
    "default_time",
    "dome_inputs_hash",
    "blackbody_rgb",
    "value_at",
    "SUPPORTED_FORMATS",
]


#: ``inputs:texture:format`` values the converter handles today.
SUPPORTED_FORMATS = ("automatic", "latlong", "angular", "mirroredBall", "cubeMapVerticalCross")


def blackbody_rgb(temperature: float) -> np.ndarray:
    """UsdLux's RGB of a blackbody at ``temperature`` kelvin (normalised as UsdLux does)."""
    return np.asarray(UsdLux.BlackbodyTemperatureAsRgb(float(temperature)), np.float64)


@dataclass(frozen=True)
class DomeSource:
    """
    A dome light as the converter sees it.

    Attributes
    ----------
    path
        Prim path, e.g. ``/World/Sky``.
    type_name
        ``"DomeLight"`` or ``"DomeLight_1"``.
    texture_asset
        ``inputs:texture:file`` as authored ("" when the dome has none).
    texture_path
        The resolved path ("" when the dome has none).
    texture_format
        ``inputs:texture:format``.
    rotation
        3×3 rotation taking dome-frame directions to world directions.
    parent_to_world
        3×3 linear part of the parent's local-to-world transform (column
        vectors); the rig is authored under the same parent.
    up_axis
        The stage's up axis, ``"Y"`` or ``"Z"``.
    intensity, exposure, color
        The dome's emission inputs.
    color_temperature
        Kelvin when ``enableColorTemperature`` is on, else None.
    blackbody
        UsdLux's RGB of that blackbody (luminance 1), or None.
    diffuse, specular
        The dome's multipliers, carried to every light.
    carried
        Properties every light gets as they are on the dome: the ShadowAPI
        inputs and the light-link and shadow-link collections, as
        ``(name, type name or "relationship", value or targets)``, by name.
    applied_schemas
        API schemas the lights get with them (``ShadowAPI``).
    texture_color_space
        ``colorSpace`` authored on ``inputs:texture:file``, or None.
    time
        The time the dome was read at (None: the earliest).
    emission_animation
        The animated emission inputs themselves: ``((name, ((time,
        value), …)), …)``; the lights get the same samples, so that USD
        interpolates them exactly as it does the dome's.
    """

    path: str
    type_name: str
    texture_asset: str
    texture_path: str
    texture_format: str
    rotation: np.ndarray
    parent_to_world: np.ndarray
    up_axis: str
    intensity: float
    exposure: float
    color: tuple[float, float, float]
    color_temperature: float | None = None
    blackbody: tuple[float, float, float] | None = None
    diffuse: float = 1.0
    specular: float = 1.0
    carried: tuple = ()
    applied_schemas: tuple[str, ...] = ()
    texture_color_space: str | None = None
    time: float | None = None
    emission_animation: tuple = ()

    @property
    def animated_times(self) -> list[float]:
        """Every time at which an emission input has a sample."""
        return sorted({t for _, samples in self.emission_animation for t, _ in samples})

    @property
    def radiance_scale(self) -> np.ndarray:
        """
        RGB factor from texture values to radiance: intensity · 2^exposure ·
        colour (· the blackbody colour, luminance 1, when enabled).
        """
        scale = self.intensity * 2.0**self.exposure * np.asarray(self.color, np.float64)
        if self.blackbody is not None:
            scale = scale * np.asarray(self.blackbody, np.float64)
        return scale


def _authored_asset(attribute: Usd.Attribute, time: Usd.TimeCode, asked: bool, where: str) -> tuple[str, str]:
    """
    ``inputs:texture:file`` as USD resolves it at ``time`` (time samples beat
    a default). An asset that changes over time is refused unless the time
    was asked for: one rig lights one texture.
    """
    assets = sorted({value.path for t in attribute.GetTimeSamples()
                     if (value := attribute.Get(t)) is not None and value.path})
    if len(assets) > 1 and not asked:
        shown = ", ".join(f"@{asset}@" for asset in assets[:3]) + (f" and {len(assets) - 3} more" if len(assets) > 3
                                                                   else "")
        raise BadInputError(
            f"{where}: inputs:texture:file is animated ({len(assets)} textures: {shown}); a rig lights one "
            "texture: convert each frame's with --time T"
        )
    value = attribute.Get(time)
    if value is None or not value.path:
        return "", ""
    return value.path, value.resolvedPath


def default_time(stage: Usd.Stage) -> Usd.TimeCode:
    """
    The time a dome is read at when none is given: the stage's start time
    code if it authors a time range, else the earliest time — never the
    bare default time code, at which time-sampled inputs without a default
    value read as their fallbacks (an animated dome would lose its
    intensity and rotation).
    """
    if stage.HasAuthoredTimeCodeRange():
        return Usd.TimeCode(stage.GetStartTimeCode())
    return Usd.TimeCode.EarliestTime()


#: Emission inputs whose time samples become time samples on the lights.
EMISSION_INPUTS = ("inputs:intensity", "inputs:exposure", "inputs:color",
                   "inputs:enableColorTemperature", "inputs:colorTemperature")


def _emission_animation(prim: Usd.Prim) -> tuple:
    """``((input name, ((time, value), …)), …)`` for each time-sampled emission input."""
    animated = []
    for name in EMISSION_INPUTS:
        attribute = prim.GetAttribute(name)
        if attribute and attribute.GetNumTimeSamples():
            samples = tuple((float(t), attribute.Get(t)) for t in attribute.GetTimeSamples())
            animated.append((name, samples))
    return tuple(animated)


def read_dome(stage: Usd.Stage, dome_path: str | None = None, time: float | None = None) -> DomeSource:
    """
    Find the dome (``dome_path`` or the only one) and read its inputs at
    ``time`` (default: :func:`default_time`).

    Raises
    ------
    BadInputError
        No dome, several domes and no ``dome_path``, an unresolvable
        texture, or a texture layout the converter does not handle.
    """
    prim = pick_dome(stage, dome_path)
    path = str(prim.GetPath())
    dome = UsdLux.DomeLight_1(prim) if prim.IsA(UsdLux.DomeLight_1) else UsdLux.DomeLight(prim)
    asked = time is not None
    time = default_time(stage) if time is None else Usd.TimeCode(float(time))

    texture_format = dome.GetTextureFormatAttr().Get(time) or "automatic"
    if texture_format not in SUPPORTED_FORMATS:
        raise BadInputError(
            f"{path}: inputs:texture:format {texture_format!r} is not supported yet "
            f"(supported: {', '.join(SUPPORTED_FORMATS)})"
        )
    asset, resolved = _authored_asset(dome.GetTextureFileAttr(), time, asked, path)
    if asset and not resolved:
        raise BadInputError(f"{path}: texture file @{asset}@ not found")

    cache = UsdGeom.XformCache(time)
    world = linear_part(cache.GetLocalToWorldTransform(prim))
    # The rotation is scale-free: take it from the matrix scaled exactly into range.
    rotation = orthogonal_factor(world, path)
    if prim.IsA(UsdLux.DomeLight_1):
        rotation = rotation @ pole_axis_rotation(stage, dome)
    parent = prim.GetParent()
    parent_to_world = (
        linear_part(cache.GetLocalToWorldTransform(parent)) if parent.GetPath() != Sdf.Path.absoluteRootPath else np.eye(3)
    )
    orthogonal_factor(parent_to_world, f"{path}'s parent {parent.GetPath()}")

    if UsdGeom.Imageable(prim).ComputeVisibility(time) == UsdGeom.Tokens.invisible:
        raise BadInputError(f"{path} is invisible: it lights nothing, so there is nothing to convert")
    emission = _read_emission(UsdLux.LightAPI(prim), _without_rigs(stage), time)
    _check_emission(path, emission)  # before any C++ call sees them: a NaN crashes the blackbody
    temperature = emission["colorTemperature"]
    carried, schemas = _carried_properties(prim, time)
    return DomeSource(
        path=path,
        type_name=str(prim.GetTypeName()),
        texture_asset=asset,
        texture_path=resolved,
        texture_format=texture_format,
        rotation=rotation,
        parent_to_world=parent_to_world,
        up_axis=str(UsdGeom.GetStageUpAxis(stage)),
        intensity=float(emission["intensity"]),
        exposure=float(emission["exposure"]),
        color=tuple(float(c) for c in emission["color"]),
        color_temperature=temperature,
        blackbody=None if temperature is None else tuple(blackbody_rgb(temperature).tolist()),
        diffuse=emission["diffuse"],
        specular=emission["specular"],
        carried=carried,
        applied_schemas=schemas,
        texture_color_space=(str(dome.GetTextureFileAttr().GetColorSpace()) or None)
        if dome.GetTextureFileAttr().HasColorSpace() else None,
        time=None if time.IsEarliestTime() else float(time.GetValue()),
        emission_animation=_emission_animation(prim),
    )


def value_at(attribute: Usd.Attribute, time: Usd.TimeCode, fallback):
    """The attribute's value at ``time``; ``fallback`` where it has none (blocked, or unauthored without a schema fallback)."""
    found = attribute.Get(time)
    return fallback if found is None else found


def _read_emission(light: UsdLux.LightAPI, bare: Usd.Stage, time: Usd.TimeCode) -> dict:
    """The dome's emission inputs at ``time``: intensity, exposure, colour, temperature (None when off), multipliers."""

    def value(attribute, fallback):
        return value_at(attribute, time, fallback)

    temperature = None
    if value(light.GetEnableColorTemperatureAttr(), False):
        temperature = float(value(light.GetColorTemperatureAttr(), 6500.0))
    return {"intensity": value(light.GetIntensityAttr(), 1.0), "exposure": value(light.GetExposureAttr(), 0.0),
            "color": tuple(value(light.GetColorAttr(), (1.0, 1.0, 1.0))), "colorTemperature": temperature,
            "diffuse": _beneath_rigs(bare, light.GetDiffuseAttr(), time, 1.0),
            "specular": _beneath_rigs(bare, light.GetSpecularAttr(), time, 1.0)}


def _check_emission(path: str, emission: dict) -> None:
    """Refuse a NaN or infinite emission input (the dome's intensity, exposure, colour, temperature, multipliers)."""
    for name, found in emission.items():
        values = [] if found is None else np.ravel(np.asarray(found, np.float64))
        if not np.all(np.isfinite(values)):
            raise BadInputError(f"{path}: inputs:{name} is {found!r}; a dome's emission inputs must be finite")


def _without_rigs(stage: Usd.Stage) -> Usd.Stage:
    """
    ``stage`` as composed without the usdlightcut rig layers among its
    layers (muted in a stage of its own), or ``stage`` itself when it has
    none: a stage with its rig composed in has the dome's diffuse and
    specular switched off by the rig, and the rig must be judged against the
    dome's own.
    """
    root = stage.GetRootLayer()
    rigs = [layer.identifier for layer in stage.GetUsedLayers()
            if layer is not root and LAYER_KEY in dict(layer.customLayerData)]
    if not rigs:
        return stage
    bare = Usd.Stage.Open(root, stage.GetPathResolverContext())
    bare.MuteAndUnmuteLayers(rigs, [])
    return bare


def _beneath_rigs(bare: Usd.Stage, attribute: Usd.Attribute, time: Usd.TimeCode, fallback: float) -> float:
    """The attribute's value on ``bare`` (:func:`_without_rigs`), as USD resolves it at ``time``."""
    prim = bare.GetPrimAtPath(attribute.GetPrim().GetPath())
    value = prim.GetAttribute(attribute.GetName()).Get(time) if prim else None
    # A blocked or unauthored value reads as the fallback.
    return fallback if value is None else float(value)


#: Property-name prefixes of a dome that every light of its rig inherits.
CARRIED_PREFIXES = ("inputs:shadow:", "collection:lightLink:", "collection:shadowLink:")


def _carried_properties(prim: Usd.Prim, time) -> tuple[tuple, tuple[str, ...]]:
    """The dome's authored shadow inputs and link collections, composed, by name."""
    carried = []
    for prop in sorted(prim.GetAuthoredProperties(), key=lambda p: p.GetName()):
        name = prop.GetName()
        if not name.startswith(CARRIED_PREFIXES):
            continue
        if isinstance(prop, Usd.Relationship):
            carried.append((name, "relationship", tuple(str(t) for t in prop.GetTargets())))
        else:
            found = prop.Get(time)
            if found is not None:
                carried.append((name, str(prop.GetTypeName()), found))
    schemas = ("ShadowAPI",) if prim.HasAPI(UsdLux.ShadowAPI) else ()
    return tuple(carried), schemas


def dome_inputs_hash(dome: DomeSource) -> str:
    """
    SHA-256 of every dome input a conversion reads besides the texture's
    bytes: type, layout, emission, the dome's rotation relative to its
    parent (the rig inherits the parent's, so an asset referenced under a
    new transform keeps its rig), the parent's distortion if it is not a
    rotation and uniform scale, and the up axis. Floats are rounded (12
    significant digits) so that recomposing the same stage always gives
    the same hash.
    """
    def numbers(values) -> list[str]:
        # + 0.0 turns -0.0 into 0.0, so that the text (and the hash) is the same.
        return [f"{float(v):.12g}" for v in np.asarray(values, np.float64).ravel() + 0.0]

    parent = np.asarray(dome.parent_to_world, np.float64)
    singular = np.linalg.svd(parent, compute_uv=False)
    similarity = singular[0] - singular[-1] <= 1e-9 * singular[0]
    relative = orthogonal_factor(parent, "the dome's parent").T @ dome.rotation
    record = {
        "type": dome.type_name,
        "format": dome.texture_format,
        "texture": dome.texture_asset,
        "emission": numbers([dome.intensity, dome.exposure, *dome.color]),
        "temperature": None if dome.color_temperature is None else numbers([dome.color_temperature]),
        "multipliers": numbers([dome.diffuse, dome.specular]),
        "carried": [[name, kind, repr(value)] for name, kind, value in dome.carried],
        "schemas": list(dome.applied_schemas),
        "colorSpace": dome.texture_color_space,
        "time": dome.time,
        "animation": [[name, [[t, repr(value)] for t, value in samples]] for name, samples in dome.emission_animation],
        "rotation": numbers(np.round(relative, 12)),
        "parent": "similarity" if similarity else numbers(parent / singular[0]),
        "upAxis": dome.up_axis,
    }
    return hashlib.sha256(json.dumps(record, sort_keys=True).encode()).hexdigest()

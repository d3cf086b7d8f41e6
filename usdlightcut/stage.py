"""
Stage reading
=============

-   :func:`open_stage`: open any stage USD can open, errors as one line.
-   :func:`find_domes`: the DomeLight and DomeLight_1 prims of a stage.
-   :func:`read_dome`: what the converter needs of one dome, as plain data.
-   :func:`read_texture_bytes`: the texture's bytes where it is not a plain
    file (inside a usdz package, or behind a custom asset resolver).

This module knows USD and nothing of the median cut.

The texture path is resolved by USD's asset resolution, relative to the layer
that authored ``inputs:texture:file`` (``Sdf.AssetPath.resolvedPath``).
The dome's rotation is its local-to-world transform with scale and shear
removed (the orthogonal polar factor).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import sys
from dataclasses import dataclass

import numpy as np
from pxr import Ar, Sdf, Tf, Usd, UsdGeom, UsdLux

from usdlightcut.diagnostics import captured_stderr
from usdlightcut.errors import BadInputError, require_file

__all__ = [
    "DomeSource",
    "open_stage",
    "find_domes",
    "read_dome",
    "read_texture_bytes",
    "dome_inputs_hash",
    "local_opinions",
    "local_active_opinion",
    "tf_error_summary",
    "blackbody_rgb",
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
        if self.color_temperature is not None:
            scale = scale * blackbody_rgb(self.color_temperature)
        return scale


def tf_error_summary(error: BaseException) -> str:
    """The most specific message of a ``Tf.ErrorException``, as one line."""
    messages = re.findall(r" : '(.*?)'\s*(?=\n|$)", str(error), flags=re.S)
    text = messages[0] if messages else str(error)
    return " ".join(text.split())


def _usd_warnings(lines: list[str]) -> list[str]:
    """USD's ``Warning: in F at line L of FILE -- message`` lines, as messages."""
    messages = []
    for line in lines:
        if line.startswith("Warning:"):
            text = line.split(" -- ", 1)[-1]
            # Drop the "(recomposing stage on stage @…@ <0x…>)" tail.
            text = re.sub(r"\s*\(recomposing stage.*$", "", text)
            messages.append(" ".join(text.split()))
    return messages


def open_stage(path: str, warnings: list[str] | None = None) -> Usd.Stage:
    """
    Open a stage (usda, usdc, usdz; sublayers and references composed).

    Parameters
    ----------
    path
        The stage's file.
    warnings
        If given, USD's composition warnings (a missing sublayer or
        reference …) are appended to it instead of going to stderr.

    Raises
    ------
    BadInputError
        The file is missing, a directory, or USD cannot open it.
    """
    require_file(path, "stage")
    printed: list[str] = []
    try:
        with captured_stderr(printed):
            stage = Usd.Stage.Open(path)
    except Tf.ErrorException as error:
        raise BadInputError(
            f"cannot open stage {path!r}: {tf_error_summary(error)}"
        ) from None
    finally:
        if warnings is not None:
            warnings.extend(_usd_warnings(printed))
        else:
            sys.stderr.write("".join(line + "\n" for line in printed))
    if stage is None:
        raise BadInputError(f"cannot open stage {path!r}")
    return stage


def _is_dome(prim: Usd.Prim) -> bool:
    return prim.IsA(UsdLux.DomeLight) or prim.IsA(UsdLux.DomeLight_1)


def find_domes(stage: Usd.Stage) -> list[str]:
    """Paths of the active dome lights of ``stage``, in traversal order."""
    return [str(prim.GetPath()) for prim in stage.Traverse() if _is_dome(prim)]


def _pick_dome(stage: Usd.Stage, dome_path: str | None) -> Usd.Prim:
    domes = find_domes(stage)
    listing = ", ".join(domes) if domes else "none"
    if dome_path is not None:
        prim = stage.GetPrimAtPath(dome_path) if Sdf.Path.IsValidPathString(dome_path) else None
        if not prim or not _is_dome(prim) or not prim.IsActive():
            raise BadInputError(
                f"--dome {dome_path} is not a DomeLight on this stage (domes: {listing})"
            )
        return prim
    if not domes:
        raise BadInputError("the stage has no DomeLight or DomeLight_1 prim")
    if len(domes) > 1:
        raise BadInputError(
            f"the stage has {len(domes)} domes, pick one with --dome: {listing}"
        )
    return stage.GetPrimAtPath(domes[0])


def _linear_part(matrix) -> np.ndarray:
    """3×3 linear part of a Gf.Matrix4d, for column vectors (Gf is row-vector)."""
    return np.array([[matrix[i][j] for j in range(3)] for i in range(3)]).T


def _orthogonal_factor(linear: np.ndarray, what: str) -> np.ndarray:
    u, singular, vt = np.linalg.svd(linear)
    if singular[-1] <= 1e-12 * max(singular[0], 1e-300):
        raise BadInputError(f"{what} has a degenerate (zero-scale) transform")
    return u @ vt


def _authored_asset(attribute: Usd.Attribute) -> tuple[str, str]:
    value = attribute.Get()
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
    prim = _pick_dome(stage, dome_path)
    path = str(prim.GetPath())
    light = UsdLux.LightAPI(prim)
    dome = UsdLux.DomeLight_1(prim) if prim.IsA(UsdLux.DomeLight_1) else UsdLux.DomeLight(prim)
    time = default_time(stage) if time is None else Usd.TimeCode(float(time))

    texture_format = dome.GetTextureFormatAttr().Get(time) or "automatic"
    if texture_format not in SUPPORTED_FORMATS:
        raise BadInputError(
            f"{path}: inputs:texture:format {texture_format!r} is not supported yet "
            f"(supported: {', '.join(SUPPORTED_FORMATS)})"
        )
    asset, resolved = _authored_asset(dome.GetTextureFileAttr())
    if asset and not resolved:
        raise BadInputError(f"{path}: texture file @{asset}@ not found")

    cache = UsdGeom.XformCache(time)
    world = _linear_part(cache.GetLocalToWorldTransform(prim))
    rotation = _orthogonal_factor(world, path)
    if prim.IsA(UsdLux.DomeLight_1):
        rotation = rotation @ _pole_axis_rotation(stage, dome)
    parent = prim.GetParent()
    parent_to_world = (
        _linear_part(cache.GetLocalToWorldTransform(parent)) if parent.GetPath() != Sdf.Path.absoluteRootPath else np.eye(3)
    )
    _orthogonal_factor(parent_to_world, str(parent.GetPath()))

    def value(attribute, fallback):
        # A blocked or unauthored input without a schema fallback.
        found = attribute.Get(time)
        return fallback if found is None else found

    if UsdGeom.Imageable(prim).ComputeVisibility(time) == UsdGeom.Tokens.invisible:
        raise BadInputError(f"{path} is invisible: it lights nothing, so there is nothing to convert")
    color = value(light.GetColorAttr(), (1.0, 1.0, 1.0))
    temperature = None
    if value(light.GetEnableColorTemperatureAttr(), False):
        temperature = float(value(light.GetColorTemperatureAttr(), 6500.0))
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
        intensity=float(value(light.GetIntensityAttr(), 1.0)),
        exposure=float(value(light.GetExposureAttr(), 0.0)),
        color=tuple(float(c) for c in color),
        color_temperature=temperature,
        diffuse=_beneath_rigs(light.GetDiffuseAttr(), time, 1.0),
        specular=_beneath_rigs(light.GetSpecularAttr(), time, 1.0),
        carried=carried,
        applied_schemas=schemas,
        texture_color_space=(str(dome.GetTextureFileAttr().GetColorSpace()) or None)
        if dome.GetTextureFileAttr().HasColorSpace() else None,
        time=None if time.IsEarliestTime() else float(time.GetValue()),
        emission_animation=_emission_animation(prim),
    )


def _beneath_rigs(attribute: Usd.Attribute, time, fallback: float) -> float:
    """
    The attribute's value without the opinions of usdlightcut rig layers: a
    stage with its rig composed in has the dome's diffuse and specular
    switched off by the rig itself, and the rig must be judged against the
    dome's own.
    """
    for spec in attribute.GetPropertyStack(time):
        if "usdlightcut" in dict(spec.layer.customLayerData):
            continue
        layer, path = spec.layer, spec.path
        if layer.GetNumTimeSamplesForPath(path) and not time.IsDefault():
            # Time samples beat a default in the same layer: interpolate them.
            t = float(time.GetValue()) if not time.IsEarliestTime() else min(layer.ListTimeSamplesForPath(path))
            found, lower, upper = layer.GetBracketingTimeSamplesForPath(path, t)
            a, b = layer.QueryTimeSample(path, lower), layer.QueryTimeSample(path, upper)
            if isinstance(a, Sdf.ValueBlock) or isinstance(b, Sdf.ValueBlock):
                return fallback
            weight = 0.0 if upper == lower else (t - lower) / (upper - lower)
            return float(a) + (float(b) - float(a)) * weight
        if spec.HasDefaultValue():
            value = spec.default
            # A blocked value reads as the fallback.
            return fallback if value is None or isinstance(value, Sdf.ValueBlock) else float(value)
    return fallback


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


def _pole_axis_rotation(stage: Usd.Stage, dome: UsdLux.DomeLight_1) -> np.ndarray:
    """
    DomeLight_1's pole axis: "Z" (or "scene" on a Z-up stage) turns the
    texture's top from +Y to +Z by +90° about X before the dome's transform.
    """
    pole = dome.GetPoleAxisAttr().Get() or "scene"
    z_up = pole == "Z" or (pole == "scene" and UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z)
    if not z_up:
        return np.eye(3)
    return np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def local_opinions(stage: Usd.Stage, path: str, names) -> list[str]:
    """
    The attributes among ``names`` of the prim at ``path`` that have a value
    authored in the stage's own layer stack (these beat any variant).
    """
    prim = stage.GetPrimAtPath(path)
    layers = {layer.identifier for layer in stage.GetLayerStack(includeSessionLayers=True)}
    found = []
    for name in names:
        attribute = prim.GetAttribute(name)
        if not attribute:
            continue
        for spec in attribute.GetPropertyStack(Usd.TimeCode.Default()):
            if spec.layer.identifier in layers and (
                spec.HasDefaultValue() or spec.layer.GetNumTimeSamplesForPath(spec.path)
            ):
                found.append(f"{name} (in {os.path.basename(spec.layer.realPath) or spec.layer.identifier})")
                break
    return found


def local_active_opinion(stage: Usd.Stage, path: str) -> list[str]:
    """``["active (in LAYER)"]`` if the stage's own layers author the prim's ``active``."""
    for layer in stage.GetLayerStack(includeSessionLayers=True):
        spec = layer.GetPrimAtPath(path)
        if spec is not None and spec.HasInfo("active"):
            return [f"active (in {os.path.basename(layer.realPath) or layer.identifier})"]
    return []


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
    relative = _orthogonal_factor(parent, "the dome's parent").T @ dome.rotation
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


def read_texture_bytes(resolved_path: str) -> bytes:
    """
    Bytes of a resolved asset that is not a plain file (e.g.
    ``scene.usdz[sky.exr]``), read through the asset resolver.
    """
    asset = Ar.GetResolver().OpenAsset(Ar.ResolvedPath(resolved_path))
    if asset is None:
        raise BadInputError(f"cannot open texture asset {resolved_path!r}")
    return bytes(memoryview(asset.GetBuffer()))

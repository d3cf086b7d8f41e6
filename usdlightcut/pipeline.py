"""
The pipeline: is a rig up to date, and publishing it only when it is not
=========================================================================

-   :func:`check_rig`: compare a rig layer's provenance with the dome it
    stands for now (``usdlightcut check``, exit 0 fresh / 3 stale / 2 bad
    input).
-   :func:`publish`: the publishing hook's call: regenerate the rig only when
    it is stale or missing; otherwise touch nothing, byte for byte. Two
    publishers at once are serialised by a lock on the rig's folder and the
    second one re-checks before converting.
-   :func:`register_validator`: the same check as the ``pxr.UsdValidation``
    stage validator ``usdlightcut:RigUpToDate``.

What "up to date" means: the texture's bytes (SHA-256), every other dome
input the conversion reads (type, layout, intensity, exposure, colour,
rotation, parent transform, up axis — one hash), the parameters asked for
(N, method, angle rule, dome mode, renderer profile; a parameter not asked
for keeps the rig's), and the tool version: a rig made by another *major.minor* version
is stale, a patch release is not (patch releases do not change output).
"""

from __future__ import annotations

import contextlib
import os
from dataclasses import dataclass, field

from usdlightcut.errors import BadInputError
from usdlightcut.version import __version__

__all__ = [
    "CheckResult",
    "PublishResult",
    "check_rig",
    "evaluate_rig",
    "publish",
    "register_validator",
    "EXIT_STALE",
    "VALIDATOR_NAME",
]

#: ``usdlightcut check``: the rig must be regenerated.
EXIT_STALE = 3

VALIDATOR_NAME = "usdlightcut:RigUpToDate"


@dataclass
class CheckResult:
    """Whether ``rig_path`` is up to date with the dome of ``stage_path``."""

    stage_path: str
    rig_path: str
    dome_path: str
    reasons: list[str] = field(default_factory=list)

    @property
    def up_to_date(self) -> bool:
        return not self.reasons


@dataclass
class PublishResult:
    """
    What :func:`publish` did: ``action`` is ``"unchanged"`` (nothing
    written), ``"created"`` (there was no rig) or ``"regenerated"``.
    """

    action: str
    rig_path: str
    reasons: list[str]
    conversion: object | None = None

    @property
    def wrote(self) -> bool:
        return self.action != "unchanged"


def _version_key(version: str) -> tuple[str, ...]:
    return tuple(version.split(".")[:2])


def _requested(n, method, angle, dome_mode, variants, bad_texels, tolerance=None, profile=None) -> dict:
    """The parameters a caller asked for, as a rig records them (None: not asked)."""
    from usdlightcut.budget import normalised_tolerance
    from usdlightcut.convert import ANGLE_RULE, angle_rule

    requested = {}
    if n == "auto" or (n is None and tolerance is not None):
        requested["nRule"] = "auto"  # at the rig's own tolerance unless one is given
        if tolerance is not None:
            requested["tolerance"] = normalised_tolerance(tolerance)
    elif n is not None:
        requested["n"] = int(n)
    if method is not None:
        requested["method"] = method
    if angle is not None:
        requested["angleRule"] = angle_rule(None if angle == ANGLE_RULE else angle)
    if dome_mode is not None:
        requested["domeMode"] = dome_mode
    if variants is not None:
        requested["variants"] = ",".join(str(int(v)) for v in dict.fromkeys(variants))
    if bad_texels is not None:
        requested["badTexels"] = bad_texels
    if profile is not None:
        requested["profile"] = profile
    return requested


def read_provenance(rig_path: str) -> dict | None:
    """The ``customLayerData["usdlightcut"]`` of a rig layer, or None if it is not ours."""
    from pxr import Sdf, Tf

    try:
        layer = Sdf.Layer.OpenAsAnonymous(rig_path)
    except Tf.ErrorException:
        return None
    if layer is None:
        return None
    data = dict(layer.customLayerData).get("usdlightcut")
    return dict(data) if data is not None else None


#: Recorded values of rigs from before a parameter was recorded.
_DEFAULTS = {"variants": "", "badTexels": "zero", "domeMode": "replace", "angleRule": "spread",
             "nRule": "fixed", "domeModeRule": "asked", "profile": "usd"}


def _differences(recorded: dict, current: dict) -> list[str]:
    reasons = []
    if recorded.get("sourceDome") != current["sourceDome"]:
        reasons.append(f"the rig is for {recorded.get('sourceDome')}, not {current['sourceDome']}")
    if recorded.get("textureAsset") != current["textureAsset"]:
        reasons.append(f"texture path changed: {recorded.get('textureAsset')!r} -> {current['textureAsset']!r}")
    elif recorded.get("textureHash") != current["textureHash"]:
        reasons.append(
            f"texture content changed (sha256 {str(recorded.get('textureHash'))[:12]} -> {current['textureHash'][:12]})"
        )
    if recorded.get("domeHash") != current["domeHash"]:
        reasons.append("dome inputs changed (type, layout, intensity, exposure, color or transform)")
    for key, value in current.get("requested", {}).items():
        had = recorded.get(key, _DEFAULTS.get(key))
        if had != value:
            reasons.append(f"{key} changed: {had!r} -> {value!r}")
    version = str(recorded.get("version", ""))
    if _version_key(version) != _version_key(__version__):
        reasons.append(f"made by usdlightcut {version or '?'}, now {__version__}")
    return reasons


def _budget_changes(stage, source, recorded: dict, requested: dict) -> list[str]:
    """
    Why a rig whose N or dome mode came from the scene (``-n auto``, no
    ``--dome-mode``) no longer fits it: the plan it was budgeted for changed
    (a glossy material added, an occluder; a camera alone changes nothing:
    the dome keeps the background in every mode but ``deactivate``).
    """
    from pxr import Tf

    from usdlightcut.budget import plan_effects
    from usdlightcut.scene import analyse_scene

    if "budget" not in recorded:
        return []
    auto_n = recorded.get("nRule") == "auto" and "n" not in requested
    auto_mode = recorded.get("domeModeRule") == "auto" and "domeMode" not in requested
    if not (auto_n or auto_mode):
        return []
    try:
        scene = analyse_scene(stage, source.path)
    except (Tf.ErrorException, ValueError, TypeError):
        scene = None
    # The scene's plan under the rig's own mode where it was asked (or is
    # asked now: a new mode is a reason of its own).
    mode = None if auto_mode else recorded.get("domeMode")
    from usdlightcut.profiles import PROFILES

    renderer = PROFILES.get(str(requested.get("profile", recorded.get("profile", "usd"))), PROFILES["usd"])
    now = plan_effects(scene, mode, multipliers=renderer.dome_multipliers).signature()
    had = str(recorded["budget"])
    if auto_n and now != had or auto_mode and now.split(":")[0] != had.split(":")[0]:
        return [f"the scene's effects changed: {had!r} -> {now!r}"]
    return []


def _provenance_now(source) -> dict:
    """What a rig made from ``source`` today would record."""
    from usdlightcut.convert import texture_hash
    from usdlightcut.stage import dome_inputs_hash

    return {
        "sourceDome": source.path,
        "textureAsset": source.texture_asset,
        "textureHash": texture_hash(source),
        "domeHash": dome_inputs_hash(source),
    }


def check_rig(
    stage_path: str,
    rig_path: str | None = None,
    *,
    dome: str | None = None,
    n: int | None = None,
    method: str | None = None,
    angle: float | str | None = None,
    keep_dome: bool | None = None,
    dome_mode: str | None = None,
    variants: list[int] | None = None,
    bad_texels: str | None = None,
    tolerance: float | None = None,
    profile: str | None = None,
) -> CheckResult:
    """
    Is the rig at ``rig_path`` (default ``<stage>.lightcut.usda``) up to date
    with the dome of ``stage_path``? Parameters given are compared with the
    rig's (``angle="spread"`` asks for the spread rule; ``n="auto"`` an
    automatic N at ``tolerance``); parameters left None are not. A rig whose
    N or dome mode came from the scene is also stale when the scene's
    effects changed. Without ``dome``, the stage's only dome, or the rig's
    own.

    Raises
    ------
    BadInputError
        The stage cannot be read, has no dome (or several and none is the
        rig's), or ``rig_path`` is not a rig.
    """
    from usdlightcut.convert import default_output_path
    from usdlightcut.stage import find_domes, open_stage, read_dome

    rig_path = rig_path or default_output_path(stage_path)
    recorded = None
    if os.path.exists(rig_path):
        recorded = read_provenance(rig_path)
        if recorded is None:
            raise BadInputError(f"{rig_path!r} is not a usdlightcut rig layer")
    stage = open_stage(stage_path, [])
    if dome is None and recorded and recorded.get("sourceDome") in find_domes(stage):
        dome = recorded["sourceDome"]
    source = read_dome(stage, dome)
    current = _provenance_now(source)
    if keep_dome is not None and dome_mode is None:
        dome_mode = "add" if keep_dome else "replace"
    current["requested"] = _requested(n, method, angle, dome_mode, variants, bad_texels, tolerance, profile)
    result = CheckResult(stage_path=stage_path, rig_path=rig_path, dome_path=source.path)
    if recorded is None:
        result.reasons.append(f"no rig at {rig_path}")
    else:
        result.reasons.extend(_differences(recorded, current))
        result.reasons.extend(_budget_changes(stage, source, recorded, current["requested"]))
    return result


@contextlib.contextmanager
def _publish_lock(rig_path: str):
    """
    An exclusive lock for regenerating ``rig_path``: a lock file beside it
    (``.<name>.lock``, made only when a conversion is needed, and left
    there: removing it would let a third publisher lock a new file while
    the second still holds the old one). ``flock`` on POSIX, ``msvcrt`` on
    Windows.
    """
    folder, name = os.path.split(os.path.abspath(rig_path))
    if not os.path.isdir(folder):
        raise BadInputError(f"output directory {folder!r} does not exist")
    try:
        stream = open(os.path.join(folder, f".{name}.lock"), "a+b")
    except OSError as error:
        raise BadInputError(f"cannot write to {folder!r}: {error.strerror}") from None
    with stream:
        try:
            import fcntl
        except ImportError:  # pragma: no cover - Windows
            import msvcrt

            while True:
                try:
                    msvcrt.locking(stream.fileno(), msvcrt.LK_LOCK, 1)
                    break
                except OSError:  # LK_LOCK gives up after ~10 s; keep waiting
                    continue
            try:
                yield
            finally:
                stream.seek(0)
                msvcrt.locking(stream.fileno(), msvcrt.LK_UNLCK, 1)
            return
        fcntl.flock(stream.fileno(), fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(stream.fileno(), fcntl.LOCK_UN)


#: Outputs of :func:`usdlightcut.convert` besides the rig layer.
_EXTRA_OUTPUTS = ("maxscript", "json_path", "preview")


def publish(
    stage_path: str,
    rig_path: str | None = None,
    *,
    dome: str | None = None,
    n: int | None = None,
    method: str | None = None,
    angle: float | str | None = None,
    keep_dome: bool | None = None,
    dome_mode: str | None = None,
    variants: list[int] | None = None,
    bad_texels: str | None = None,
    tolerance: float | None = None,
    profile: str | None = None,
    **options,
) -> PublishResult:
    """
    Make sure the rig of ``stage_path`` is up to date: convert only when
    :func:`check_rig` finds it stale or missing, or an extra output asked
    for (``maxscript``, ``json_path``, ``preview``) does not exist yet;
    otherwise write nothing.

    Parameters not given keep the existing rig's (or the defaults for a new
    rig): N (an automatic N stays automatic, at its tolerance), method,
    angle rule (``angle="spread"`` returns to it), dome mode (one chosen
    from the scene is chosen again), renderer profile, LOD variants,
    bad-texel rule. ``options`` go to
    :func:`usdlightcut.convert`. Safe with several publishers at once: the
    conversion runs under a lock, after checking again.
    """
    from usdlightcut.convert import ANGLE_RULE, convert, default_output_path
    from usdlightcut.methods import DEFAULT_METHOD

    if "output" in options:
        raise TypeError("publish() takes the rig's path as rig_path, not output")
    rig_path = rig_path or default_output_path(stage_path)
    if keep_dome is not None and dome_mode is None:
        dome_mode = "add" if keep_dome else "replace"
    arguments = dict(dome=dome, n=n, method=method, angle=angle, dome_mode=dome_mode,
                     variants=variants, bad_texels=bad_texels, tolerance=tolerance, profile=profile)
    missing = [options[key] for key in _EXTRA_OUTPUTS if options.get(key) and not os.path.exists(options[key])]

    def needed():
        result = check_rig(stage_path, rig_path, **arguments)
        reasons = result.reasons + [f"{path} does not exist" for path in missing if not os.path.exists(path)]
        return result, reasons

    first, reasons = needed()
    if not reasons:
        return PublishResult("unchanged", rig_path, [])
    with _publish_lock(rig_path):
        again, reasons = needed()
        if not reasons:  # another publisher made it meanwhile
            return PublishResult("unchanged", rig_path, [])
        existed = os.path.exists(rig_path)
        recorded = (read_provenance(rig_path) if existed else None) or {}
        rule = recorded.get("angleRule", ANGLE_RULE)
        if angle is None:
            angle = float(rule.split()[1]) if rule.startswith("fixed ") else None
        elif angle == ANGLE_RULE:
            angle = None
        if variants is None and recorded.get("variants"):
            variants = [int(v) for v in str(recorded["variants"]).split(",")]
        if n is None:
            automatic = not recorded or recorded.get("nRule") == "auto" or tolerance is not None
            n = "auto" if automatic else int(recorded["n"])
        max_n = options.pop("max_n", None)
        if n == "auto" and recorded.get("nRule") == "auto":
            tolerance = float(recorded["tolerance"]) if tolerance is None else tolerance
            max_n = int(recorded.get("maxN", 1024)) if max_n is None else max_n
        if dome_mode is None and recorded and recorded.get("domeModeRule", "asked") == "asked":
            dome_mode = recorded.get("domeMode", "replace")
        conversion = convert(
            stage_path,
            output=rig_path,
            dome=again.dome_path,
            n=n,
            tolerance=tolerance if n == "auto" else None,
            max_n=max_n if n == "auto" else None,
            method=method or recorded.get("method") or DEFAULT_METHOD,
            angle=angle,
            dome_mode=dome_mode,
            profile=profile or recorded.get("profile", "usd"),
            variants=variants,
            bad_texels=bad_texels or recorded.get("badTexels", "zero"),
            colorspace=options.pop("colorspace", None)
            or (recorded.get("colorSpace") if recorded.get("colorSpaceSource") == "--colorspace" else None),
            **options,
        )
    return PublishResult("regenerated" if existed else "created", rig_path, reasons, conversion)


def _stage_rig_errors(stage) -> list[tuple[str, str]]:
    """(prim path, message) for every composed rig whose dome changed since it was made."""
    from usdlightcut.schema import RIG_API
    from usdlightcut.stage import read_dome

    problems = []
    for prim in stage.Traverse():
        # The metadata, not HasAPI: it holds even where the schema is not registered.
        applied = prim.GetMetadata("apiSchemas")
        if applied is None or RIG_API not in applied.GetAddedOrExplicitItems():
            continue
        recorded = {
            key: prim.GetAttribute(f"lightcut:{key}").Get()
            for key in ("sourceDome", "textureAsset", "textureHash", "domeHash", "toolVersion")
        }
        # The dome is the scope's sibling: the recorded absolute path moves
        # when the lit asset is referenced somewhere else.
        name = prim.GetName()
        dome_path = recorded["sourceDome"]
        if name.endswith("_lightcut"):
            dome_path = str(prim.GetPath().GetParentPath().AppendChild(name[: -len("_lightcut")]))
        recorded["sourceDome"] = dome_path
        try:
            current = _provenance_now(read_dome(stage, dome_path))
        except BadInputError as error:
            problems.append((str(prim.GetPath()), str(error)))
            continue
        recorded["version"] = recorded.pop("toolVersion")
        reasons = _differences(recorded, current)
        if reasons:
            problems.append((str(prim.GetPath()), "stale rig: " + "; ".join(reasons)))
    return problems


_registered = False


def register_validator() -> bool:
    """
    Register the stage validator :data:`VALIDATOR_NAME` with
    ``pxr.UsdValidation`` (once per process); False where this USD has no
    UsdValidation.
    """
    global _registered
    if _registered:
        return True
    try:
        from pxr import Sdf, UsdValidation
    except ImportError:  # pragma: no cover - older USD
        return False
    registry = UsdValidation.ValidationRegistry()
    if registry.HasValidator(VALIDATOR_NAME):
        _registered = True
        return True
    metadata = UsdValidation.ValidatorMetadata(
        name=VALIDATOR_NAME,
        doc="usdlightcut rigs composed on the stage are up to date with their DomeLight "
        "(texture bytes, dome inputs, tool version).",
        keywords=["usdlightcut"],
        schemaTypes=[],
        isTimeDependent=False,
        isSuite=False,
    )

    def validate(stage, time_range=None):
        return [
            UsdValidation.ValidationError(
                "StaleRig",
                UsdValidation.ValidationErrorType.Error,
                [UsdValidation.ValidationErrorSite(stage, Sdf.Path(path))],
                message,
            )
            for path, message in _stage_rig_errors(stage)
        ]

    registry.RegisterStageValidator(metadata, validate)
    _registered = True
    return True


# --- evaluation of a rig layer -----------------------------------------------


def world_up(up_axis: str):
    """The stage's up axis as a unit vector."""
    import numpy as np

    return np.array([0.0, 0.0, 1.0]) if up_axis == "Z" else np.array([0.0, 1.0, 0.0])


def _rendered_lights(stage, scope, time, profile=None) -> tuple[list, list]:
    """
    The DistantLights under ``scope`` as a renderer reads them (active,
    visible): E⊥ = intensity·2^exposure·colour (·blackbody), times
    π·sin²(angle/2) where ``normalize`` is off (then intensity is radiance);
    direction = the prim's +Z in the world. Returns ``(diffuse, specular)``:
    the lights with their ``inputs:diffuse`` and ``inputs:specular`` factors.
    ``profile`` (:mod:`usdlightcut.profiles`): read as that renderer reads
    them (its E⊥ and angle factors).
    """
    import math

    import numpy as np
    from pxr import Gf, Usd, UsdGeom, UsdLux

    from usdlightcut.rig import DistantLight, Region

    diffuse, specular = [], []
    root = stage.GetPrimAtPath(scope)
    if not root:
        return diffuse, specular
    for prim in Usd.PrimRange(root):
        if not prim.IsA(UsdLux.DistantLight) or not prim.IsActive():
            continue
        if UsdGeom.Imageable(prim).ComputeVisibility(time) == UsdGeom.Tokens.invisible:
            continue
        light = UsdLux.LightAPI(prim)
        get = lambda attribute, fallback: fallback if attribute.Get(time) is None else attribute.Get(time)  # noqa: E731
        value = float(get(light.GetIntensityAttr(), 1.0)) * 2.0 ** float(get(light.GetExposureAttr(), 0.0))
        rgb = value * np.array(get(light.GetColorAttr(), (1.0, 1.0, 1.0)), np.float64)
        if get(light.GetEnableColorTemperatureAttr(), False):
            rgb = rgb * np.array(UsdLux.BlackbodyTemperatureAsRgb(float(get(light.GetColorTemperatureAttr(), 6500.0))))
        angle = float(get(UsdLux.DistantLight(prim).GetAngleAttr(), 0.53))
        if angle > 0 and not get(light.GetNormalizeAttr(), False):
            rgb = rgb * math.pi * math.sin(math.radians(min(angle, 180.0)) / 2.0) ** 2
        matrix = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(time)
        z = np.array(matrix.TransformDir(Gf.Vec3d(0.0, 0.0, 1.0)))
        length = float(np.linalg.norm(z))
        if not (np.all(np.isfinite(rgb)) and np.all(rgb >= 0) and math.isfinite(angle) and length > 0
                and math.isfinite(length)):
            raise BadInputError(
                f"{prim.GetPath()}: E⊥ {rgb.tolist()}, angle {angle} or its transform is not a finite, "
                "non-negative light"
            )
        if profile is not None:
            rgb, angle = profile.read(rgb, angle)
        base = DistantLight(z / length, rgb, angle, Region(0, 1, 0, 1), 0.0)
        for out, factor in ((diffuse, get(light.GetDiffuseAttr(), 1.0)), (specular, get(light.GetSpecularAttr(), 1.0))):
            if float(factor) > 0:
                out.append(DistantLight(base.direction, rgb * float(factor), angle, base.region, 0.0))
    return diffuse, specular


def _dome_share(stage, source, time, profile=None) -> tuple[float, float]:
    """
    What of the dome still lights in ``stage``: its diffuse and specular
    factors (0 if off); 1 and 1 while it is active for a ``profile`` whose
    renderer ignores those multipliers.
    """
    from pxr import UsdGeom, UsdLux

    prim = stage.GetPrimAtPath(source.path)
    if not prim or not prim.IsActive() or UsdGeom.Imageable(prim).ComputeVisibility(time) == UsdGeom.Tokens.invisible:
        return 0.0, 0.0
    if profile is not None and not profile.dome_multipliers:
        return 1.0, 1.0
    light = UsdLux.LightAPI(prim)
    shares = []
    for attribute in (light.GetDiffuseAttr(), light.GetSpecularAttr()):
        value = attribute.Get(time)
        shares.append(1.0 if value is None else float(value))
    return shares[0], shares[1]


@dataclass
class ComposedRig:
    """A rig layer sublayered over its source stage, as a renderer composes them (:func:`compose_rig`)."""

    rig_path: str
    source: object  #: the source stage's dome, :class:`usdlightcut.stage.DomeSource`
    stage: object  #: the source stage
    composed: object  #: rig over source
    time: object  #: the time code the dome is read at
    profile: object  #: :class:`usdlightcut.profiles.Profile`
    diffuse: list  #: the rig's lights on diffuse surfaces (``_rendered_lights``)
    specular: list  #: and on glossy ones
    dome_diffuse: float  #: what of the dome still lights beside the rig (``_dome_share``)
    dome_specular: float
    source_diffuse: float  #: the dome's multipliers in the source stage, as the renderer reads them
    source_specular: float

    @property
    def dome_scale(self):
        """The RGB factor the renderer puts on the dome's texture."""
        return dome_scale(self.profile, self.source)


def dome_scale(profile, source):
    """``profile``'s factor on the texture of the dome ``source`` (intensity, exposure, colour, temperature)."""
    from usdlightcut.stage import blackbody_rgb

    temperature = None if source.color_temperature is None else blackbody_rgb(source.color_temperature)
    return profile.dome_scale(source.intensity, source.exposure, source.color, temperature)


def compose_rig(stage_path: str, rig_path: str | None, *, dome: str | None = None, time: float | None = None,
                profile: str = "usd") -> ComposedRig:
    """
    Open ``stage_path`` and the rig layer ``rig_path`` (default
    ``<stage>.lightcut.usda``), sublayer the rig over the stage and read
    the rig's lights and what of the dome still lights, as ``profile``'s
    renderer does. The one way :func:`evaluate_rig` and the render check
    read a rig.

    Raises
    ------
    BadInputError
        A missing or unreadable stage or rig, an unknown profile, a rig
        without DistantLights beside the dome.
    """
    from pxr import Sdf, Tf, Usd

    from usdlightcut.convert import default_output_path
    from usdlightcut.errors import require_file
    from usdlightcut.profiles import profile_named
    from usdlightcut.stage import default_time, open_stage, read_dome
    from usdlightcut.writers import rig_scope_path

    try:
        renderer = profile_named(profile)
    except ValueError as error:
        raise BadInputError(str(error)) from None
    require_file(stage_path, "stage")
    rig_path = rig_path or default_output_path(stage_path)
    require_file(rig_path, "rig layer")
    try:
        rig_layer = Sdf.Layer.FindOrOpen(rig_path)
    except Tf.ErrorException:
        rig_layer = None
    if rig_layer is None:  # a bad sublayer is only a warning to USD: refuse it here
        raise BadInputError(f"cannot open rig layer {rig_path!r}")
    stage = open_stage(stage_path)
    source = read_dome(stage, dome, time)
    when = default_time(stage) if source.time is None else Usd.TimeCode(source.time)
    root = Sdf.Layer.CreateAnonymous(".usda")
    root.subLayerPaths.append(os.path.abspath(rig_path))
    root.subLayerPaths.append(stage.GetRootLayer().identifier)
    composed = Usd.Stage.Open(root)  # both layers are known to open
    diffuse, specular = _rendered_lights(composed, rig_scope_path(source.path), when, renderer)
    if not diffuse and not specular:
        raise BadInputError(f"{rig_path!r} has no DistantLights under {rig_scope_path(source.path)}")
    dome_diffuse, dome_specular = _dome_share(composed, source, when, renderer)
    source_diffuse, source_specular = ((source.diffuse, source.specular) if renderer.dome_multipliers
                                       else (1.0, 1.0))
    return ComposedRig(rig_path, source, stage, composed, when, renderer, diffuse, specular,
                       dome_diffuse, dome_specular, source_diffuse, source_specular)


def _divided(lights: list, factor: float) -> list:
    from dataclasses import replace

    return [replace(light, illuminance=light.illuminance / factor) for light in lights] if factor > 0 else []


def evaluate_rig(
    stage_path: str,
    rig_path: str | None = None,
    *,
    dome: str | None = None,
    effects=None,
    bad_texels: str = "zero",
    colorspace: str | None = None,
    time: float | None = None,
    glossy_alpha=None,
    profile: str = "usd",
) -> dict:
    """
    Errors of the rig layer ``rig_path`` (any rig: ours or not) against the
    dome of ``stage_path``, effect by effect (:mod:`usdlightcut.evaluate`).

    The rig is sublayered over the stage and read as a renderer reads
    UsdLux: its DistantLights beside the dome (``<dome>_lightcut``) and
    whatever of the dome still lights in the composition (hybrid mode keeps
    its specular; add mode all of it). ``glossy_alpha``: the GGX α of the
    glossy effect (default :data:`usdlightcut.evaluate.GLOSSY_ROUGHNESS`).
    ``profile``: read the rig, and the dome, as that renderer does
    (:mod:`usdlightcut.profiles`; default the UsdLux spec).
    """
    from usdlightcut.convert import load_environment
    from usdlightcut.evaluate import EFFECTS, GLOSSY_ROUGHNESS, DomeReference

    effects = EFFECTS if effects is None else tuple(effects)
    unknown = sorted(set(effects) - set(EFFECTS))
    if unknown:
        raise BadInputError(f"unknown effect {unknown[0]!r}; choose from {', '.join(EFFECTS)}")
    rig = compose_rig(stage_path, rig_path, dome=dome, time=time, profile=profile)
    source = rig.source
    environment = load_environment(source, bad_texels=bad_texels, colorspace=colorspace)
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

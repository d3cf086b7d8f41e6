"""
The conversion, end to end: stage → dome → texture → regions → lights → layer.

:func:`convert` is the one call behind the command line, the publishing hook
and the tests; :func:`cut_environment` is its USD-free core.
"""

from __future__ import annotations

import hashlib
import os
from functools import partial
from time import perf_counter
from dataclasses import dataclass, field

import numpy as np

from usdlightcut.version import __version__
from usdlightcut.errors import BadInputError
from usdlightcut.lights import lights_from_regions
from usdlightcut.rig import DistantLight, Region, rotated
from usdlightcut.projection.latlong import row_solid_angles
from usdlightcut.progress import Progress
from usdlightcut.colorspace import COLOR_SPACES, USD_LABELS, resolve_color_space
from usdlightcut.projection.resample import detect_layout, to_latlong
from usdlightcut.methods import DEFAULT_METHOD, METHODS, method_named
from usdlightcut.refit import refit_environment
from usdlightcut.sampling import (
    BT709_LUMINANCE,
    SummedAreaTable,
    luminance_energy,
    sample_regions,
)
from usdlightcut.texture import Texture, constant_texture, load_texture

__all__ = [
    "convert",
    "cut_environment",
    "energy_table",
    "Conversion",
    "CutResult",
    "default_output_path",
    "preview_step_paths",
    "DEFAULT_N",
    "PREVIEW_ITERATIONS",
]

DEFAULT_N = 64

#: Largest value a UsdLux ``float`` input holds.
FLOAT32_MAX = float(np.finfo(np.float32).max)

#: Rule that sets ``inputs:angle`` unless ``--angle`` is given.
ANGLE_RULE = "spread"

#: ``--steps``: the regions after k rounds of splitting every region
#: (N = 2^k), as in the figures of Debevec (2005).
PREVIEW_ITERATIONS = (2, 4, 6, 8)


@dataclass
class CutResult:
    """The USD-free part of a conversion."""

    lights: list[DistantLight]
    regions: list[Region]
    total_energy: float  # luminance ∫ Y dω of the environment
    timings: dict[str, float] = field(default_factory=dict)
    luminance_weights: np.ndarray = field(default_factory=lambda: BT709_LUMINANCE.copy())

    @property
    def energy_captured(self) -> float:
        """Σ light luminance E⊥ over the environment's ∫ Y dω (1 up to rounding)."""
        if self.total_energy <= 0:
            return 1.0 if not self.lights else float("nan")
        captured = sum(float(light.illuminance @ self.luminance_weights) for light in self.lights)
        return captured / self.total_energy


def _checked_scale(scale) -> np.ndarray:
    scale = np.ones(3) if scale is None else np.asarray(scale, np.float64)
    if np.any(scale < 0) or not np.all(np.isfinite(scale)):
        raise BadInputError(
            f"the dome's intensity·2^exposure·color is {scale.tolist()}; it must be finite and >= 0"
        )
    return scale


def energy_table(
    rgb: np.ndarray, scale: np.ndarray | None = None, luminance_weights: np.ndarray = BT709_LUMINANCE
) -> SummedAreaTable:
    """
    Summed-area table of luminance × solid angle of a latlong map, the
    input of every sampling method.
    """
    height, width = rgb.shape[:2]
    weights = np.asarray(luminance_weights, np.float64) * _checked_scale(scale)
    return luminance_energy(rgb, weights, row_solid_angles(height, width))


def cut_environment(
    rgb: np.ndarray,
    n: int,
    *,
    scale: np.ndarray | None = None,
    rotation: np.ndarray | None = None,
    method: str = DEFAULT_METHOD,
    angle: float | None = None,
    table: SummedAreaTable | None = None,
    luminance_weights: np.ndarray = BT709_LUMINANCE,
    regions: list[Region] | None = None,
    fit_targets: dict | None = None,
) -> CutResult:
    """
    Cut a latlong environment into ``n`` regions and make their lights.

    Parameters
    ----------
    rgb
        ``(H, W, 3)`` linear texture (Rec.709 primaries).
    n
        Number of regions.
    scale
        RGB factor from texture values to radiance.
    rotation
        Dome-to-world rotation of the lights' directions.
    method
        A name of :data:`usdlightcut.methods.METHODS`.
    angle
        Fixed ``inputs:angle`` (degrees) instead of the spread rule.
    table
        The map's :func:`energy_table` with the same ``scale``, if already
        built.
    luminance_weights
        Of the texture's colour space (:mod:`usdlightcut.colorspace`).
    regions
        The method's regions for ``n``, if already cut (a refined cut, see
        :func:`usdlightcut.sampling.refinable_sampler`).
    fit_targets
        A dict to keep the irradiance fit's targets in, across calls on the
        same map and scale (:func:`usdlightcut.refit.refit_environment`).

    Examples
    --------
    >>> result = cut_environment(np.ones((32, 64, 3), np.float32), 8)
    >>> len(result.lights), round(result.energy_captured, 12)
    (8, 1.0)
    """
    if n < 1:
        raise BadInputError(f"-n must be at least 1, got {n}")
    if angle is not None and not (0.0 <= angle <= 180.0):
        raise BadInputError(f"--angle must be between 0 and 180 degrees, got {angle}")
    scale = _checked_scale(scale)
    timings = {}

    start = perf_counter()
    sat = energy_table(rgb, scale, luminance_weights) if table is None else table
    timings["energy table"] = perf_counter() - start

    spec = method_named(method)
    start = perf_counter()
    if regions is None:
        regions = sample_regions(sat, n, spec.sampler)
    timings["cut"] = perf_counter() - start

    start = perf_counter()
    lights = lights_from_regions(
        rgb, regions, scale=scale, luminance_weights=luminance_weights, angle=angle
    )
    timings["region statistics"] = perf_counter() - start
    if spec.refit:
        start = perf_counter()
        lights = refit_environment(rgb, lights, scale=scale, luminance_weights=luminance_weights, targets=fit_targets)
        # A light the fit gave no energy would cost render time and add nothing.
        lights = [light for light in lights if np.any(light.illuminance > 0)]
        timings["irradiance fit"] = perf_counter() - start
    if rotation is not None:
        lights = [rotated(light, rotation) for light in lights]
    return CutResult(lights=lights, regions=regions, total_energy=sat.total, timings=timings,
                     luminance_weights=np.asarray(luminance_weights, np.float64))


@dataclass
class Conversion:
    """What :func:`convert` did."""

    stage_path: str
    dome_path: str
    texture_asset: str
    texture_size: tuple[int, int]
    layout: str
    layout_reason: str
    texture_channels: str
    bad_texels: dict[str, int]
    bad_texel_policy: str
    n: int
    method: str
    result: CutResult
    output_path: str
    wrapper_path: str | None
    timings: dict[str, float]
    warnings: list[str] = field(default_factory=list)
    extra_outputs: list[str] = field(default_factory=list)
    scene: object | None = None  #: :class:`usdlightcut.scene.SceneEffects` of the stage
    plan: object | None = None  #: :class:`usdlightcut.budget.Plan`: dome mode, effects the lights carry
    budget: dict | None = None  #: ``-n auto``: tolerance, steps tried, the chosen rig's errors

    @property
    def lights(self) -> list[DistantLight]:
        return self.result.lights

    def report(self) -> dict:
        """A JSON-ready summary (timings in seconds)."""
        return {
            "stage": self.stage_path,
            "dome": self.dome_path,
            "texture": self.texture_asset,
            "textureSize": list(self.texture_size),
            "layout": self.layout,
            "layoutReason": self.layout_reason,
            "textureChannels": self.texture_channels,
            "badTexels": dict(self.bad_texels),
            "badTexelPolicy": self.bad_texel_policy,
            "n": self.n,
            "method": self.method,
            "regions": len(self.result.regions),
            "lights": len(self.lights),
            "energyCaptured": self.result.energy_captured,
            "output": self.output_path,
            "wrapper": self.wrapper_path,
            "otherOutputs": list(self.extra_outputs),
            "timings": {key: round(value, 6) for key, value in self.timings.items()},
            "warnings": list(self.warnings),
            "scene": None if self.scene is None else {
                "effects": self.scene.effects(),
                "surfaces": len(self.scene.surfaces),
                "cameras": list(self.scene.cameras),
            },
            "domeMode": None if self.plan is None else self.plan.dome_mode,
            "plan": None if self.plan is None else {
                "domeMode": self.plan.dome_mode,
                "reason": self.plan.reason,
                "simulated": list(self.plan.effects),
                "glossyRoughness": list(self.plan.glossy_roughness),
                "lightsCarry": list(self.plan.lights_carry),
                "domeCarries": list(self.plan.dome_carries),
            },
            "budget": self.budget,
        }


def default_output_path(stage_path: str) -> str:
    """``scene.usda`` → ``scene.lightcut.usda`` beside it."""
    base, _ = os.path.splitext(stage_path)
    return base + ".lightcut.usda"


def default_wrapper_path(stage_path: str) -> str:
    """``scene.usda`` → ``scene.lit.usda`` beside it."""
    base, extension = os.path.splitext(stage_path)
    return base + ".lit" + (extension if extension in (".usda", ".usdc") else ".usda")


def angle_rule(angle: float | None) -> str:
    """How a rig's ``inputs:angle`` is set, as recorded: ``spread`` or ``fixed <degrees>``."""
    return ANGLE_RULE if angle is None else f"fixed {float(angle):.10g}"


def preview_step_paths(preview: str) -> list[tuple[int, str]]:
    """``rig.png`` → ``[(2, rig_iter2.png), (4, rig_iter4.png), …]`` for ``--steps``."""
    base, extension = os.path.splitext(preview)
    return [(k, f"{base}_iter{k}{extension}") for k in PREVIEW_ITERATIONS]


def _layout(dome, texture) -> tuple[str, str]:
    """The texture's layout and why: as authored, or what ``automatic`` finds."""
    if dome.texture_format != "automatic":
        return dome.texture_format, "inputs:texture:format"
    if not dome.texture_asset:
        return "latlong", "constant dome"
    if texture.envmap == "cube":
        raise BadInputError(
            f"texture {dome.texture_asset!r} is an OpenEXR cube map (envmap header): "
            "that layout is not supported; author inputs:texture:format"
        )
    height, width = texture.shape
    return detect_layout(height, width, texture.envmap)


def _animation(rgb, result: CutResult, source, weights) -> dict | None:
    """
    Where the dome's emission is animated: ``{"inputs": the dome's animated
    inputs, "sums": region → the light's E⊥ per unit of the dome's
    intensity·2^exposure·colour}``. Each light then carries the dome's own
    samples (intensity × its largest unit E⊥, colour × its normalised unit
    E⊥, exposure and temperature as they are), so that its E⊥ scales with
    the dome's at every time, between samples too: USD interpolates each
    input of the lights as it does the dome's. The cut (and fit) is made
    once, at the time asked for; a channel the dome does not emit at that
    time takes its region's texture sum, as the median cut would.
    """
    if not source.emission_animation:
        return None
    scale = np.asarray(source.radiance_scale, np.float64)
    safe = np.where(scale > 0, scale, 1.0)
    unit = lights_from_regions(rgb, [light.region for light in result.lights], scale=np.ones(3),
                               luminance_weights=weights, angle=0.0)
    texture_sums = {tuple(light.region): light.illuminance for light in unit}
    sums = {
        tuple(light.region): np.where(
            scale > 0, light.illuminance / safe, texture_sums.get(tuple(light.region), np.zeros(3))
        )
        for light in result.lights
    }
    return {"inputs": source.emission_animation,
            "sums": sums,
            "emission": {"intensity": source.intensity, "exposure": source.exposure, "color": source.color,
                         "temperature": source.color_temperature}}


def _profile_dome_factor(profile, source) -> np.ndarray:
    """Per channel: the dome's light as ``profile``'s renderer shows it, over the spec's."""
    from usdlightcut.pipeline import dome_scale

    spec = np.asarray(source.radiance_scale, np.float64)
    shown = dome_scale(profile, source)
    return np.where(spec > 0, shown / np.where(spec > 0, spec, 1.0), 0.0)


def _as_read_by(profile, lights: list[DistantLight], source) -> list[DistantLight]:
    """
    The lights to author so that ``profile``'s renderer reads each with its
    E⊥ and angle, matched to the dome as that renderer shows it.
    """
    from dataclasses import replace

    if profile.name == "usd":
        return list(lights)
    factor = _profile_dome_factor(profile, source)
    authored = []
    for light in lights:
        illuminance, angle = profile.authored(light.illuminance * factor, light.angle)
        authored.append(replace(light, illuminance=illuminance, angle=angle))
    return authored


def _animation_for(profile, animation: dict | None) -> dict | None:
    """Animated emission as ``profile``'s renderer reads it: light scale, and the dome inputs it ignores."""
    if animation is None or profile.name == "usd":
        return animation
    ignored = set()
    if not profile.dome_exposure:
        ignored.add("inputs:exposure")
    if not profile.dome_temperature:
        ignored |= {"inputs:colorTemperature", "inputs:enableColorTemperature"}
    emission = dict(animation["emission"])
    if not profile.dome_exposure:
        emission["exposure"] = 0.0
    if not profile.dome_temperature:
        emission["temperature"] = None
    return {
        "inputs": [(name, samples) for name, samples in animation["inputs"] if name not in ignored],
        "sums": {region: np.asarray(sums, np.float64) / profile.light_scale for region, sums in animation["sums"].items()},
        "emission": emission,
    }


def _in_package(dome) -> bool:
    """A texture inside a package (``scene.usdz[sky.exr]``), read through the asset resolver."""
    return dome.texture_path.endswith("]") and not os.path.exists(dome.texture_path)


def _load_dome_texture(dome, bad_texels: str) -> Texture:
    from usdlightcut.stage import read_texture_bytes

    if not dome.texture_asset:
        return constant_texture()
    if not _in_package(dome):
        return load_texture(dome.texture_path, name=dome.texture_asset, bad_texels=bad_texels)
    if not dome.texture_path.lower().rstrip("]").endswith(".exr"):
        raise BadInputError(f"texture {dome.texture_asset!r}: inside a package, only OpenEXR (.exr) is read")
    return load_texture(read_texture_bytes(dome.texture_path), name=dome.texture_asset, bad_texels=bad_texels)


def _texture_state(dome):
    """What tells a texture file changed: size, modification time, inode."""
    if not dome.texture_asset or _in_package(dome):
        return None
    try:
        status = os.stat(dome.texture_path)
    except OSError:
        return None
    return status.st_size, status.st_mtime_ns, status.st_ino


def texture_hash(dome) -> str:
    """SHA-256 of the dome texture's bytes ("" for a constant dome)."""
    from usdlightcut.stage import read_texture_bytes

    if not dome.texture_asset:
        return ""
    digest = hashlib.sha256()
    if _in_package(dome):
        digest.update(read_texture_bytes(dome.texture_path))
        return digest.hexdigest()
    try:
        with open(dome.texture_path, "rb") as stream:
            for chunk in iter(lambda: stream.read(1 << 22), b""):
                digest.update(chunk)
    except OSError as error:
        raise BadInputError(f"cannot read texture {dome.texture_asset!r}: {error.strerror}") from None
    return digest.hexdigest()


def _portable(path: str, start_dir: str) -> str:
    """``path`` relative to ``start_dir`` with forward slashes (no machine paths)."""
    return os.path.relpath(os.path.abspath(path), os.path.abspath(start_dir)).replace(os.sep, "/")


def _checked_options(*, method, radius, multiplier, steps, preview, dome_mode, keep_dome, variants):
    """Refuse bad options before any work; the dome mode and variants, normalised."""
    from usdlightcut.writers.usd_layer import DOME_MODES

    if method not in METHODS:
        raise BadInputError(f"unknown --method {method!r}; choose one of: {', '.join(METHODS)}")
    if radius is not None and not radius > 0:
        raise BadInputError(f"--radius must be positive, got {radius}")
    if not multiplier >= 0:
        raise BadInputError(f"--multiplier must be >= 0, got {multiplier}")
    if steps and not preview:
        raise BadInputError("--steps needs --preview")
    dome_mode = dome_mode or ("add" if keep_dome else None)
    if dome_mode is not None and dome_mode not in DOME_MODES:
        raise BadInputError(f"--dome-mode must be one of {', '.join(DOME_MODES)}, not {dome_mode!r}")
    if keep_dome and dome_mode != "add":
        raise BadInputError(f"--keep-dome means --dome-mode add, not {dome_mode}")
    if variants is not None:
        variants = list(dict.fromkeys(int(v) for v in variants))
        if not variants or min(variants) < 1:
            raise BadInputError(f"--variants needs region counts >= 1, got {variants}")
    return dome_mode, variants


def _checked_outputs(stage_path: str, planned, *, force: bool) -> list[tuple[str, str]]:
    """Every output (path, kind) checked before anything is written: writable, distinct, not the input."""
    from usdlightcut.writers import check_output

    outputs = [(path, kind) for path, kind in planned if path]
    seen: set[str] = set()
    for path, kind in outputs:
        real = os.path.realpath(path)
        if real == os.path.realpath(stage_path):
            raise BadInputError(f"output {path!r} is the input stage; usdlightcut never edits its input")
        if real in seen:
            raise BadInputError(f"two outputs are the same file {path!r}")
        seen.add(real)
        check_output(path, kind, force=force)
    return outputs


@dataclass
class Environment:
    """A dome's texture as the cut and the evaluator need it: latlong, linear, with its colour space."""

    texture: Texture  #: its ``rgb`` resampled to latlong when the layout is another
    digest: str  #: :func:`texture_hash` of the bytes read
    layout: str
    layout_reason: str
    color_space: tuple  #: ``(name, luminance weights, where the name came from)``
    timings: dict[str, float] = field(default_factory=dict)


def load_environment(source, *, bad_texels: str = "zero", colorspace: str | None = None,
                     progress: Progress | None = None) -> Environment:
    """
    Read the texture of the dome ``source`` (:func:`usdlightcut.stage.read_dome`),
    find its layout and colour space, and resample it to latlong.
    """
    progress = progress or Progress(enabled=False)
    timings = {}
    start = perf_counter()
    with progress.step("loading texture"):
        before = _texture_state(source)
        digest = texture_hash(source)
        texture = _load_dome_texture(source, bad_texels)
        if _texture_state(source) != before:
            raise BadInputError(f"texture {source.texture_asset!r} changed while it was being read; run again")
    layout, layout_reason = _layout(source, texture)
    color_space = resolve_color_space(colorspace, source.texture_color_space, texture.chromaticities)
    timings["texture"] = perf_counter() - start
    if layout != "latlong":
        start = perf_counter()
        with progress.step(f"resampling the {layout} map to latlong"):
            try:
                texture.rgb = to_latlong(texture.rgb, layout)
            except ValueError as error:
                raise BadInputError(f"texture {source.texture_asset!r}: {error}") from None
        timings["resample"] = perf_counter() - start
    return Environment(texture, digest, layout, layout_reason, color_space, timings)


def _whole(value, what: str, largest: int | None = None) -> int:
    """A whole number >= 1 (not a bool, not a float with a fraction), or BadInputError."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer, float, np.floating)) or not (
            np.isfinite(value) and float(value) == int(value) and value >= 1):
        raise BadInputError(f"{what} must be a whole number >= 1, got {value!r}")
    if largest is not None and value > largest:
        raise BadInputError(f"{what} must be at most {largest}, got {value!r}")
    return int(value)


def _checked_budget(n, tolerance, max_n) -> tuple[int | str, float | None, int | None]:
    """``n`` (a count or ``"auto"``), the tolerance and the largest N, checked."""
    from usdlightcut.budget import DEFAULT_TOLERANCE, MAX_AUTO_N, normalised_tolerance

    if n == "auto":
        try:
            tolerance = normalised_tolerance(DEFAULT_TOLERANCE if tolerance is None else tolerance)
        except ValueError as error:
            raise BadInputError(f"--tolerance: {error}") from None
        return n, tolerance, _whole(max_n, "--max-n", MAX_AUTO_N)
    if isinstance(n, str):
        raise BadInputError(f"-n is a number of lights or 'auto', not {n!r}")
    n = _whole(n, "-n")
    if tolerance is not None:
        raise BadInputError(f"--tolerance sets an automatic N; it cannot go with -n {n}")
    if max_n is not None:
        raise BadInputError(f"--max-n bounds an automatic N; it cannot go with -n {n}")
    return n, None, None


#: The budget's diffuse and glossy truths have a quarter of the evaluator's
#: blocks: 4× faster, about 2× its aggregation error (1e-4 to 8e-4 on the
#: samples, against tolerances of 0.5 % and up), which the search adds to
#: every error. The shadow truth is cheap and its error first order: all
#: of its blocks (single texels up to 1024×512).
BUDGET_BLOCKS = {"diffuse": 0.25, "glossy": 0.25, "shadow": 1.0}


def _auto_cut(environment, source, plan, cut_at, *, tolerance, max_n, method, table, progress):
    """
    ``-n auto``: the first N of the ladder whose rig meets ``tolerance`` on
    the effects of ``plan``, refining one cut and against one computation of
    the dome's truth (:mod:`usdlightcut.budget`); ``cut_at(n, **options)``
    is the conversion's :func:`cut_environment`. Returns the chosen rig,
    the budget's report and timings.
    """
    from usdlightcut.budget import AUTO_LADDER, effect_errors, smallest_n
    from usdlightcut.evaluate import GLOSSY_ROUGHNESS, DomeReference
    from usdlightcut.pipeline import world_up
    from usdlightcut.sampling import refinable_sampler

    rgb, weights = environment.texture.rgb, environment.color_space[1]
    timings = {}
    reference = None
    if plan.effects:
        start = perf_counter()
        with progress.step(f"the dome's truth for {', '.join(plan.effects)}"):
            reference = DomeReference(
                rgb, scale=source.radiance_scale, rotation=source.rotation, luminance_weights=weights,
                up=world_up(source.up_axis), effects=plan.effects, glossy_alpha=plan.glossy_alpha or GLOSSY_ROUGHNESS,
                blocks=BUDGET_BLOCKS,
            )
        timings["dome truth"] = perf_counter() - start
    # The truth's block size is an angle (a fixed count of blocks), the same
    # on a 1K map as on a 16K one: so is its error, added to every effect's.
    margins = {} if reference is None else {
        effect: value["quarterBlocksChange"] for effect, value in reference.aggregation.items()}
    ladder = tuple(count for count in AUTO_LADDER if count < max_n) + (int(max_n),)
    sampler = refinable_sampler(table, method_named(method).sampler)
    evaluation = [0.0]
    targets: dict = {}

    def measure(count: int):
        cut = cut_at(count, regions=sampler.regions(count), fit_targets=targets)
        if reference is None:  # nothing the lights carry is seen: any N is exact
            return {}, cut
        start = perf_counter()
        errors = effect_errors(reference.evaluate(cut.lights), plan)
        evaluation[0] += perf_counter() - start
        return errors, cut

    with progress.step(f"choosing N for {100 * tolerance:g}%"):
        # Conservative: what the truth itself may be off by counts against the rig.
        chosen, steps, met = smallest_n(measure, tolerance, ladder, margins=margins)
    searched = sum(step.seconds for step in steps)
    timings["cut and fit (every N tried)"] = searched - evaluation[0]
    timings["evaluation (every N tried)"] = evaluation[0]
    budget = {
        "tolerance": tolerance,
        "maxN": int(max_n),
        "met": met,
        "n": chosen.n,
        "errors": dict(chosen.errors),
        "steps": [{"n": step.n, "errors": dict(step.errors), "seconds": round(step.seconds, 6)} for step in steps],
        "evaluatorError": margins,
    }
    return chosen.result, budget, timings


def convert(
    stage_path: str,
    *,
    n: int | str = "auto",
    tolerance: float | None = None,
    max_n: int | None = None,
    output: str | None = None,
    dome: str | None = None,
    angle: float | None = None,
    keep_dome: bool = False,
    dome_mode: str | None = None,
    sublayer: bool | str = False,
    method: str = DEFAULT_METHOD,
    force: bool = False,
    maxscript: str | None = None,
    radius: float | None = None,
    multiplier: float = 1.0,
    json_path: str | None = None,
    preview: str | None = None,
    preview_width: int | None = None,
    steps: bool = False,
    bad_texels: str = "zero",
    variants: list[int] | None = None,
    colorspace: str | None = None,
    time: float | None = None,
    profile: str = "usd",
    progress: Progress | None = None,
) -> Conversion:
    """
    Convert the dome light of ``stage_path`` into a DistantLight rig layer.

    Parameters
    ----------
    stage_path
        Any stage USD opens; it is never modified.
    n
        Number of regions (lights; regions without energy make none), or
        ``"auto"`` (default): the smallest N of
        :data:`usdlightcut.budget.AUTO_LADDER` whose rig meets ``tolerance``
        on the effects the scene uses (:mod:`usdlightcut.budget`).
    tolerance
        With ``n="auto"``: the largest relRMS error allowed on each effect
        simulated (default :data:`usdlightcut.budget.DEFAULT_TOLERANCE`).
    max_n
        With ``n="auto"``: the largest N tried (default
        :data:`usdlightcut.budget.DEFAULT_MAX_N`, at most
        :data:`usdlightcut.budget.MAX_AUTO_N`).
    output
        The rig layer's path; default ``<stage>.lightcut.usda`` beside the
        stage. ``.usdc`` writes a crate file.
    dome
        Prim path of the dome when the stage has several.
    angle
        Fixed ``inputs:angle`` in degrees for every light.
    keep_dome
        Do not switch the dome's lighting off: ``dome_mode="add"``.
    dome_mode
        ``replace``, ``hybrid``, ``add`` or ``deactivate``; see
        :func:`usdlightcut.writers.build_rig_layer`. Default: from the
        scene (:func:`usdlightcut.budget.plan_effects`): hybrid where a
        near-mirror or smooth glossy surface is lit, else replace.
    sublayer
        Also write a wrapper stage that sublayers the rig over the source:
        ``True`` for ``<stage>.lit.usda``, or a path.
    method
        A name of :data:`usdlightcut.methods.METHODS`.
    force
        Replace output files that usdlightcut did not write.
    maxscript, radius, multiplier
        Also write the rig as a 3ds Max script (``.ms``), lights ``radius``
        units from the origin, multipliers × ``multiplier``.
    json_path
        Also write the rig as JSON.
    preview, preview_width, steps
        Also write a PNG of the cut (at most ``preview_width`` wide), and
        with ``steps`` one per round of :data:`PREVIEW_ITERATIONS`.
    variants
        Also author these N as levels of detail: a variant set
        ``lightcutLOD`` on the dome's parent with variants ``n<N>`` and
        ``dome`` (the dome lighting, no rig); ``n<n>`` is selected if
        listed, else the first.
    time
        Read the dome (transform, emission) at this time code; default the
        stage's start time, else the earliest time sample. Animated
        emission becomes time samples on the lights (the cut is made once).
    colorspace
        The texture's colour space, instead of its ``colorSpace`` metadata
        or EXR chromaticities (:mod:`usdlightcut.colorspace`).
    bad_texels
        What to do with NaN, ±inf and negative texels:
        ``"zero"`` (default), ``"clamp"`` or ``"error"`` (see
        :mod:`usdlightcut.texture`).
    profile
        How the rig layer's lights are authored: ``"usd"`` (the UsdLux
        spec) or a renderer's reading of it (:mod:`usdlightcut.profiles`).
    progress
        Where long steps report (silent by default).

    Returns
    -------
    Conversion

    Raises
    ------
    BadInputError
        For anything wrong with the input; nothing is written then.
    """
    from usdlightcut.stage import open_stage, read_dome
    from usdlightcut.writers import rig_scope_path

    dome_mode, variants = _checked_options(
        method=method, radius=radius, multiplier=multiplier, steps=steps, preview=preview,
        dome_mode=dome_mode, keep_dome=keep_dome, variants=variants,
    )
    if n == "auto" and max_n is None:
        from usdlightcut.budget import DEFAULT_MAX_N

        max_n = DEFAULT_MAX_N
    n, tolerance, max_n = _checked_budget(n, tolerance, max_n)
    from usdlightcut.profiles import profile_named

    try:
        renderer = profile_named(profile)
    except ValueError as error:
        raise BadInputError(str(error)) from None
    progress = progress or Progress(enabled=False)
    timings: dict[str, float] = {}
    output = output or default_output_path(stage_path)
    wrapper = None
    if sublayer:
        wrapper = default_wrapper_path(stage_path) if sublayer is True else str(sublayer)
    planned = [(output, "layer"), (wrapper, "layer"), (maxscript, "maxscript"), (json_path, "json"), (preview, "png")]
    if preview and steps:
        planned += [(path, "png") for _, path in preview_step_paths(preview)]
    outputs = _checked_outputs(stage_path, planned, force=force)
    if preview:
        from usdlightcut.writers.preview import _pillow

        _pillow()  # a missing Pillow is an input problem, said before any work

    start = perf_counter()
    warnings: list[str] = []
    with progress.step("reading stage"):
        stage = open_stage(stage_path, warnings)
        source = read_dome(stage, dome, time)
    scope = rig_scope_path(source.path)
    if stage.GetPrimAtPath(scope):
        # Its lights would mix with the new ones wherever names differ.
        raise BadInputError(
            f"the stage already has {scope} (an earlier rig composed in?); convert the stage without it"
        )
    from pxr import Tf

    from usdlightcut.budget import plan_effects
    from usdlightcut.scene import analyse_scene

    try:  # an odd material must not cost the conversion
        scene = analyse_scene(stage, source.path)
    except (Tf.ErrorException, ValueError, TypeError) as error:
        scene = None
        warnings.append(f"scene analysis skipped: {' '.join(str(error).split())}")
    dome_mode_rule = "auto" if dome_mode is None else "asked"
    plan = plan_effects(scene, dome_mode, multipliers=renderer.dome_multipliers)
    dome_mode = plan.dome_mode
    warnings.extend(plan.warnings)
    timings["stage"] = perf_counter() - start
    if dome_mode == "add":
        warnings.append(f"{source.path} keeps lighting (--dome-mode add): its light is counted twice")

    if variants and dome_mode != "add":
        from usdlightcut.stage import local_active_opinion, local_opinions

        overridden = {"replace": ("inputs:diffuse", "inputs:specular"), "hybrid": ("inputs:diffuse",)}
        opinions = local_opinions(stage, source.path, overridden.get(dome_mode, ()))
        if dome_mode == "deactivate":
            opinions += local_active_opinion(stage, source.path)
        if opinions:
            raise BadInputError(
                f"{source.path} has {', '.join(opinions)} authored on the stage itself, which beats any "
                "variant: --variants could not switch the dome off; remove them or convert without --variants"
            )

    environment = load_environment(source, bad_texels=bad_texels, colorspace=colorspace, progress=progress)
    texture, digest = environment.texture, environment.digest
    layout, layout_reason = environment.layout, environment.layout_reason
    space, weights, space_source = environment.color_space
    timings.update(environment.timings)

    start = perf_counter()
    table = energy_table(texture.rgb, source.radiance_scale, weights)
    timings["energy table"] = perf_counter() - start
    # The one cut of this dome, at any N: the budget's, the fixed N's and the LOD variants'.
    cut_at = partial(cut_environment, texture.rgb, scale=source.radiance_scale, rotation=source.rotation,
                     method=method, angle=angle, table=table, luminance_weights=weights)
    budget = None
    if n == "auto":
        result, budget, budget_timings = _auto_cut(
            environment, source, plan, cut_at, tolerance=tolerance, max_n=max_n, method=method, table=table,
            progress=progress,
        )
        timings.update(budget_timings)
        n = budget["n"]
        if variants and n not in variants:  # the chosen rig is one of the levels, and selected
            variants = variants + [n]
        if not budget["met"]:
            worst = ", ".join(f"{effect} {100 * error:.3g}%" for effect, error in budget["errors"].items())
            hint = "allow more (--tolerance, --max-n)"
            if plan.dome_mode != "hybrid" and any(effect.startswith("glossy") for effect in budget["errors"]):
                hint += " or give the dome the glossy light (--dome-mode hybrid)"
            warnings.append(f"no N up to {max_n} meets the tolerance {100 * tolerance:g}%: the best, N={n}, "
                            f"has {worst}; {hint}")
    else:
        with progress.step(f"cutting into {n} regions"):
            result = cut_at(n)
        timings.update({key: value for key, value in result.timings.items() if key != "energy table"})
    if not result.total_energy > 0:
        raise BadInputError(
            f"{source.path} emits no light: its texture is black (or all bad texels) "
            "or its intensity·2^exposure·color is 0"
        )
    brightest = max((light.intensity for light in result.lights), default=0.0)
    if brightest > FLOAT32_MAX:
        raise BadInputError(
            f"{source.path}: a light would need intensity {brightest:.3g}, beyond a float "
            "inputs:intensity; lower the dome's intensity or exposure"
        )

    start = perf_counter()
    with progress.step("writing"):
        _write_outputs(
            stage, stage_path, source, texture, result, table,
            n=n, method=method, angle=angle, dome_mode=dome_mode, variants=variants,
            budget_record={"nRule": "fixed" if budget is None else "auto", "domeModeRule": dome_mode_rule,
                           **({} if budget is None else {"tolerance": float(tolerance), "maxN": int(max_n),
                                                         "toleranceMet": bool(budget["met"])}),
                           **({"budget": plan.signature()} if budget is not None or dome_mode_rule == "auto"
                              else {})},
            bad_texels=bad_texels, digest=digest, color_space=(space, weights, space_source),
            animation=_animation(texture.rgb, result, source, weights), profile=renderer, cut_at=cut_at,
            output=output, wrapper=wrapper, maxscript=maxscript, radius=radius,
            multiplier=multiplier, json_path=json_path, preview=preview,
            preview_width=preview_width, steps=steps,
        )
    timings["write"] = perf_counter() - start
    progress.done()

    height, width = texture.shape
    return Conversion(
        stage_path=stage_path,
        dome_path=source.path,
        texture_asset=source.texture_asset,
        texture_size=(width, height),
        layout=layout,
        layout_reason=layout_reason,
        texture_channels=texture.channels,
        bad_texels=texture.bad_texels,
        bad_texel_policy=bad_texels,
        n=n,
        method=method,
        result=result,
        output_path=output,
        wrapper_path=wrapper,
        timings=timings,
        warnings=warnings,
        scene=scene,
        plan=plan,
        budget=budget,
        extra_outputs=[path for path, kind in outputs if path not in (output, wrapper)],
    )


def _write_outputs(
    stage, stage_path, source, texture, result, table, *, n, method, angle, dome_mode, variants, budget_record,
    bad_texels, digest, color_space, animation, profile, cut_at,
    output, wrapper, maxscript, radius, multiplier, json_path, preview, preview_width, steps,
) -> None:
    """Every output of :func:`convert`, each written whole or not at all."""
    from usdlightcut.writers import (
        build_rig_layer,
        build_wrapper_layer,
        rig_json,
        rig_maxscript,
        save_bytes,
        save_layer,
        save_text,
    )
    from usdlightcut.stage import dome_inputs_hash
    from usdlightcut.writers.maxscript import DEFAULT_RADIUS

    def metadata(beside: str) -> dict:
        """Provenance, with the source stage relative to the file it goes in."""
        return {
            "version": __version__,
            "sourceStage": _portable(stage_path, os.path.dirname(os.path.abspath(beside))),
            "sourceDome": source.path,
            "textureAsset": source.texture_asset,
            "n": int(n),
            "regions": len(result.regions),
            "lights": len(result.lights),
            "method": method,
            "angleRule": angle_rule(angle),
            "luminance": ",".join(f"{w:.6f}" for w in color_space[1]),
            "colorSpace": color_space[0],
            "colorSpaceSource": color_space[2],
            "time": "earliest" if source.time is None else f"{source.time:g}",
            "animatedSamples": len(source.animated_times),
            "badTexels": bad_texels,
            "domeMode": dome_mode,
            "profile": profile.name,
            **budget_record,
        }

    shared = {
        "sourceDome": source.path,
        "textureAsset": source.texture_asset,
        "textureHash": digest,
        "domeHash": dome_inputs_hash(source),
        "method": method,
        "angleRule": angle_rule(angle),
        "colorSpace": color_space[0],
        "domeMode": dome_mode,
        "toolVersion": __version__,
    }

    def provenance(count: int, cut: CutResult) -> dict:
        return {**shared, "n": int(count), "regions": len(cut.regions), "lights": len(cut.lights)}

    lod = None
    if variants:
        lod = {}
        for count in variants:
            cut = result if count == n else cut_at(count)
            lod[f"n{count}"] = (_as_read_by(profile, cut.lights, source), provenance(count, cut))
    layer = build_rig_layer(
        source.path,
        _as_read_by(profile, result.lights, source),
        parent_to_world=source.parent_to_world,
        dome_mode=dome_mode,
        animation=_animation_for(profile, animation),
        timing={key: stage.GetRootLayer().pseudoRoot.GetInfo(key)
                for key in ("timeCodesPerSecond", "framesPerSecond")
                if stage.GetRootLayer().pseudoRoot.HasInfo(key)},
        metadata={**metadata(output), "textureHash": shared["textureHash"], "domeHash": shared["domeHash"],
                  **({"variants": ",".join(map(str, variants))} if variants else {})},
        provenance=provenance(n, result),
        variants=lod,
        default_variant=(f"n{n}" if variants and n in variants else None),
        emission={
            # What the dome gives diffuse and specular surfaces, as the renderer reads it.
            "diffuse": source.diffuse if profile.dome_multipliers else 1.0,
            "specular": source.specular if profile.dome_multipliers else 1.0,
            "carried": source.carried,
            "schemas": source.applied_schemas,
            # Only a Gf.ColorSpace name goes on the lights' colours.
            "colorSpace": USD_LABELS.get(COLOR_SPACES.get(color_space[0].lower(), "")),
        },
        extension=os.path.splitext(output)[1].lstrip(".") or "usda",
    )
    save_layer(layer, output)
    if wrapper:
        save_layer(build_wrapper_layer(stage.GetRootLayer(), stage_path, output, wrapper), wrapper)
    if maxscript:
        text = rig_maxscript(
            result.lights,
            metadata=metadata(maxscript),
            up_axis=source.up_axis,
            radius=DEFAULT_RADIUS if radius is None else radius,
            multiplier=multiplier,
        )
        save_text(text, maxscript)
    if json_path:
        height, width = texture.shape
        save_text(
            rig_json(result.lights, metadata=metadata(json_path), up_axis=source.up_axis, texture_size=(width, height)),
            json_path,
        )
    if preview:
        from usdlightcut.writers.preview import DEFAULT_WIDTH, preview_image, preview_png

        width = preview_width or DEFAULT_WIDTH
        picture = preview_image(texture.rgb, result.regions, result.lights, rotation=source.rotation, width=width)
        save_bytes(preview_png(picture), preview)
        if steps:
            for k, path in preview_step_paths(preview):
                regions = sample_regions(table, 2**k, method_named(method).sampler)
                lights = lights_from_regions(
                    texture.rgb, regions, scale=source.radiance_scale,
                    luminance_weights=color_space[1], rotation=source.rotation, angle=angle,
                )
                save_bytes(preview_png(preview_image(texture.rgb, regions, lights, rotation=source.rotation, width=width)), path)

"""
The render check itself: render both scenes, compare the images
===============================================================

:func:`render_check` builds the dome-lit and the rig-lit scene
(:mod:`usdlightcut.render.scene`, :mod:`usdlightcut.render.shapes`),
renders each twice and compares them where geometry is seen.

Images: a pixel is compared where a depth AOV sees geometry. Each image is
the mean of two renders of half the samples with different seeds; half
their difference estimates its noise, so the noise floor of the comparison
is known from the same run.

Result: ``relRMSE = RMS(Y_rig − Y_dome) / RMS(Y_dome)`` over the pixels
(luminance), the noise floor ``√(σ_dome² + σ_rig²) / RMS(Y_dome)``, and
``relRMSEWithoutNoise = √(relRMSE² − floor²)``.

The dome beside the rig's lights (hybrid, add, residual) is the dome as
the composition has it (:attr:`usdlightcut.pipeline.ComposedRig.composed_dome`):
a residual rig's texture and emission, not the source's
(:func:`rig_scene`); :func:`energy_ratio` is the light the rig carries
(its lights' and the kept dome's ∫L dω) over the dome's.

Shared with the cost mode (:mod:`usdlightcut.render.cost`):
:func:`dome_scene`, :func:`rig_scene`, :func:`kept_dome`,
:func:`energy_ratio`, :func:`visible_geometry`, :func:`render_halves`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from time import perf_counter

import numpy as np

from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.geometry import world_up
from usdlightcut.core.projection.latlong import row_solid_angles
from usdlightcut.environment import load_environment
from usdlightcut.errors import BadInputError
from usdlightcut.evaluation import environment_shadow, irradiance_error, lights_shadow
from usdlightcut.pipeline import ComposedRig, compose_rig
from usdlightcut.render.images import write_images
from usdlightcut.render.scene import (
    camera_sensor,
    dome_emitter,
    mitsuba_available,
    emitter_power,
    rig_emitters,
    scene_pair,
)
from usdlightcut.render.shapes import local_to_world, stage_shapes
from usdlightcut.writers.files import check_output
from usdlightcut.writers.preview import require_pillow

__all__ = ["render_check", "checked_request", "dome_scene", "rig_scene", "kept_dome", "energy_ratio", "visible_geometry",
           "render_halves", "MAX_RESOLUTION", "MAX_SPP", "EVALUATOR_POINTS"]

#: Largest image side and sample count (each image is rendered twice).
MAX_RESOLUTION = 1024
MAX_SPP = 1 << 16

#: Ground pixels at most, for the evaluator's shadow case at the render's points.
EVALUATOR_POINTS = 512


def checked_request(resolution: int, spp: int | tuple[int, ...], images: str | None, force: bool) -> None:
    """Mitsuba, the sizes (``spp``: one sample count, or each of several) and the picture's path, checked before any work."""
    problem = mitsuba_available()
    if problem:
        raise BadInputError(problem)
    counts = spp if isinstance(spp, tuple) else (spp,)
    if not (4 <= resolution <= MAX_RESOLUTION and all(2 <= count <= MAX_SPP for count in counts)):
        raise BadInputError(f"the render check takes 4 to {MAX_RESOLUTION} pixels and 2 to {MAX_SPP} samples, "
                            f"got {resolution} pixels and {' and '.join(map(str, counts))} samples")
    if images:
        check_output(images, "png", force=force)
        require_pillow()


def render_check(
    stage_path: str,
    rig_path: str | None = None,
    *,
    dome: str | None = None,
    resolution: int = 64,
    spp: int = 2048,
    profile: str = "usd",
    images: str | None = None,
    force: bool = False,
) -> dict:
    """
    Render the stage lit by its dome and lit by the rig (composed over it
    like :func:`usdlightcut.pipeline.evaluate_rig` does), and compare.

    Parameters
    ----------
    resolution
        Image width and height in pixels.
    spp
        Samples per pixel of each image (two renders of ``spp / 2``).
    profile
        Read the rig and the dome as that renderer does
        (:mod:`usdlightcut.core.profiles`).
    images
        Also write the dome-lit, rig-lit and difference images side by side
        to this PNG (needs Pillow); ``force``: even over a file usdlightcut
        did not write.

    Returns
    -------
    dict
        ``relRMSE``, ``noiseFloor``, ``relRMSEWithoutNoise``, ``meanRatio``
        (rig over dome), ``pixels`` compared, ``lights``, ``emitters``, the
        kept dome (:func:`kept_dome`), ``skipped`` gprims, ``seconds``.
    """
    checked_request(resolution, spp, images, force)
    seconds = {}
    start = perf_counter()
    rig = compose_rig(stage_path, rig_path, dome=dome, profile=profile)
    stage, source, time, lights = rig.stage, rig.source, rig.time, rig.diffuse
    if not lights:
        raise BadInputError(f"{rig.rig_path!r} has no DistantLights that light diffuse surfaces")
    rgb = load_environment(source).texture.rgb
    shapes, skipped, bounds, flat = stage_shapes(stage, time)
    if not shapes:
        raise BadInputError(f"{stage_path!r} has no geometry the render check can draw")
    # multijitter wants a square count per render: two renders of k² samples.
    half = max(1, round(math.sqrt(spp / 2.0))) ** 2
    sensor = camera_sensor(stage, time, bounds, world_up(source.up_axis), resolution, half)
    emitters = rig_emitters(lights)
    lit, kept_rgb = rig_scene(rig, shapes, sensor, emitters, rgb)
    seconds["translate"] = perf_counter() - start

    renders = _render_both(shapes, sensor, flat, dome_scene(rig, shapes, sensor, rgb), lit)
    seconds.update(renders.seconds)
    ground = renders.ground
    report = {
        "stage": stage_path,
        "rig": rig.rig_path,
        "profile": rig.profile.name,
        "resolution": resolution,
        "spp": 2 * half,
        "lights": len(lights),
        "emitters": len(emitters),
        **kept_dome(rig, rgb, kept_rgb),
        **renders.compared(renders.mask),
        # The flat shapes alone: a ground's irradiance, shadows included (the evaluator's shadow case).
        "ground": renders.compared(ground) if ground.any() else None,
        "skipped": skipped,
        "evaluatorAtGroundPixels": _evaluator_at(renders.positions[ground], rig, rgb, kept_rgb, len(bounds))
        if ground.any() else None,
        "seconds": {key: round(value, 3) for key, value in seconds.items()},
    }
    if images:
        write_images(images, renders.dome, renders.rig, renders.mask)
        report["images"] = images
    return report


@dataclass
class _Renders:
    """Both images, their noise, and where the camera sees geometry."""

    dome: np.ndarray  #: the dome-lit image, RGB
    dome_noise: np.ndarray  #: half the difference of its two renders
    rig: np.ndarray  #: the rig-lit image
    rig_noise: np.ndarray
    mask: np.ndarray  #: pixels that see geometry
    ground: np.ndarray  #: pixels that see a flat shape
    positions: np.ndarray  #: the point each pixel sees
    seconds: dict  #: of the dome's renders, the rig's, and the mask

    def compared(self, pixels: np.ndarray) -> dict:
        """relRMSE of the rig's image over the dome's on ``pixels`` (luminance), with the noise floor."""
        y_dome, y_rig = self.dome[pixels] @ BT709_LUMINANCE, self.rig[pixels] @ BT709_LUMINANCE
        reference = float(np.sqrt(np.mean(y_dome**2)))
        if not reference > 0:
            raise BadInputError("the dome lights none of the geometry the camera sees: nothing to compare")
        error = float(np.sqrt(np.mean((y_rig - y_dome) ** 2))) / reference
        floor = float(np.sqrt(np.mean((self.dome_noise[pixels] @ BT709_LUMINANCE) ** 2)
                              + np.mean((self.rig_noise[pixels] @ BT709_LUMINANCE) ** 2))) / reference
        return {
            "pixels": int(pixels.sum()),
            "relRMSE": error,
            "noiseFloor": floor,
            "relRMSEWithoutNoise": math.sqrt(max(error * error - floor * floor, 0.0)),
            "meanRatio": float(y_rig.mean() / y_dome.mean()),
        }


def _render_both(shapes: dict, sensor: dict, flat: set[str], dome_scene: dict, rig_scene: dict) -> _Renders:
    """The shapes each pixel sees (:func:`visible_geometry`), then each scene rendered twice."""
    import mitsuba as mi

    start = perf_counter()
    mask, ground, positions = visible_geometry(shapes, sensor, flat)
    seconds = {}
    dome, dome_noise, seconds["dome render"] = render_halves(mi.load_dict(dome_scene), (1, 2))
    rig, rig_noise, seconds["rig render"] = render_halves(mi.load_dict(rig_scene), (3, 4))
    seconds["mask"] = perf_counter() - start - seconds["dome render"] - seconds["rig render"]
    return _Renders(dome, dome_noise, rig, rig_noise, mask, ground, positions, seconds)


def visible_geometry(shapes: dict, sensor: dict, flat: set[str]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """
    ``(mask, ground, positions)``: the pixels that see geometry, those that
    see a flat shape, and the point each sees (a one-sample AOV render).
    """
    import mitsuba as mi

    integrator = {"type": "aov", "aovs": "si:shape_index,p:position"}
    aov_scene = mi.load_dict({"type": "scene", "integrator": integrator, "sensor": sensor, **shapes})
    # Box filter, one sample: each pixel is the index + 1 of the shape at a point inside it (0: background).
    aovs = np.array(mi.render(aov_scene, spp=1))
    index, positions = np.rint(aovs[..., 0]).astype(int), aovs[..., 1:4].astype(np.float64)
    mask = index > 0
    if not mask.any():
        raise BadInputError("the camera of the render check sees no geometry")
    ground = np.isin(index, [k + 1 for k, shape in enumerate(aov_scene.shapes()) if shape.id() in flat])
    return mask, ground, positions


def render_halves(scene, seeds: tuple[int, int], spp: int | None = None) -> tuple[np.ndarray, np.ndarray, float]:
    """
    A loaded Mitsuba ``scene`` rendered twice with ``seeds`` (at ``spp``
    samples each, default its sampler's): the mean image, half the
    difference (its noise), seconds.
    """
    import mitsuba as mi

    start = perf_counter()
    first = np.array(mi.render(scene, seed=seeds[0], spp=spp or 0), np.float64)[..., :3]
    second = np.array(mi.render(scene, seed=seeds[1], spp=spp or 0), np.float64)[..., :3]
    return (first + second) / 2.0, (first - second) / 2.0, perf_counter() - start


def dome_scene(rig: ComposedRig, shapes: dict, sensor: dict, source_rgb: np.ndarray) -> dict:
    """The dome-lit scene: the source dome (``source_rgb``, its latlong map) at its emission and diffuse multiplier."""
    envmap = dome_emitter(np.maximum(source_rgb, 0.0) * rig.dome_scale.astype(np.float32), rig.source.rotation)
    scene, _ = scene_pair(shapes, sensor, envmap, source_diffuse=rig.source_diffuse, emitters={}, dome_diffuse=0.0)
    return scene


def rig_scene(rig: ComposedRig, shapes: dict, sensor: dict, emitters: dict,
              source_rgb: np.ndarray) -> tuple[dict, np.ndarray | None]:
    """
    The rig-lit scene: the rig's ``emitters`` and, where the dome still
    lights diffuse surfaces, the dome as the composition has it — its
    texture (a residual rig's, else ``source_rgb``, the source's latlong
    map), emission and rotation — at its diffuse share, sampled against
    the lights by its power (:func:`usdlightcut.render.scene.emitter_power`:
    its ∫L dω at that share, against each directional light's E⊥).
    Returns the scene and the kept dome's latlong map (None: none kept).
    """
    kept = rig.composed_dome if rig.dome_diffuse > 0 else None
    rgb = None
    if kept is not None:
        rgb = load_environment(kept).texture.rgb if rig.texture_overridden else source_rgb
    envmap = {}
    if rgb is not None:
        radiance = np.maximum(rgb, 0.0) * rig.composed_dome_scale.astype(np.float32)
        power = emitter_power(radiance=radiance) * rig.dome_diffuse
        envmap = dict(dome_emitter(radiance, kept.rotation), sampling_weight=float(max(power, 1e-12)))
    _, scene = scene_pair(shapes, sensor, envmap, source_diffuse=rig.source_diffuse, emitters=emitters,
                          dome_diffuse=rig.dome_diffuse if rgb is not None else 0.0)
    return scene, rgb


def _integral(rgb: np.ndarray) -> np.ndarray:
    """∫L dω of a latlong map, RGB."""
    height, width = rgb.shape[:2]
    return np.einsum("hwc,h->c", np.asarray(rgb, np.float64), row_solid_angles(height, width))


def kept_dome(rig: ComposedRig, source_rgb: np.ndarray, kept_rgb: np.ndarray | None) -> dict:
    """
    What the rig does with the dome, for a report: ``domeMode``
    (:attr:`usdlightcut.pipeline.ComposedRig.dome_mode`), ``domeTexture``
    (the kept dome's, as authored; None where it no longer lights) and
    ``energyRatio`` (:func:`energy_ratio`).
    """
    texture = rig.composed_dome.texture_asset if rig.composed_dome is not None else None
    return {"domeMode": rig.dome_mode, "domeTexture": texture,
            "energyRatio": energy_ratio(rig, source_rgb, kept_rgb)}


def energy_ratio(rig: ComposedRig, source_rgb: np.ndarray, kept_rgb: np.ndarray | None) -> float | None:
    """
    The light the rig carries onto diffuse surfaces over the dome's, in
    luminance: its lights' ∫L dω (a normalised cone of half-angle σ and
    E⊥ carries E⊥·2/(1 + cos σ)) and the kept dome's (``kept_rgb`` at the
    composed emission and diffuse share), over the source dome's. 1 for a
    residual rig whose keys took exactly what its residual lost; None for
    a dome of no light.
    """
    dome = _integral(np.maximum(source_rgb, 0.0) * rig.dome_scale) @ BT709_LUMINANCE * rig.source_diffuse
    if not dome > 0:
        return None
    carried = sum(float(np.asarray(light.illuminance, np.float64) @ BT709_LUMINANCE)
                  * 2.0 / (1.0 + math.cos(math.radians(min(float(light.angle), 180.0)) / 2.0))
                  for light in rig.diffuse)
    if kept_rgb is not None:
        carried += float(_integral(np.maximum(kept_rgb, 0.0) * rig.composed_dome_scale) @ BT709_LUMINANCE
                         * rig.dome_diffuse)
    return float(carried / dome)


def _evaluator_at(points, rig: ComposedRig, rgb, kept_rgb, solids: int) -> float | None:
    """
    The evaluator's shadow case (:func:`usdlightcut.evaluation.environment_shadow`:
    direct light on the ground, exact visibility past one sphere) at the
    ground points the render sees, where the stage is that case: one Sphere
    and flat ground. None otherwise. The rig's side is its lights and, where
    it keeps the dome (``kept_rgb``, :func:`rig_scene`), that dome's light.
    """
    stage, time, source = rig.stage, rig.time, rig.source
    spheres = [prim for prim in stage.Traverse() if prim.GetTypeName() == "Sphere"]
    if len(spheres) != 1 or solids != 1:  # one sphere, everything else flat
        return None
    matrix = local_to_world(spheres[0], time)
    radius = float(spheres[0].GetAttribute("radius").Get(time) or 1.0)
    radius *= float(np.cbrt(abs(np.linalg.det(matrix[:3, :3]))))
    centre = matrix[:3, 3]
    up = world_up(source.up_axis)
    if np.max(np.abs((points - centre) @ up + radius)) > 1e-3 * radius:
        return None  # the ground is not the plane the sphere rests on
    chosen = points[:: max(1, len(points) // EVALUATOR_POINTS)]
    # Distant light is scale-free: a unit sphere, and the points scaled with it.
    unit = centre + (chosen - centre) / radius
    truth = environment_shadow(rgb, unit, up, centre, scale=rig.dome_scale * rig.source_diffuse,
                               rotation=source.rotation, luminance_weights=BT709_LUMINANCE, cells=1 << 17)
    approximation = lights_shadow(rig.diffuse, unit, up, centre)
    if kept_rgb is not None:
        approximation = approximation + environment_shadow(
            kept_rgb, unit, up, centre, scale=rig.composed_dome_scale * rig.dome_diffuse,
            rotation=rig.composed_dome.rotation, luminance_weights=BT709_LUMINANCE, cells=1 << 17)
    return irradiance_error(truth, approximation, BT709_LUMINANCE)["relRMS"]

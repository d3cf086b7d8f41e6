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
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from time import perf_counter

import numpy as np
from pxr import Usd

from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.geometry import world_up
from usdlightcut.environment import load_environment
from usdlightcut.errors import BadInputError
from usdlightcut.evaluation import environment_shadow, irradiance_error, lights_shadow
from usdlightcut.pipeline import compose_rig
from usdlightcut.render.images import write_images
from usdlightcut.render.scene import (
    camera_sensor,
    dome_emitter,
    mitsuba_available,
    rig_emitters,
    scene_pair,
)
from usdlightcut.render.shapes import local_to_world, stage_shapes
from usdlightcut.writers.files import check_output
from usdlightcut.writers.preview import require_pillow

__all__ = ["render_check", "MAX_RESOLUTION", "MAX_SPP", "EVALUATOR_POINTS"]

#: Largest image side and sample count (each image is rendered twice).
MAX_RESOLUTION = 1024
MAX_SPP = 1 << 16

#: Ground pixels at most, for the evaluator's shadow case at the render's points.
EVALUATOR_POINTS = 512


def _checked_request(resolution: int, spp: int, images: str | None, force: bool) -> None:
    """Mitsuba, the sizes and the picture's path, checked before any work."""
    problem = mitsuba_available()
    if problem:
        raise BadInputError(problem)
    if not (4 <= resolution <= MAX_RESOLUTION and 2 <= spp <= MAX_SPP):
        raise BadInputError(f"the render check takes 4 to {MAX_RESOLUTION} pixels and 2 to {MAX_SPP} samples, "
                            f"got {resolution} and {spp}")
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
        (rig over dome), ``pixels`` compared, ``lights``, ``emitters``,
        ``skipped`` gprims, ``seconds``.
    """
    _checked_request(resolution, spp, images, force)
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
    envmap = dome_emitter(np.maximum(rgb, 0.0) * rig.dome_scale.astype(np.float32), source.rotation)
    emitters = rig_emitters(lights)
    dome_scene, rig_scene = scene_pair(shapes, sensor, envmap, source_diffuse=rig.source_diffuse,
                                       emitters=emitters, dome_diffuse=rig.dome_diffuse)
    seconds["translate"] = perf_counter() - start

    renders = _render_both(shapes, sensor, flat, dome_scene, rig_scene)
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
        **renders.compared(renders.mask),
        # The flat shapes alone: a ground's irradiance, shadows included (the evaluator's shadow case).
        "ground": renders.compared(ground) if ground.any() else None,
        "skipped": skipped,
        "evaluatorAtGroundPixels": _evaluator_at(renders.positions[ground], stage, time, rgb,
                                                 rig.dome_scale * rig.source_diffuse, source, lights, len(bounds))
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
    """The shapes each pixel sees (a one-sample AOV render), then each scene rendered twice."""
    import mitsuba as mi

    start = perf_counter()
    integrator = {"type": "aov", "aovs": "si:shape_index,p:position"}
    aov_scene = mi.load_dict({"type": "scene", "integrator": integrator, "sensor": sensor, **shapes})
    # Box filter, one sample: each pixel is the index + 1 of the shape at a point inside it (0: background).
    aovs = np.array(mi.render(aov_scene, spp=1))
    index, positions = np.rint(aovs[..., 0]).astype(int), aovs[..., 1:4].astype(np.float64)
    mask = index > 0
    if not mask.any():
        raise BadInputError("the camera of the render check sees no geometry")
    ground = np.isin(index, [k + 1 for k, shape in enumerate(aov_scene.shapes()) if shape.id() in flat])
    seconds = {}
    dome, dome_noise, seconds["dome render"] = _render(dome_scene, (1, 2))
    rig, rig_noise, seconds["rig render"] = _render(rig_scene, (3, 4))
    seconds["mask"] = perf_counter() - start - seconds["dome render"] - seconds["rig render"]
    return _Renders(dome, dome_noise, rig, rig_noise, mask, ground, positions, seconds)


def _render(scene_dict: dict, seeds: tuple[int, int]) -> tuple[np.ndarray, np.ndarray, float]:
    """Mean of two renders of half the samples each, their half difference (noise), seconds."""
    import mitsuba as mi

    scene = mi.load_dict(scene_dict)
    start = perf_counter()
    first = np.array(mi.render(scene, seed=seeds[0]), np.float64)[..., :3]
    second = np.array(mi.render(scene, seed=seeds[1]), np.float64)[..., :3]
    return (first + second) / 2.0, (first - second) / 2.0, perf_counter() - start


def _evaluator_at(points, stage: Usd.Stage, time, rgb, scale, source, lights, solids: int) -> float | None:
    """
    The evaluator's shadow case (:func:`usdlightcut.evaluation.environment_shadow`:
    direct light on the ground, exact visibility past one sphere) at the
    ground points the render sees, where the stage is that case: one Sphere
    and flat ground. None otherwise.
    """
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
    truth = environment_shadow(rgb, unit, up, centre, scale=scale, rotation=source.rotation,
                               luminance_weights=BT709_LUMINANCE, cells=1 << 17)
    return irradiance_error(truth, lights_shadow(lights, unit, up, centre), BT709_LUMINANCE)["relRMS"]

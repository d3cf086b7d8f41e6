"""
The Mitsuba scenes of a stage: lit by its dome, lit by its rig
==============================================================

-   :func:`mitsuba_available`: whether Mitsuba 3's ``scalar_rgb`` loads.
-   :func:`envmap_rows`, :func:`dome_emitter`: the dome as an ``envmap``.
-   :func:`rig_emitters`: the rig's lights as ``directional`` emitters.
-   :func:`camera_sensor`: the stage's camera, or one framing the gprims.
-   :func:`scene_pair`: the dome-lit and the rig-lit scene over the same
    shapes, camera and integrator.

The translation:

-   **Dome** → ``envmap``. Mitsuba's latlong uses USD's direction formula
    (u = atan2(x, −z)/2π, v = acos(y)/π) but places row k at v = k/(H−1), the
    first and last rows on the poles, where USD has row j at v = (j + ½)/H;
    the texture is therefore resampled to H + 1 rows at v = k/H (linear in
    v), which puts every texel where USD has it (energy within 0.03 %,
    measured). Its ``to_world`` is the dome's rotation (its parent's and
    pole axis included); the dome's ``intensity·2^exposure·color`` (as the
    profile reads it) is baked into the texels.
-   **DistantLight** → ``directional`` emitters, whose ``irradiance`` is E⊥
    and ``direction`` the way the light travels (−Z of the light). Mitsuba
    has no directional light of finite angle, so a light of angle > 0
    becomes :data:`CONE_SAMPLES` directional lights spread over its cone in
    equal solid angles (:func:`usdlightcut.core.geometry.cone_directions`,
    the evaluator's own cone: 3 rings of 6), together a uniform cone of
    facing irradiance E⊥, as UsdLux normalises it.
-   **Which light a sample takes**: Mitsuba's ``path`` integrator picks one
    emitter per bounce in proportion to its ``sampling_weight``; every
    emitter's is its *power* as PBRT-v4's power light sampler defines it,
    the light it delivers into a sphere around the scene over that sphere's
    cross-section πr² (:func:`emitter_power`): E⊥ for a directional light,
    ∫L dω for an environment (luminance). The rule is the same for the dome
    alone, a rig and keys + residual.
-   **Camera**: the stage's (the RenderSettings' if any, else the first
    Camera), else one framing the gprims that are not flat (a ground plane
    does not set the framing).
-   **Integrator**: ``path``, :data:`MAX_DEPTH` (direct light and one
    bounce), ``hide_emitters`` (the background is 0), ``multijitter``
    sampler.
"""

from __future__ import annotations

import math

import numpy as np
from pxr import Usd, UsdGeom

from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.geometry import cone_directions
from usdlightcut.core.projection.latlong import row_solid_angles
from usdlightcut.core.rig import DistantLight
from usdlightcut.render.shapes import local_to_world

__all__ = ["mitsuba_available", "envmap_rows", "dome_emitter", "emitter_power", "rig_emitters", "camera_sensor",
           "scene_pair", "CONE_SAMPLES", "MAX_DEPTH"]

#: Directional lights per cone light (3 rings of 6 in equal solid angles).
CONE_SAMPLES = 18
#: Path length: camera → surface → surface → light (one bounce of indirect light).
MAX_DEPTH = 3


def mitsuba_available() -> str | None:
    """None if Mitsuba 3 and its ``scalar_rgb`` variant load, else why not (one line)."""
    try:
        import mitsuba

        mitsuba.set_variant("scalar_rgb")
        mitsuba.set_log_level(mitsuba.LogLevel.Error)
    except ImportError:
        return "the render check needs Mitsuba 3: pip install \"usdlightcut[render]\""
    except (AttributeError, ValueError) as error:
        return f"Mitsuba's scalar_rgb variant does not load: {error}"
    return None


def envmap_rows(rgb: np.ndarray) -> np.ndarray:
    """
    A USD latlong map (row j at v = (j + ½)/H) resampled to Mitsuba's
    envmap rows (row k at v = k/H, k = 0 … H), linearly in v; the pole rows
    take the nearest row.

    Examples
    --------
    >>> rgb = np.arange(4.0)[:, None, None] * np.ones((4, 2, 3))
    >>> envmap_rows(rgb)[:, 0, 0].tolist()
    [0.0, 0.5, 1.5, 2.5, 3.0]
    """
    height = rgb.shape[0]
    position = np.clip(np.arange(height + 1) - 0.5, 0.0, height - 1.0)
    low = np.floor(position).astype(int)
    high = np.minimum(low + 1, height - 1)
    t = (position - low)[:, None, None]
    return ((1.0 - t) * rgb[low] + t * rgb[high]).astype(np.float32)


def dome_emitter(radiance: np.ndarray, rotation: np.ndarray) -> dict:
    """An ``envmap`` of the latlong ``radiance`` turned by the dome-to-world ``rotation``."""
    import mitsuba as mi

    to_world = np.eye(4)
    to_world[:3, :3] = rotation
    return {"type": "envmap", "bitmap": mi.Bitmap(envmap_rows(radiance)),
            "to_world": mi.ScalarTransform4f(to_world.tolist())}


def emitter_power(*, irradiance: np.ndarray | None = None, radiance: np.ndarray | None = None) -> float:
    """
    An emitter's sampling weight: the luminance power it delivers into a
    sphere of radius r around the scene, over πr² (PBRT-v4's ``Phi`` of a
    ``DistantLight``, π r² E, and of an ``ImageInfiniteLight``, π r² ∫L dω,
    both divided by π r²): ``irradiance`` E (RGB) of a directional light
    gives E_Y; a latlong ``radiance`` map (H × W × 3) gives its ∫L_Y dω.

    A parallel beam of irradiance E crosses the sphere's disc of πr²: πr²E.
    An environment sends πr²·L(ω)dω from each direction: πr²∫L dω. Selection
    by this power is what PBRT's power sampler does; it weighs a dome by all
    the light it sends, where the irradiance of a surface facing it (∫L dω/4
    for a uniform dome) would count only the quarter one face receives,
    against a directional light's full E⊥.

    Examples
    --------
    >>> emitter_power(irradiance=np.array([2.0, 2.0, 2.0]))
    2.0
    >>> round(emitter_power(radiance=np.ones((8, 16, 3))) / math.pi, 12)  # a uniform dome of L = 1: 4π
    4.0
    """
    if irradiance is not None:
        return float(np.asarray(irradiance, np.float64) @ BT709_LUMINANCE)
    height, width = radiance.shape[:2]
    integral = np.einsum("hwc,h->c", np.asarray(radiance, np.float64), row_solid_angles(height, width))
    return float(integral @ BT709_LUMINANCE)


#: Solid angle (sr) one directional emitter of a cone light stands for at
#: most (about 4° apart): a wide cone's shadow is then a smooth penumbra, as a
#: renderer sampling the cone draws it, not CONE_SAMPLES hard ones. Measured on
#: the courtyard at N = 16 (cones up to 130°, 64 px, 4096 spp): rig-lit image
#: against one of 0.0005 sr, 0.68 % apart with 18 directions a cone, 0.64 %
#: with 0.02 sr, within the noise (0.66 %) with 0.005 sr (2640 emitters).
EMITTER_SOLID_ANGLE = 0.005


def _cone_samples(angle: float, samples: int) -> int:
    """Directions for a cone of ``inputs:angle`` ``angle``: ``samples``, or one per EMITTER_SOLID_ANGLE."""
    solid_angle = 2.0 * math.pi * (1.0 - math.cos(math.radians(min(angle, 180.0)) / 2.0))
    return max(samples, math.ceil(solid_angle / EMITTER_SOLID_ANGLE))


def rig_emitters(lights: list[DistantLight], samples: int = CONE_SAMPLES) -> dict:
    """
    The lights as ``directional`` emitters by key: one for a light of no
    angle, else its cone (:func:`usdlightcut.core.geometry.cone_directions`:
    ``samples`` directions, more for a cone wider than ``samples`` ×
    :data:`EMITTER_SOLID_ANGLE`) in equal solid angles, each of irradiance
    ``E⊥ / Σ_k cos γ_k``. Together they give a facing surface E⊥ (UsdLux's
    ``normalize = true``) and emit ``Σ E⊥ / Σ cos γ = E⊥·2/(1 + cos θ)``, the
    cone's ``∫ L dω`` (the midpoint rule is exact for the rings' cos γ). A
    cone wider than the hemisphere is the hemisphere, as the evaluator's cap
    kernel reads it. Each emitter's sampling weight is its power
    (:func:`emitter_power`): the light's together, its cone's ∫L dω.
    """
    emitters = {}
    for index, light in enumerate(lights):
        half_angle = math.radians(min(float(light.angle), 180.0)) / 2.0
        directions, weights = cone_directions(np.asarray(light.direction, np.float64), half_angle,
                                              _cone_samples(float(light.angle), samples))
        for k, (direction, weight) in enumerate(zip(directions, weights, strict=True)):
            irradiance = weight * np.asarray(light.illuminance, np.float64)
            emitters[f"light{index:05d}_{k:04d}"] = {
                "type": "directional", "direction": (-direction).tolist(),
                "irradiance": {"type": "rgb", "value": irradiance.tolist()},
                "sampling_weight": max(emitter_power(irradiance=irradiance), 1e-12),
            }
    return emitters


def _stage_camera(stage: Usd.Stage) -> Usd.Prim | None:
    """The RenderSettings' camera, else the first Camera, else None."""
    for prim in stage.Traverse():
        if prim.GetTypeName() == "RenderSettings":
            targets = prim.GetRelationship("camera").GetTargets()
            if targets and stage.GetPrimAtPath(targets[0]).IsA(UsdGeom.Camera):
                return stage.GetPrimAtPath(targets[0])
    return next((prim for prim in stage.Traverse() if prim.IsA(UsdGeom.Camera)), None)


def _framing(bounds: list[np.ndarray], up: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """``(origin, forward, up, fov)`` of a camera 45° above the ground in front of ``bounds``."""
    if bounds:
        box = np.array([np.min([b[0] for b in bounds], axis=0), np.max([b[1] for b in bounds], axis=0)])
    else:
        box = np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]])
    centre = box.mean(axis=0)
    radius = max(float(np.linalg.norm(box[1] - box[0])) / 2.0, 1e-3)
    # From the front, a little above: the object and the ground around it.
    front = np.array([0.0, 0.0, 1.0]) if abs(up[2]) < 0.5 else np.array([0.0, -1.0, 0.0])
    view = front + up  # 45° above the ground
    view /= np.linalg.norm(view)
    fov = 40.0
    distance = 1.6 * radius / math.sin(math.radians(fov) / 2.0)
    return centre + distance * view, -view, up, fov


def camera_sensor(stage: Usd.Stage, time, bounds: list[np.ndarray], up: np.ndarray, resolution: int,
                  spp: int) -> dict:
    """The stage's camera, else one framing ``bounds``, as a Mitsuba perspective sensor."""
    import mitsuba as mi

    camera = _stage_camera(stage)
    if camera is not None:
        matrix = local_to_world(camera, time)
        origin = matrix[:3, 3]
        forward = -matrix[:3, 2] / np.linalg.norm(matrix[:3, 2])
        camera_up = matrix[:3, 1] / np.linalg.norm(matrix[:3, 1])
        lens = UsdGeom.Camera(camera)
        aperture = float(lens.GetHorizontalApertureAttr().Get(time) or 20.955)
        focal = float(lens.GetFocalLengthAttr().Get(time) or 50.0)
        fov = math.degrees(2.0 * math.atan(aperture / (2.0 * focal)))
    else:
        origin, forward, camera_up, fov = _framing(bounds, up)
    transform = mi.ScalarTransform4f().look_at(origin=origin.tolist(), target=(origin + forward).tolist(),
                                               up=camera_up.tolist())
    return {
        "type": "perspective", "fov": fov, "fov_axis": "x", "to_world": transform,
        "film": {"type": "hdrfilm", "width": resolution, "height": resolution, "rfilter": {"type": "box"}},
        "sampler": {"type": "multijitter", "sample_count": spp},
    }


def scene_pair(shapes: dict, sensor: dict, dome: dict, *, source_diffuse: float, emitters: dict,
               dome_diffuse: float) -> tuple[dict, dict]:
    """
    ``(dome_scene, rig_scene)``: the shapes under the ``dome`` envmap at its
    diffuse multiplier in the source stage, and under the rig's
    ``emitters`` with what of the dome still lights diffuse surfaces beside
    them (``dome_diffuse``).
    """
    integrator = {"type": "path", "max_depth": MAX_DEPTH, "hide_emitters": True}
    base = {"type": "scene", "integrator": integrator, "sensor": sensor, **shapes}
    dome_scene = dict(base, dome=dict(dome, scale=float(source_diffuse)))
    rig_scene = dict(base, **emitters)
    if dome_diffuse > 0:
        rig_scene["dome"] = dict(dome, scale=float(dome_diffuse))
    return dome_scene, rig_scene

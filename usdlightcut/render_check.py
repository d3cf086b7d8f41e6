"""
Render check: the dome and its rig rendered by an outside renderer, Mitsuba 3
==============================================================================

Our evaluator integrates light in numpy; users judge a rig by rendering it.
:func:`render_check` translates a stage into two Mitsuba 3 scenes — lit by
the dome, and lit by the rig composed over the stage the way a renderer reads
UsdLux — renders both and compares the images (background masked).

The translation (``scalar_rgb``, any CPU; Mitsuba comes with the ``render``
extra, ``pip install "usdlightcut[render]"``):

-   **Dome** → ``envmap``. Mitsuba's latlong uses USD's direction formula
    (u = atan2(x, −z)/2π, v = acos(y)/π) but places row k at v = k/(H−1), the
    first and last rows on the poles, where USD has row j at v = (j + ½)/H;
    the texture is therefore resampled to H + 1 rows at v = k/H (linear in
    v), which puts every texel where USD has it (energy within 0.03 %,
    measured). Its ``to_world`` is the dome's rotation (its parent's and
    pole axis included); the dome's ``intensity·2^exposure·color`` (as the
    profile reads it) is baked into the texels.
-   **DistantLight** → ``directional`` emitters, whose ``irradiance`` is E⊥
    and ``direction`` the way the light travels (−Z of the light). Mitsuba has
    no directional light of finite angle, so a light of angle > 0 becomes
    :data:`CONE_SAMPLES` directional lights spread evenly over its cone (a
    Fibonacci spiral in solid angle), each E⊥·Ω/(K·π sin²θ) — together a
    uniform cone of facing irradiance E⊥, as UsdLux normalises it. (Measured:
    against an exact cone, a far emissive disk, one delta light errs by 2.3 %
    on a soft shadow, 16 by the noise floor, 0.6 %.) Each light is sampled in
    proportion to its luminance.
-   **Geometry**: visible gprims of purpose default/render — Sphere, Cube,
    Cylinder and Cone (tessellated, 64 segments), Plane, Mesh (polygons
    fanned into triangles) — in world space. Every surface is Lambertian of
    albedo 0.5 on both sides: the check is of the light, not the materials.
-   **Camera**: the stage's (the RenderSettings' if any, else the first
    Camera), else one framing the gprims that are not flat (a ground plane
    does not set the framing).

Images: ``path`` integrator, :data:`MAX_DEPTH` (direct light and one bounce),
``hide_emitters`` (the background is 0), ``multijitter`` sampler; a pixel
is compared where a depth AOV sees geometry. Each image is the mean of two
renders of half the samples with different seeds; half their difference
estimates its noise, so the noise floor of the comparison is known from the
same run.

Result: ``relRMSE = RMS(Y_rig − Y_dome) / RMS(Y_dome)`` over the pixels
(luminance), the noise floor ``√(σ_dome² + σ_rig²) / RMS(Y_dome)``, and
``relRMSEWithoutNoise = √(relRMSE² − floor²)``.
"""

from __future__ import annotations

import math
from time import perf_counter

import numpy as np

from usdlightcut.errors import BadInputError

__all__ = ["render_check", "mitsuba_available", "CONE_SAMPLES", "MAX_DEPTH", "envmap_rows"]

#: Largest image side and sample count (each image is rendered twice).
MAX_RESOLUTION = 1024
MAX_SPP = 1 << 16

#: Directional lights per cone light.
CONE_SAMPLES = 16
#: Path length: camera → surface → surface → light (one bounce of indirect light).
MAX_DEPTH = 3
#: The check's luminance weights (Rec.709: Mitsuba's RGB).
_LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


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


def _cone(direction: np.ndarray, illuminance: np.ndarray, angle: float, samples: int):
    """``(directions, irradiances)`` of directional lights making a uniform cone of facing irradiance E⊥."""
    half = math.radians(min(float(angle), 179.0)) / 2.0
    if half <= 0.0 or samples <= 1:
        return direction[None, :], illuminance[None, :]
    k = np.arange(samples)
    # Equal solid angle: cos θ uniform in [cos half, 1], azimuth by the golden angle.
    cos_theta = 1.0 - (k + 0.5) / samples * (1.0 - math.cos(half))
    sin_theta = np.sqrt(np.maximum(0.0, 1.0 - cos_theta**2))
    phi = k * math.pi * (3.0 - math.sqrt(5.0))
    helper = np.array([1.0, 0.0, 0.0]) if abs(direction[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    tangent = np.cross(direction, helper)
    tangent /= np.linalg.norm(tangent)
    bitangent = np.cross(direction, tangent)
    directions = (cos_theta[:, None] * direction + (sin_theta * np.cos(phi))[:, None] * tangent
                  + (sin_theta * np.sin(phi))[:, None] * bitangent)
    solid_angle = 2.0 * math.pi * (1.0 - math.cos(half))
    radiance = illuminance / (math.pi * math.sin(half) ** 2)  # L of the normalised cone
    return directions, np.tile(radiance * solid_angle / samples, (samples, 1))


def _matrix(xformable, time) -> np.ndarray:
    """Local-to-world as a column-vector 4×4 (USD's row-vector matrix, transposed)."""
    return np.array(xformable.ComputeLocalToWorldTransform(time), np.float64).T


def _transformed(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    return points @ matrix[:3, :3].T + matrix[:3, 3]


def _tube(radius_bottom: float, radius_top: float, height: float, axis: str, segments: int = 64):
    """A closed cylinder or cone along ``axis`` centred on the origin, as (points, triangles)."""
    angle = 2.0 * math.pi * np.arange(segments) / segments
    ring = np.stack([np.cos(angle), np.sin(angle)], -1)
    bottom = np.column_stack([radius_bottom * ring, np.full(segments, -height / 2)])
    top = np.column_stack([radius_top * ring, np.full(segments, height / 2)])
    points = np.vstack([bottom, top, [[0, 0, -height / 2], [0, 0, height / 2]]])
    i = np.arange(segments)
    j = (i + 1) % segments
    sides = np.vstack([np.column_stack([i, j, segments + j]), np.column_stack([i, segments + j, segments + i])])
    caps = np.vstack([np.column_stack([np.full(segments, 2 * segments), j, i]),
                      np.column_stack([np.full(segments, 2 * segments + 1), segments + i, segments + j])])
    # Local z is the axis: turn it onto X, Y or Z.
    order = {"X": [2, 0, 1], "Y": [1, 2, 0], "Z": [0, 1, 2]}[axis]
    return points[:, order], np.vstack([sides, caps])


#: Every surface: Lambertian of albedo 0.5, on both sides (a mesh's winding need not be right for the check).
_SURFACE = {"type": "twosided", "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.5, 0.5, 0.5]}}}


def _mesh(name: str, points: np.ndarray, triangles: np.ndarray):
    import mitsuba as mi

    properties = mi.Properties()
    properties["bsdf"] = mi.load_dict(_SURFACE)
    mesh = mi.Mesh(name, len(points), len(triangles), properties, has_vertex_normals=False,
                   has_vertex_texcoords=False)
    parameters = mi.traverse(mesh)
    parameters["vertex_positions"] = np.ascontiguousarray(points, np.float32).ravel()
    parameters["faces"] = np.ascontiguousarray(triangles, np.uint32).ravel()
    parameters.update()
    return mesh


def _shapes(stage, time) -> tuple[dict, list[str], list[np.ndarray], set[str]]:
    """
    Mitsuba shapes of the stage's gprims, what was skipped, the bounds of
    the non-flat ones, and the keys of the flat ones (grounds).
    """
    from pxr import UsdGeom

    shapes, skipped, bounds, flat = {}, [], [], set()
    for index, prim in enumerate(stage.Traverse()):
        if not prim.IsA(UsdGeom.Gprim):
            continue
        imageable = UsdGeom.Imageable(prim)
        if imageable.ComputeVisibility(time) == UsdGeom.Tokens.invisible or imageable.ComputePurpose() not in (
                UsdGeom.Tokens.default_, UsdGeom.Tokens.render):
            continue
        matrix = _matrix(UsdGeom.Xformable(prim), time)
        key = f"shape{index:05d}"
        get = lambda name, fallback: (prim.GetAttribute(name).Get(time)  # noqa: E731
                                      if prim.GetAttribute(name).Get(time) is not None else fallback)
        kind = prim.GetTypeName()
        points = triangles = None
        if kind == "Sphere":
            centre = matrix[:3, 3]
            radius = float(get("radius", 1.0)) * float(np.cbrt(abs(np.linalg.det(matrix[:3, :3]))))
            axes = np.linalg.norm(matrix[:3, :3], axis=0)
            if np.ptp(axes) > 1e-6 * axes.max():  # an ellipsoid: drawn round, of its volume
                skipped.append(f"{prim.GetPath()} (Sphere under a non-uniform scale: drawn as a sphere of its volume)")
            shapes[key] = {"type": "sphere", "center": centre.tolist(), "radius": radius, "bsdf": _SURFACE}
            bounds.append(np.array([centre - radius, centre + radius]))
            continue
        if kind == "Cube":
            half = float(get("size", 2.0)) / 2.0
            corners = np.array([[x, y, z] for x in (-half, half) for y in (-half, half) for z in (-half, half)])
            faces = [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                     [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]]
            points, triangles = corners, np.array(faces)
        elif kind in ("Cylinder", "Cone"):
            radius, height = float(get("radius", 1.0)), float(get("height", 2.0))
            points, triangles = _tube(radius, radius if kind == "Cylinder" else 0.0, height, str(get("axis", "Z")))
        elif kind == "Plane":
            width, length = float(get("width", 2.0)) / 2.0, float(get("length", 2.0)) / 2.0
            axis = str(get("axis", "Z"))
            w, l_ = np.array([-width, width, width, -width]), np.array([-length, -length, length, length])
            zero = np.zeros(4)
            # UsdGeomPlane: width along x (axis Z, Y) or z (axis X), length along y (Z, X) or z (Y).
            points = {"Z": np.column_stack([w, l_, zero]), "Y": np.column_stack([w, zero, l_]),
                      "X": np.column_stack([zero, l_, w])}[axis]
            triangles = np.array([[0, 1, 2], [0, 2, 3]])
        elif kind == "Mesh":
            mesh = UsdGeom.Mesh(prim)
            points = np.array(mesh.GetPointsAttr().Get(time) or [], np.float64).reshape(-1, 3)
            counts = list(mesh.GetFaceVertexCountsAttr().Get(time) or [])
            indices = list(mesh.GetFaceVertexIndicesAttr().Get(time) or [])
            if sum(counts) != len(indices) or (indices and not 0 <= min(indices) <= max(indices) < len(points)):
                raise BadInputError(f"{prim.GetPath()}: faceVertexCounts and faceVertexIndices do not fit its "
                                    f"{len(points)} points")
            fans, start = [], 0
            for count in counts:
                face = indices[start:start + count]
                fans += [[face[0], face[k], face[k + 1]] for k in range(1, count - 1)]
                start += count
            triangles = np.array(fans, np.int64).reshape(-1, 3)
        else:
            skipped.append(f"{prim.GetPath()} ({kind})")
            continue
        if len(points) == 0 or len(triangles) == 0:
            continue
        world = _transformed(points, matrix)
        shapes[key] = _mesh(key, world, triangles)
        box = np.array([world.min(axis=0), world.max(axis=0)])
        if np.min(box[1] - box[0]) > 1e-9 * max(1.0, float(np.max(np.abs(box)))):  # not flat
            bounds.append(box)
        else:
            flat.add(key)
    return shapes, skipped, bounds, flat


def _sensor(stage, time, bounds, up: np.ndarray, resolution: int, spp: int) -> dict:
    """The stage's camera, else one framing ``bounds``, as a Mitsuba perspective sensor."""
    import mitsuba as mi
    from pxr import UsdGeom

    camera = None
    for prim in stage.Traverse():
        if prim.GetTypeName() == "RenderSettings":
            targets = prim.GetRelationship("camera").GetTargets()
            if targets and stage.GetPrimAtPath(targets[0]).IsA(UsdGeom.Camera):
                camera = stage.GetPrimAtPath(targets[0])
                break
    if camera is None:
        camera = next((prim for prim in stage.Traverse() if prim.IsA(UsdGeom.Camera)), None)
    if camera is not None:
        matrix = _matrix(UsdGeom.Xformable(camera), time)
        origin = matrix[:3, 3]
        forward = -matrix[:3, 2] / np.linalg.norm(matrix[:3, 2])
        camera_up = matrix[:3, 1] / np.linalg.norm(matrix[:3, 1])
        lens = UsdGeom.Camera(camera)
        aperture = float(lens.GetHorizontalApertureAttr().Get(time) or 20.955)
        focal = float(lens.GetFocalLengthAttr().Get(time) or 50.0)
        fov = math.degrees(2.0 * math.atan(aperture / (2.0 * focal)))
    else:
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
        origin, forward, camera_up = centre + distance * view, -view, up
    transform = mi.ScalarTransform4f().look_at(origin=origin.tolist(), target=(origin + forward).tolist(),
                                               up=camera_up.tolist())
    return {
        "type": "perspective", "fov": fov, "fov_axis": "x", "to_world": transform,
        "film": {"type": "hdrfilm", "width": resolution, "height": resolution, "rfilter": {"type": "box"}},
        "sampler": {"type": "multijitter", "sample_count": spp},
    }


def _render(scene_dict: dict, seeds: tuple[int, int]) -> tuple[np.ndarray, np.ndarray, float]:
    """Mean of two renders of half the samples each, their half difference (noise), seconds."""
    import mitsuba as mi

    scene = mi.load_dict(scene_dict)
    start = perf_counter()
    first = np.array(mi.render(scene, seed=seeds[0]), np.float64)[..., :3]
    second = np.array(mi.render(scene, seed=seeds[1]), np.float64)[..., :3]
    return (first + second) / 2.0, (first - second) / 2.0, perf_counter() - start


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
        (:mod:`usdlightcut.profiles`).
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
    problem = mitsuba_available()
    if problem:
        raise BadInputError(problem)
    if not (4 <= resolution <= MAX_RESOLUTION and 2 <= spp <= MAX_SPP):
        raise BadInputError(f"the render check takes 4 to {MAX_RESOLUTION} pixels and 2 to {MAX_SPP} samples, "
                            f"got {resolution} and {spp}")
    if images:
        from usdlightcut.writers import check_output
        from usdlightcut.writers.preview import _pillow

        check_output(images, "png", force=force)
        _pillow()
    from usdlightcut.convert import load_environment
    from usdlightcut.pipeline import compose_rig, world_up

    seconds = {}
    start = perf_counter()
    rig = compose_rig(stage_path, rig_path, dome=dome, profile=profile)
    stage, source, time, renderer, lights = rig.stage, rig.source, rig.time, rig.profile, rig.diffuse
    if not lights:
        raise BadInputError(f"{rig.rig_path!r} has no DistantLights that light diffuse surfaces")
    dome_diffuse, source_diffuse = rig.dome_diffuse, rig.source_diffuse
    environment = load_environment(source)
    scale = rig.dome_scale
    texels = envmap_rows(np.maximum(environment.texture.rgb, 0.0) * scale.astype(np.float32))
    shapes, skipped, bounds, flat = _shapes(stage, time)
    if not shapes:
        raise BadInputError(f"{stage_path!r} has no geometry the render check can draw")
    # multijitter wants a square count per render: two renders of k² samples.
    half = max(1, round(math.sqrt(spp / 2.0))) ** 2
    sensor = _sensor(stage, time, bounds, world_up(source.up_axis), resolution, half)
    seconds["translate"] = perf_counter() - start

    import mitsuba as mi

    rotation = np.eye(4)
    rotation[:3, :3] = source.rotation
    envmap = {"type": "envmap", "bitmap": mi.Bitmap(texels), "to_world": mi.ScalarTransform4f(rotation.tolist())}
    integrator = {"type": "path", "max_depth": MAX_DEPTH, "hide_emitters": True}
    base = {"type": "scene", "integrator": integrator, "sensor": sensor, **shapes}
    dome_scene = dict(base, dome=dict(envmap, scale=float(source_diffuse)))
    rig_scene = dict(base)
    emitters = 0
    for index, light in enumerate(lights):
        directions, irradiances = _cone(np.asarray(light.direction, np.float64),
                                        np.asarray(light.illuminance, np.float64), light.angle, CONE_SAMPLES)
        for k, (direction, irradiance) in enumerate(zip(directions, irradiances)):
            rig_scene[f"light{index:05d}_{k:02d}"] = {
                "type": "directional", "direction": (-direction).tolist(),
                "irradiance": {"type": "rgb", "value": irradiance.tolist()},
                "sampling_weight": float(max(irradiance @ _LUMINANCE, 1e-12)),
            }
            emitters += 1
    if dome_diffuse > 0:  # what of the dome still lights diffuse surfaces beside the rig
        rig_scene["dome"] = dict(envmap, scale=float(dome_diffuse))

    start = perf_counter()
    aov_scene = mi.load_dict(dict(base, integrator={"type": "aov", "aovs": "si:shape_index,p:position"}))
    # Box filter, one sample: each pixel is the index + 1 of the shape at a point inside it (0: background).
    aovs = np.array(mi.render(aov_scene, spp=1))
    index, positions = np.rint(aovs[..., 0]).astype(int), aovs[..., 1:4].astype(np.float64)
    mask = index > 0
    if not mask.any():
        raise BadInputError("the camera of the render check sees no geometry")
    ground_indices = [k + 1 for k, shape in enumerate(aov_scene.shapes()) if shape.id() in flat]
    ground = np.isin(index, ground_indices)
    dome_image, dome_noise, seconds["dome render"] = _render(dome_scene, (1, 2))
    rig_image, rig_noise, seconds["rig render"] = _render(rig_scene, (3, 4))
    seconds["mask"] = perf_counter() - start - seconds["dome render"] - seconds["rig render"]

    comparison = _compared(dome_image, rig_image, dome_noise, rig_noise, mask)
    report = {
        "stage": stage_path,
        "rig": rig.rig_path,
        "profile": renderer.name,
        "resolution": resolution,
        "spp": 2 * half,
        "lights": len(lights),
        "emitters": emitters,
        **comparison,
        # The flat shapes alone: a ground's irradiance, shadows included (the evaluator's shadow case).
        "ground": _compared(dome_image, rig_image, dome_noise, rig_noise, ground) if ground.any() else None,
        "skipped": skipped,
        "evaluatorAtGroundPixels": _evaluator_at(positions[ground], stage, time, environment.texture.rgb,
                                                 scale * source_diffuse, source, lights, len(bounds))
        if ground.any() else None,
        "seconds": {key: round(value, 3) for key, value in seconds.items()},
    }
    if images:
        _write_images(images, dome_image, rig_image, mask)
        report["images"] = images
    return report


#: Ground pixels at most, for the evaluator's shadow case at the render's points.
EVALUATOR_POINTS = 512


def _evaluator_at(points, stage, time, rgb, scale, source, lights, solids: int) -> float | None:
    """
    The evaluator's shadow case (:func:`usdlightcut.evaluate.environment_shadow`:
    direct light on the ground, exact visibility past one sphere) at the
    ground points the render sees, where the stage is that case: one Sphere
    and flat ground. None otherwise.
    """
    from pxr import UsdGeom

    from usdlightcut.evaluate import environment_shadow, irradiance_error, lights_shadow
    from usdlightcut.pipeline import world_up

    spheres = [prim for prim in stage.Traverse() if prim.GetTypeName() == "Sphere"]
    if len(spheres) != 1 or solids != 1:  # one sphere, everything else flat
        return None
    matrix = _matrix(UsdGeom.Xformable(spheres[0]), time)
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
                               luminance_weights=_LUMINANCE, cells=1 << 17)
    return irradiance_error(truth, lights_shadow(lights, unit, up, centre), _LUMINANCE)["relRMS"]


def _compared(dome, rig, dome_noise, rig_noise, mask) -> dict:
    """relRMSE of the rig's image over the dome's on ``mask`` (luminance), with the noise floor."""
    y_dome, y_rig = dome[mask] @ _LUMINANCE, rig[mask] @ _LUMINANCE
    reference = float(np.sqrt(np.mean(y_dome**2)))
    if not reference > 0:
        raise BadInputError("the dome lights none of the geometry the camera sees: nothing to compare")
    error = float(np.sqrt(np.mean((y_rig - y_dome) ** 2))) / reference
    floor = float(np.sqrt(np.mean((dome_noise[mask] @ _LUMINANCE) ** 2)
                          + np.mean((rig_noise[mask] @ _LUMINANCE) ** 2))) / reference
    return {
        "pixels": int(mask.sum()),
        "relRMSE": error,
        "noiseFloor": floor,
        "relRMSEWithoutNoise": math.sqrt(max(error * error - floor * floor, 0.0)),
        "meanRatio": float(y_rig.mean() / y_dome.mean()),
    }


def _write_images(path: str, dome: np.ndarray, rig: np.ndarray, mask: np.ndarray) -> None:
    """Dome-lit | rig-lit | |difference| × 10, sRGB-encoded, one exposure for all three."""
    from usdlightcut.writers import save_bytes
    from usdlightcut.writers.preview import _pillow

    image_module = _pillow()[0]
    exposure = 0.5 / max(float(np.mean(dome[mask] @ _LUMINANCE)), 1e-12)
    difference = np.abs(rig - dome) * 10.0

    def encode(linear):
        x = np.clip(linear * exposure, 0.0, 1.0)
        return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)

    gap = np.ones((dome.shape[0], 2, 3))
    picture = np.concatenate([encode(dome), gap, encode(rig), gap, encode(difference)], axis=1)
    from usdlightcut.writers.preview import preview_png

    save_bytes(preview_png(image_module.fromarray((picture * 255.0 + 0.5).astype(np.uint8), "RGB")), path)

"""
The stage's geometry as Mitsuba shapes
======================================

:func:`stage_shapes`: visible gprims of purpose default/render — Sphere,
Cube, Cylinder and Cone (tessellated, 64 segments), Plane, Mesh (polygons
fanned into triangles) — in world space, each from its own builder in
:data:`MESH_BUILDERS` (a Sphere stays Mitsuba's analytic sphere). Every
surface is Lambertian of albedo 0.5 on both sides: the check is of the
light, not the materials.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np
from pxr import Usd, UsdGeom

from usdlightcut.errors import BadInputError

__all__ = ["stage_shapes", "local_to_world", "MESH_BUILDERS", "SURFACE"]

#: Every surface: Lambertian of albedo 0.5, on both sides (a mesh's winding need not be right for the check).
SURFACE = {"type": "twosided", "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.5, 0.5, 0.5]}}}

#: Segments around a tessellated cylinder or cone.
SEGMENTS = 64


def local_to_world(prim: Usd.Prim, time) -> np.ndarray:
    """Local-to-world as a column-vector 4×4 (USD's row-vector matrix, transposed)."""
    return np.array(UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(time), np.float64).T


def _attribute(prim: Usd.Prim, time) -> Callable:
    """``get(name, fallback)``: the attribute's value at ``time``, or the fallback where it has none."""
    def get(name: str, fallback):
        value = prim.GetAttribute(name).Get(time)
        return fallback if value is None else value
    return get


def _tube(radius_bottom: float, radius_top: float, height: float, axis: str, segments: int = SEGMENTS):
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


def _cube_mesh(prim: Usd.Prim, get: Callable, time):
    half = float(get("size", 2.0)) / 2.0
    corners = np.array([[x, y, z] for x in (-half, half) for y in (-half, half) for z in (-half, half)])
    faces = [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
             [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]]
    return corners, np.array(faces)


def _cylinder_mesh(prim: Usd.Prim, get: Callable, time):
    radius = float(get("radius", 1.0))
    return _tube(radius, radius, float(get("height", 2.0)), str(get("axis", "Z")))


def _cone_mesh(prim: Usd.Prim, get: Callable, time):
    return _tube(float(get("radius", 1.0)), 0.0, float(get("height", 2.0)), str(get("axis", "Z")))


def _plane_mesh(prim: Usd.Prim, get: Callable, time):
    width, length = float(get("width", 2.0)) / 2.0, float(get("length", 2.0)) / 2.0
    w, l_ = np.array([-width, width, width, -width]), np.array([-length, -length, length, length])
    zero = np.zeros(4)
    # UsdGeomPlane: width along x (axis Z, Y) or z (axis X), length along y (Z, X) or z (Y).
    points = {"Z": np.column_stack([w, l_, zero]), "Y": np.column_stack([w, zero, l_]),
              "X": np.column_stack([zero, l_, w])}[str(get("axis", "Z"))]
    return points, np.array([[0, 1, 2], [0, 2, 3]])


def _polygon_mesh(prim: Usd.Prim, get: Callable, time):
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
    return points, np.array(fans, np.int64).reshape(-1, 3)


#: Gprim type → ``(prim, get, time) ↦ (points, triangles)`` in the prim's own space.
MESH_BUILDERS = {"Cube": _cube_mesh, "Cylinder": _cylinder_mesh, "Cone": _cone_mesh, "Plane": _plane_mesh,
                 "Mesh": _polygon_mesh}


def _mitsuba_mesh(name: str, points: np.ndarray, triangles: np.ndarray):
    import mitsuba as mi

    properties = mi.Properties()
    properties["bsdf"] = mi.load_dict(SURFACE)
    mesh = mi.Mesh(name, len(points), len(triangles), properties, has_vertex_normals=False,
                   has_vertex_texcoords=False)
    parameters = mi.traverse(mesh)
    parameters["vertex_positions"] = np.ascontiguousarray(points, np.float32).ravel()
    parameters["faces"] = np.ascontiguousarray(triangles, np.uint32).ravel()
    parameters.update()
    return mesh


def _sphere(prim: Usd.Prim, get: Callable, matrix: np.ndarray, skipped: list[str]) -> tuple[dict, np.ndarray]:
    """Mitsuba's sphere of the prim in world space (round, of its volume under a non-uniform scale), its bounds."""
    centre = matrix[:3, 3]
    radius = float(get("radius", 1.0)) * float(np.cbrt(abs(np.linalg.det(matrix[:3, :3]))))
    axes = np.linalg.norm(matrix[:3, :3], axis=0)
    if np.ptp(axes) > 1e-6 * axes.max():  # an ellipsoid: drawn round, of its volume
        skipped.append(f"{prim.GetPath()} (Sphere under a non-uniform scale: drawn as a sphere of its volume)")
    shape = {"type": "sphere", "center": centre.tolist(), "radius": radius, "bsdf": SURFACE}
    return shape, np.array([centre - radius, centre + radius])


def _drawn(prim: Usd.Prim, time) -> bool:
    imageable = UsdGeom.Imageable(prim)
    return (prim.IsA(UsdGeom.Gprim) and imageable.ComputeVisibility(time) != UsdGeom.Tokens.invisible
            and imageable.ComputePurpose() in (UsdGeom.Tokens.default_, UsdGeom.Tokens.render))


def stage_shapes(stage: Usd.Stage, time) -> tuple[dict, list[str], list[np.ndarray], set[str]]:
    """
    Mitsuba shapes of the stage's gprims by key, what was skipped, the
    bounds of the non-flat ones, and the keys of the flat ones (grounds).
    """
    shapes, skipped, bounds, flat = {}, [], [], set()
    for index, prim in enumerate(stage.Traverse()):
        if not _drawn(prim, time):
            continue
        matrix = local_to_world(prim, time)
        key, kind, get = f"shape{index:05d}", prim.GetTypeName(), _attribute(prim, time)
        if kind == "Sphere":
            shapes[key], box = _sphere(prim, get, matrix, skipped)
            bounds.append(box)
            continue
        if kind not in MESH_BUILDERS:
            skipped.append(f"{prim.GetPath()} ({kind})")
            continue
        points, triangles = MESH_BUILDERS[kind](prim, get, time)
        if len(points) == 0 or len(triangles) == 0:
            continue
        world = points @ matrix[:3, :3].T + matrix[:3, 3]
        shapes[key] = _mitsuba_mesh(key, world, triangles)
        box = np.array([world.min(axis=0), world.max(axis=0)])
        if np.min(box[1] - box[0]) > 1e-9 * max(1.0, float(np.max(np.abs(box)))):  # not flat
            bounds.append(box)
        else:
            flat.add(key)
    return shapes, skipped, bounds, flat

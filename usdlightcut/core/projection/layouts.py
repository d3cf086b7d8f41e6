"""
The other environment layouts: angular map, mirrored ball, vertical cross
=========================================================================

UsdLux names these ``inputs:texture:format`` values but gives them no
orientation, and renderers disagree. One convention holds for all three
here: **the image's centre — of the disc, or of the cross's front face —
looks along +Z of the dome frame, as the centre of a latlong map does, and
image up is +Y.** The discs follow Debevec's formulas exactly
(``angmap.cal``: u = ½ + Dx·r, v = ½ + Dy·r, so image right is +X; Blender's
mirror ball agrees): in an *angular map* the angle from the centre grows
linearly with the radius, θ = π·r, and the rim is −Z; a *mirrored ball* is
the image of a mirror sphere seen orthographically from +Z, θ = 2·asin(r),
its rim also −Z. Both are mirror views, as a photographed ball is. The
cross keeps the latlong's handedness (image right of the front face is −X,
as right of a latlong's centre is): it is Debevec's cross turned 180° about
+Y, which a dome rotation undoes. The *vertical cross* (width : height = 3 : 4)
holds +Y on top, +X | +Z | −X across the middle, −Y below and −Z at the
bottom, upside down, each face folding onto its neighbours.

Per layout: ``*_direction(x, y)`` from image coordinates (x right, y up,
in [−1, 1] over the disc's square or per cube face), its inverse, and the
solid angle per unit image area (the Jacobian) — every mapping with its
inverse, as the round-trip tests check.

References
----------
-   Debevec, P. Light Probe Image Gallery, "angular map" and "mirrored ball"
    formats. https://www.pauldebevec.com/Probes/
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "angular_direction",
    "angular_coordinates",
    "angular_density",
    "ball_direction",
    "ball_coordinates",
    "ball_density",
    "CROSS_FACES",
    "cross_face_direction",
    "cross_coordinates",
    "cross_density",
]


def angular_direction(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """
    Direction of the angular-map point (x, y), ``r = hypot(x, y) <= 1``.

    Examples
    --------
    >>> angular_direction(0.0, 0.0).round(12) + 0.0
    array([0., 0., 1.])
    >>> angular_direction(0.5, 0.0).round(12) + 0.0   # 90° to the right: +X
    array([1., 0., 0.])
    """
    x, y = np.broadcast_arrays(np.asarray(x, np.float64), np.asarray(y, np.float64))
    r = np.hypot(x, y)
    theta = np.pi * r
    # sin(θ)/r, with its limit π at the centre.
    scale = np.where(r > 1e-12, np.sin(theta) / np.where(r > 1e-12, r, 1.0), np.pi)
    return np.stack([x * scale, y * scale, np.cos(theta)], axis=-1)


def angular_coordinates(d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The inverse of :func:`angular_direction`."""
    d = np.asarray(d, np.float64)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    r = np.arccos(np.clip(d[..., 2], -1.0, 1.0)) / np.pi
    planar = np.hypot(d[..., 0], d[..., 1])
    scale = np.where(planar > 1e-15, r / np.where(planar > 1e-15, planar, 1.0), 0.0)
    return d[..., 0] * scale, d[..., 1] * scale


def angular_density(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """dω/dA = π·sin(πr)/r (π² at the centre); it integrates to 4π over the disc."""
    r = np.hypot(np.asarray(x, np.float64), np.asarray(y, np.float64))
    return np.where(r > 1e-12, np.pi * np.sin(np.pi * r) / np.where(r > 1e-12, r, 1.0), np.pi**2)


def ball_direction(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """
    Direction reflected at the mirrored-ball point (x, y): the view ray −Z
    reflected about the normal (x, y, √(1 − r²)).

    Examples
    --------
    >>> ball_direction(0.0, 0.0).round(12) + 0.0
    array([0., 0., 1.])
    >>> ball_direction(0.0, np.sqrt(0.5)).round(12) + 0.0  # halfway up: straight up
    array([0., 1., 0.])
    """
    x, y = np.broadcast_arrays(np.asarray(x, np.float64), np.asarray(y, np.float64))
    nz = np.sqrt(np.clip(1.0 - x * x - y * y, 0.0, None))
    return np.stack([2.0 * nz * x, 2.0 * nz * y, 2.0 * nz * nz - 1.0], axis=-1)


def ball_coordinates(d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The inverse of :func:`ball_direction`: the normal halfway to +Z."""
    d = np.asarray(d, np.float64)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    half = d + np.array([0.0, 0.0, 1.0])
    norm = np.linalg.norm(half, axis=-1)
    # −Z has no single point: the whole rim reflects it; take its right end.
    safe = np.where(norm > 1e-12, norm, 1.0)
    x = np.where(norm > 1e-12, half[..., 0] / safe, 1.0)
    y = np.where(norm > 1e-12, half[..., 1] / safe, 0.0)
    return x, y


def ball_density(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """dω/dA = 4 everywhere on the disc (θ = 2·asin r): 4π over the disc."""
    return np.full(np.broadcast(np.asarray(x), np.asarray(y)).shape, 4.0)


#: Faces of the vertical cross: name → (column, row) of the 3×4 grid. Image
#: right is −X, so the face left of the front (+Z) is +X.
CROSS_FACES = {
    "+Y": (1, 0),
    "+X": (0, 1),
    "+Z": (1, 1),
    "-X": (2, 1),
    "-Y": (1, 2),
    "-Z": (1, 3),
}


def cross_face_direction(face: str, s: np.ndarray, t: np.ndarray) -> np.ndarray:
    """
    Direction (not normalised) of point (s right, t up, in [−1, 1]) of a
    cross face; neighbouring faces agree along their shared edges.

    Examples
    --------
    >>> cross_face_direction("+Z", 0.0, 0.0).tolist()
    [-0.0, 0.0, 1.0]
    >>> # The front's right edge is the left edge of −X.
    >>> cross_face_direction("+Z", 1.0, 0.3).tolist() == cross_face_direction("-X", -1.0, 0.3).tolist()
    True
    """
    s, t = np.broadcast_arrays(np.asarray(s, np.float64), np.asarray(t, np.float64))
    one = np.ones_like(s)
    faces = {
        "+Y": (-s, one, -t),
        "+X": (one, t, s),
        "+Z": (-s, t, one),
        "-X": (-one, t, -s),
        "-Y": (-s, -one, t),
        "-Z": (-s, -t, -one),  # below −Y, upside down
    }
    return np.stack(faces[face], axis=-1)


def cross_coordinates(d: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """
    The inverse of :func:`cross_face_direction`: (face index in
    :data:`CROSS_FACES` order, s, t).
    """
    d = np.asarray(d, np.float64)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
    names = list(CROSS_FACES)
    face = np.zeros(d.shape[:-1], dtype=int)
    s = np.zeros(d.shape[:-1])
    t = np.zeros(d.shape[:-1])
    major_x = (ax >= ay) & (ax >= az)
    major_y = ~major_x & (ay >= az)
    major_z = ~major_x & ~major_y
    with np.errstate(divide="ignore", invalid="ignore"):
        for name, mask, sv, tv in (
            ("+X", major_x & (x > 0), z / ax, y / ax),
            ("-X", major_x & (x <= 0), -z / ax, y / ax),
            ("+Y", major_y & (y > 0), -x / ay, -z / ay),
            ("-Y", major_y & (y <= 0), -x / ay, z / ay),
            ("+Z", major_z & (z > 0), -x / az, y / az),
            ("-Z", major_z & (z <= 0), -x / az, -y / az),
        ):
            face[mask] = names.index(name)
            s[mask] = sv[mask]
            t[mask] = tv[mask]
    return face, s, t


def cross_density(s: np.ndarray, t: np.ndarray) -> np.ndarray:
    """dω/dA = (1 + s² + t²)^(−3/2) on a face of half-width 1: 4π over the six faces."""
    s, t = np.asarray(s, np.float64), np.asarray(t, np.float64)
    return (1.0 + s * s + t * t) ** -1.5

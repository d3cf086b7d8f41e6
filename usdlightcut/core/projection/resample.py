"""
Resampling any layout onto a latlong grid, energy preserved
===========================================================

-   :data:`LAYOUTS`: the ``inputs:texture:format`` values handled.
-   :func:`detect_layout`: what ``automatic`` means for a texture.
-   :func:`latlong_shape`: the latlong grid chosen for a source.
-   :func:`to_latlong`: the resampling.

The median cut runs on a latlong grid. Every source texel is split into
``supersample²`` sub-texels; each carries its radiance times its own solid
angle (the layout's Jacobian, :mod:`usdlightcut.core.projection.layouts`, times
its area) into the latlong texel its direction falls in; the latlong
radiance is that energy over the latlong texel's exact solid angle. So the
resampled map holds exactly the energy ∫ L dω of the source (to the
sub-texel quadrature of its Jacobian), wherever its texels land, and the
masked-out parts of a source (outside the disc, the cross's empty cells)
stay at zero. The latlong grid is chosen so that its texels are no larger
than the source's largest ones: a small sun is not smeared.
"""

from __future__ import annotations

import numpy as np

from usdlightcut.core.projection import layouts
from usdlightcut.core.projection.latlong import direction_to_uv, row_solid_angles

__all__ = ["LAYOUTS", "detect_layout", "latlong_shape", "to_latlong", "SUPERSAMPLE"]

LAYOUTS = ("latlong", "angular", "mirroredBall", "cubeMapVerticalCross")

#: Sub-texels per source texel side.
SUPERSAMPLE = 4


def detect_layout(height: int, width: int, envmap: str | None = None) -> tuple[str, str]:
    """
    ``automatic``: the EXR ``envmap`` header if it says latlong, else the
    aspect ratio (2:1 latlong, 1:1 angular map — Debevec's light probe
    format; a mirrored ball must be named —, 3:4 vertical cross), else
    latlong. Returns the layout and why.

    Examples
    --------
    >>> detect_layout(512, 1024), detect_layout(600, 600), detect_layout(1024, 768, None)
    (('latlong', 'aspect ratio 2:1'), ('angular', 'aspect ratio 1:1'), ('cubeMapVerticalCross', 'aspect ratio 3:4'))
    """
    if envmap == "latlong":
        return "latlong", "EXR envmap header"
    if width == 2 * height:
        return "latlong", "aspect ratio 2:1"
    if width == height:
        return "angular", "aspect ratio 1:1"
    if 4 * width == 3 * height:
        return "cubeMapVerticalCross", "aspect ratio 3:4"
    return "latlong", "default"


def latlong_shape(layout: str, height: int, width: int) -> tuple[int, int]:
    """
    The latlong grid ``(H, W)`` for a source: texels no larger than the
    source's largest (the centre of a disc: π²·(2/D)² for an angular map,
    4·(2/D)² for a ball; a face centre (2/F)² for a cross).

    Examples
    --------
    >>> latlong_shape("angular", 256, 256), latlong_shape("cubeMapVerticalCross", 512, 384)
    ((256, 512), (256, 512))
    """
    if layout in ("angular", "mirroredBall"):
        return height, 2 * height
    if layout == "cubeMapVerticalCross":
        face = width // 3
        return 2 * face, 4 * face
    return height, width


def _check_shape(layout: str, height: int, width: int) -> None:
    if layout in ("angular", "mirroredBall") and height != width:
        raise ValueError(f"a {layout} texture is square, not {width}x{height}")
    if layout == "cubeMapVerticalCross" and (4 * width != 3 * height or width % 3):
        raise ValueError(f"a vertical cross is 3 faces wide and 4 high, not {width}x{height}")


def _samples(layout: str, height: int, width: int, rows: slice, supersample: int):
    """Directions, solid angles and source texel indices of the sub-texels of ``rows``."""
    s = supersample
    offsets = (np.arange(s) + 0.5) / s
    j = np.arange(rows.start, rows.stop)
    i = np.arange(width)
    # Sub-texel centres in pixel units: (rows·s) × (width·s).
    py = (j[:, None] + offsets[None, :]).reshape(-1)
    px = (i[:, None] + offsets[None, :]).reshape(-1)
    py, px = np.meshgrid(py, px, indexing="ij")
    texel = (py.astype(int) * width + px.astype(int)).reshape(-1)
    if layout in ("angular", "mirroredBall"):
        x = px / width * 2.0 - 1.0
        y = 1.0 - py / height * 2.0
        area = (2.0 / width) * (2.0 / height) / (s * s)
        inside = (x * x + y * y) <= 1.0
        if layout == "angular":
            d, density = layouts.angular_direction(x, y), layouts.angular_density(x, y)
        else:
            d, density = layouts.ball_direction(x, y), layouts.ball_density(x, y)
        omega = np.where(inside, density * area, 0.0)
        return d.reshape(-1, 3), omega.reshape(-1), texel
    face_size = width // 3
    column, row = (px // face_size).astype(int), (py // face_size).astype(int)
    s_coord = (px - column * face_size) / face_size * 2.0 - 1.0
    t_coord = 1.0 - (py - row * face_size) / face_size * 2.0
    d = np.zeros(px.shape + (3,))
    omega = np.zeros(px.shape)
    area = (2.0 / face_size) ** 2 / (s * s)
    for name, (c, r) in layouts.CROSS_FACES.items():
        mask = (column == c) & (row == r)
        if mask.any():
            d[mask] = layouts.cross_face_direction(name, s_coord[mask], t_coord[mask])
            omega[mask] = layouts.cross_density(s_coord[mask], t_coord[mask]) * area
    d[omega == 0] = (0.0, 0.0, 1.0)  # empty cells: any direction, no energy
    return d.reshape(-1, 3), omega.reshape(-1), texel


def to_latlong(rgb: np.ndarray, layout: str, *, supersample: int = SUPERSAMPLE) -> np.ndarray:
    """
    The ``(H, W, 3)`` float32 latlong map holding the energy of ``rgb``.

    Parameters
    ----------
    rgb
        The source texture, ``(h, w, 3)``.
    layout
        One of :data:`LAYOUTS`; ``latlong`` returns ``rgb`` as it is.
    supersample
        Sub-texels per source texel side.

    Raises
    ------
    ValueError
        A texture whose size does not fit its layout.
    """
    if layout == "latlong":
        return rgb
    if layout not in LAYOUTS:
        raise ValueError(f"unknown layout {layout!r}; one of {', '.join(LAYOUTS)}")
    height, width = rgb.shape[:2]
    _check_shape(layout, height, width)
    out_h, out_w = latlong_shape(layout, height, width)
    energy = np.zeros((3, out_h * out_w))
    flat = np.asarray(rgb, np.float32).reshape(-1, 3)
    step = max(1, (1 << 18) // (width * supersample * supersample))
    for start in range(0, height, step):
        d, omega, texel = _samples(layout, height, width, slice(start, min(height, start + step)), supersample)
        keep = omega > 0
        d, omega, texel = d[keep], omega[keep], texel[keep]
        u, v = direction_to_uv(d)
        bins = np.minimum((v * out_h).astype(int), out_h - 1) * out_w + np.minimum((u * out_w).astype(int), out_w - 1)
        radiance = flat[texel].astype(np.float64)
        for c in range(3):
            energy[c] += np.bincount(bins, weights=radiance[:, c] * omega, minlength=out_h * out_w)
    solid_angle = np.repeat(row_solid_angles(out_h, out_w), out_w)
    return (energy / solid_angle).T.reshape(out_h, out_w, 3).astype(np.float32)


def source_energy(rgb: np.ndarray, layout: str, *, supersample: int = SUPERSAMPLE) -> np.ndarray:
    """∫ L dω of a source texture in its own layout (RGB), by the same quadrature."""
    height, width = rgb.shape[:2]
    total = np.zeros(3)
    flat = np.asarray(rgb, np.float64).reshape(-1, 3)
    if layout == "latlong":
        return (rgb.astype(np.float64) * row_solid_angles(height, width)[:, None, None]).sum(axis=(0, 1))
    step = max(1, (1 << 18) // (width * supersample * supersample))
    for start in range(0, height, step):
        _, omega, texel = _samples(layout, height, width, slice(start, min(height, start + step)), supersample)
        total += omega @ flat[texel]
    return total

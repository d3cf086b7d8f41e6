"""
Latitude-longitude projection of the sphere of directions
=========================================================

The mapping between latlong texels and directions in the dome's local frame,
as OpenEXR's ``ImfEnvmap.h`` defines it and UsdLux adopts it, and the exact
solid angle of each texel row:

-   :func:`uv_to_direction` / :func:`direction_to_uv`
-   :func:`texel_directions`
-   :func:`row_solid_angles`
-   :func:`row_polar_edges`

In the dome's local frame, with u from the left edge and v from the top row::

    d(u, v) = (sin(2πu)·sin(πv), cos(πv), −cos(2πu)·sin(πv))

The image centre looks along +Z, u = 0.25 along +X, the top row is +Y and the
left/right seam is −Z.

References
----------
-   OpenEXR, ``ImfEnvmap.h``: ``LatLongMap::direction`` and
    ``LatLongMap::latLong``.
-   Pixar, UsdLux ``DomeLight`` schema, ``inputs:texture:format``.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "uv_to_direction",
    "direction_to_uv",
    "texel_directions",
    "row_solid_angles",
    "row_polar_edges",
    "column_azimuths",
    "row_polar_centres",
    "block_sums",
    "row_block_sums",
    "coarser_block_sums",
]


def uv_to_direction(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """
    Map latlong texture coordinates to unit directions in the dome frame.

    Parameters
    ----------
    u, v
        Texture coordinates in [0, 1]; u from the left edge, v from the top
        row. Broadcast against each other.

    Returns
    -------
    numpy.ndarray
        Unit directions, shape ``broadcast(u, v).shape + (3,)``.

    Examples
    --------
    >>> uv_to_direction(0.5, 0.5).round(12) + 0.0
    array([0., 0., 1.])
    >>> uv_to_direction(0.25, 0.5).round(12) + 0.0
    array([1., 0., 0.])
    >>> uv_to_direction(0.0, 0.0).round(12) + 0.0
    array([0., 1., 0.])
    """
    u = np.asarray(u, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    phi = 2.0 * np.pi * u
    theta = np.pi * v
    sin_theta = np.sin(theta)
    return np.stack(
        np.broadcast_arrays(
            np.sin(phi) * sin_theta, np.cos(theta), -np.cos(phi) * sin_theta
        ),
        axis=-1,
    )


def direction_to_uv(d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    Map directions in the dome frame to latlong texture coordinates.

    The inverse of :func:`uv_to_direction`; ``d`` need not be normalised.

    Parameters
    ----------
    d
        Directions, shape ``(..., 3)``, non-zero.

    Returns
    -------
    tuple
        ``(u, v)`` with u in [0, 1) and v in [0, 1].

    Examples
    --------
    >>> u, v = direction_to_uv([1.0, 0.0, 0.0])
    >>> float(u), float(v)
    (0.25, 0.5)
    """
    d = np.asarray(d, dtype=np.float64)
    norm = np.linalg.norm(d, axis=-1)
    cos_theta = np.clip(d[..., 1] / norm, -1.0, 1.0)
    u = np.mod(0.5 - np.arctan2(d[..., 0], d[..., 2]) / (2.0 * np.pi), 1.0)
    # mod can return exactly 1.0 for a tiny negative argument.
    u = np.where(u >= 1.0, 0.0, u)
    v = np.arccos(cos_theta) / np.pi
    return u, v


def column_azimuths(width: int) -> np.ndarray:
    """Azimuth φ = 2π·u of each texel column centre, shape ``(width,)``."""
    return 2.0 * np.pi * (np.arange(width, dtype=np.float64) + 0.5) / width


def row_polar_centres(height: int) -> np.ndarray:
    """Polar angle θ = π·v of each texel row centre, shape ``(height,)``."""
    return np.pi * (np.arange(height, dtype=np.float64) + 0.5) / height


def row_polar_edges(height: int) -> np.ndarray:
    """Polar angle of each row boundary, θ_j = π·j/H, shape ``(height+1,)``."""
    return np.pi * np.arange(height + 1, dtype=np.float64) / height


def row_solid_angles(height: int, width: int) -> np.ndarray:
    """
    Exact solid angle of one texel in each row.

    A texel of row j spans θ ∈ [πj/H, π(j+1)/H] and Δφ = 2π/W, so::

        Δω_j = (2π/W) · (cos(πj/H) − cos(π(j+1)/H))

    The sum over the whole image is 4π up to rounding. The difference of
    cosines is evaluated as ``2·sin(θ_c)·sin(Δθ/2)`` so that the polar rows
    keep full relative precision.

    Parameters
    ----------
    height, width
        Texture size in texels.

    Returns
    -------
    numpy.ndarray
        Shape ``(height,)``, steradians per texel.

    Examples
    --------
    >>> float(row_solid_angles(256, 512).sum() * 512 / (4 * np.pi))
    1.0
    """
    theta_centre = row_polar_centres(height)
    half_step = 0.5 * np.pi / height
    return (2.0 * np.pi / width) * 2.0 * np.sin(theta_centre) * np.sin(half_step)


def texel_directions(height: int, width: int) -> np.ndarray:
    """
    Direction of every texel centre, shape ``(height, width, 3)``.

    Examples
    --------
    >>> texel_directions(2, 4)[1, 2].round(6) + 0.0
    array([-0.5     , -0.707107,  0.5     ])
    """
    v = (np.arange(height, dtype=np.float64) + 0.5) / height
    u = (np.arange(width, dtype=np.float64) + 0.5) / width
    return uv_to_direction(u[None, :], v[:, None])


def coarser_block_sums(energy: np.ndarray, moment: np.ndarray, rows: int, columns: int):
    """
    The :func:`block_sums` of blocks twice as large, from those of a
    ``rows × columns`` grid of blocks (a 2×2 group of blocks covers the same
    texels as one block of twice the side; a missing half at the edge is
    empty). Returns ``(energy, moment, rows, columns)`` of the coarser grid.

    Examples
    --------
    >>> rgb, dw = np.random.default_rng(1).random((10, 22, 3)), row_solid_angles(10, 22)
    >>> fine = block_sums(rgb, dw, 2)
    >>> energy, moment, rows, columns = coarser_block_sums(*fine, 5, 11)
    >>> coarse = block_sums(rgb, dw, 4)
    >>> (rows, columns), bool(np.allclose(energy, coarse[0])), bool(np.allclose(moment, coarse[1]))
    ((3, 6), True, True)
    """
    channels = energy.shape[1]
    rows2, columns2 = -(-rows // 2), -(-columns // 2)
    pad = ((0, 2 * rows2 - rows), (0, 2 * columns2 - columns))
    e = np.pad(energy.reshape(rows, columns, channels), pad + ((0, 0),))
    m = np.pad(moment.reshape(rows, columns, channels, 3), pad + ((0, 0), (0, 0)))
    e = e.reshape(rows2, 2, columns2, 2, channels).sum(axis=(1, 3))
    m = m.reshape(rows2, 2, columns2, 2, channels, 3).sum(axis=(1, 3))
    return e.reshape(rows2 * columns2, channels), m.reshape(rows2 * columns2, channels, 3), rows2, columns2


def block_sums(rgb: np.ndarray, row_weights: np.ndarray, block: int, *,
               batched: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """
    Energy ``Σ e`` and vector irradiance ``Σ e·d`` of every ``block×block``
    group of texels of a latlong map, with texel energy
    ``e = rgb · row_weights[row]`` per channel: shapes ``(B, channels)`` and
    ``(B, channels, 3)``, blocks in row-major order; edge blocks may be
    smaller.

    A latlong direction ``(sin θ sin φ, cos θ, −sin θ cos φ)`` is a row
    factor times a column factor, and within a block of columns starting at
    φ₀, ``sin(φ₀ + δ) = sin φ₀ cos δ + cos φ₀ sin δ`` (likewise cos) with the
    same offsets δ in every block; so one matrix product with a fixed
    ``(block, 3)`` basis reduces the columns (in the texture's own float
    type: a block's 16 texels lose nothing that matters), a small one the
    rows: O(W·H).

    ``batched``: the rows summed by one batched product instead
    (:func:`_rows_by_product`, 4× faster at 4096×2048; the same sums to
    ~5e-16, rounded otherwise). The evaluator's truths use it; the fit's
    targets and the keys keep the rounding the committed rigs were made with.

    Examples
    --------
    A constant map as one block has no net direction; a texel's moment
    is its energy times its direction:

    >>> from usdlightcut.core.projection.latlong import row_solid_angles, texel_directions
    >>> rgb, dw = np.ones((16, 32, 1)), row_solid_angles(16, 32)
    >>> energy, moment = block_sums(rgb, dw, 32)
    >>> bool(np.isclose(energy[0, 0], 4 * np.pi)), bool(np.allclose(moment, 0))
    (True, True)
    >>> energy, moment = block_sums(rgb, dw, 1, batched=True)
    >>> bool(np.allclose(moment[:, 0], (dw[:, None, None] * texel_directions(16, 32)).reshape(-1, 3)))
    True
    """
    if rgb.dtype not in (np.float32, np.float64):  # integers would truncate the basis, float16 overflow
        rgb = rgb.astype(np.float32)
    height, width, channels = rgb.shape
    rows, columns = -(-height // block), -(-width // block)
    pad = columns * block - width
    if pad:
        rgb = np.pad(rgb, ((0, 0), (0, pad), (0, 0)))
    offset = (2.0 * np.pi / width) * np.arange(block)
    basis = np.stack([np.ones(block), np.cos(offset), np.sin(offset)], axis=1).astype(rgb.dtype)
    # Σ over the block with [1, cos δ, sin δ], every channel at once: the texels of a block row are
    # contiguous, so one matrix product (H·columns, block·channels) @ (block·channels, channels·3) with
    # the basis spread over the channels does it (a BLAS product, not millions of tiny ones).
    spread = np.zeros((block, channels, channels, 3), rgb.dtype)
    for channel in range(channels):
        spread[:, channel, channel, :] = basis
    reduced = (np.ascontiguousarray(rgb).reshape(height * columns, block * channels)
               @ spread.reshape(block * channels, channels * 3)).reshape(height, columns, channels, 3)
    start = column_azimuths(width)[::block][:columns]
    sin0, cos0 = np.sin(start)[None, :, None], np.cos(start)[None, :, None]
    if batched:
        energy, x, y, z = _rows_by_product(reduced, np.asarray(row_weights, np.float64), block, sin0, cos0)
        return energy.reshape(rows * columns, channels), np.stack([x, y, z], axis=-1).reshape(rows * columns,
                                                                                            channels, 3)
    # float32 × float64 is float64: the same products as converting first, in one pass.
    reduced = np.multiply(reduced, np.asarray(row_weights, np.float64)[:, None, None, None])
    plain = reduced[..., 0]
    sines = sin0 * reduced[..., 1] + cos0 * reduced[..., 2]  # Σ e sin φ
    cosines = cos0 * reduced[..., 1] - sin0 * reduced[..., 2]  # Σ e cos φ
    theta = row_polar_centres(height)

    def by_rows(values: np.ndarray, weights: np.ndarray) -> np.ndarray:
        return row_block_sums(values * weights[:, None, None], block)

    x = by_rows(sines, np.sin(theta))
    y = by_rows(plain, np.cos(theta))
    z = -by_rows(cosines, np.sin(theta))
    energy = by_rows(plain, np.ones(height)).reshape(rows * columns, channels)
    return energy, np.stack([x, y, z], axis=-1).reshape(rows * columns, channels, 3)


#: The most rows after a block's first that :func:`row_block_sums` adds as one leaf of numpy's pairwise sum.
_PAIRWISE_LEAF = 128

#: What numpy's pairwise sum of a block's rows after the first starts from: −0.0 (the exact identity, which keeps
#: the sum of −0.0s negative) in numpy 2, as a two-row reduceat of −0.0s tells.
_TAIL_START = -0.0 if np.signbit(np.add.reduceat(np.full((2, 1), -0.0), [0], axis=0)[0, 0]) else 0.0


def row_block_sums(values: np.ndarray, block: int) -> np.ndarray:
    """
    ``np.add.reduceat(values, range(0, len(values), block), axis=0)``: the
    sums of each ``block`` rows, bit for bit, in numpy's own order (a
    block's first row, plus the pairwise sum of the others: from 0 below 8
    rows, else in 8 running sums added as a tree), by whole-array adds of a
    row of blocks at a time: 5–15× faster than reduceat along the rows,
    which steps through memory a row at a time.

    >>> values = np.random.default_rng(0).random((37, 5, 3)) * 10.0 ** np.arange(3)
    >>> all(np.array_equal(row_block_sums(values, b), np.add.reduceat(values, np.arange(0, 37, b), axis=0))
    ...     for b in (1, 2, 4, 8, 9, 16, 32, 64))
    True
    """
    height = len(values)
    whole = height - height % block
    if block == 1 or block - 1 > _PAIRWISE_LEAF or whole == 0:
        return np.add.reduceat(values, np.arange(0, height, block), axis=0)
    blocks = values[:whole].reshape(whole // block, block, *values.shape[1:])
    rest = blocks[:, 1:]
    count = block - 1
    if count < 8:
        tail = np.full_like(blocks[:, 0], _TAIL_START)
        for row in range(count):
            tail += rest[:, row]
    else:
        running = [rest[:, j].copy() for j in range(8)]
        for start in range(8, count - count % 8, 8):
            for j in range(8):
                running[j] += rest[:, start + j]
        tail = ((running[0] + running[1]) + (running[2] + running[3])) + \
            ((running[4] + running[5]) + (running[6] + running[7]))
        for row in range(count - count % 8, count):
            tail += rest[:, row]
    sums = blocks[:, 0] + tail
    if whole < height:  # a last, shorter block: its own reduceat (each block's sum is its own)
        sums = np.concatenate([sums, np.add.reduceat(values[whole:], [0], axis=0)])
    return sums


def _rows_by_product(reduced: np.ndarray, row_weights: np.ndarray, block: int, sin0: np.ndarray,
                     cos0: np.ndarray) -> tuple[np.ndarray, ...]:
    """
    :func:`block_sums`' rows, from its column sums ``reduced`` ``(H, columns,
    channels, 3)``: energy and the moment's x, y, z per block ``(rows,
    columns, channels)``. The row factors (Δω, Δω cos θ, Δω sin θ) weigh the
    rows of each block in one batched product, in float64; the column
    factors sin φ₀, cos φ₀ apply after the rows' sum (a linear map): the
    full-size arrays are touched once.
    """
    height, columns, channels = reduced.shape[:3]
    rows = -(-height // block)
    flat = reduced.astype(np.float64).reshape(height, columns * channels * 3)
    theta = row_polar_centres(height)
    factors = np.stack([row_weights, row_weights * np.cos(theta), row_weights * np.sin(theta)])
    short = rows * block - height  # a last, shorter block of rows: zero rows of no weight
    if short:
        factors, flat = np.pad(factors, ((0, 0), (0, short))), np.pad(flat, ((0, short), (0, 0)))
    summed = np.matmul(factors.reshape(3, rows, block).transpose(1, 0, 2), flat.reshape(rows, block, -1))
    summed = summed.reshape(rows, 3, columns, channels, 3)  # (row block, factor, column block, channel, basis)
    along_cos, along_sin = summed[:, 2, ..., 1], summed[:, 2, ..., 2]  # Σ e sin θ cos δ, Σ e sin θ sin δ
    x = sin0 * along_cos + cos0 * along_sin  # Σ e sin θ sin(φ₀ + δ)
    z = sin0 * along_sin - cos0 * along_cos  # −Σ e sin θ cos(φ₀ + δ)
    return summed[:, 0, ..., 0], x, summed[:, 1, ..., 0], z

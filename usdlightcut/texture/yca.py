"""
Luminance/chroma EXR images (``Y``, ``RY``, ``BY``) back to RGB
==============================================================

OpenEXR stores some images as luminance and chroma (``ImfRgbaYca.h``):

    Y = yw · (R, G, B),   RY = (R − Y) / Y,   BY = (B − Y) / Y

with the RGB → Y weights ``yw`` of the file's chromaticities (the Y row of
its RGB → XYZ matrix, normalised to sum 1; Rec.709 without the attribute),
the chroma usually subsampled 2 × 2. Read as OpenEXR's ``RgbaInputFile``
reads it: the chroma reconstructed at full resolution (the even texels keep
their samples, the odd ones get OpenEXR's 14-tap half-band filter, first
along rows, then along columns; beyond the image the end samples repeat),
then

    R = (RY + 1) · Y,   B = (BY + 1) · Y,   G = (Y − yw_R R − yw_B B) / yw_G

and the saturation of a texel far above its neighbours' lowered as
OpenEXR's ``fixSaturation`` does (its luminance kept). The rows beyond the
image that ``fixSaturation`` looks at are the ones ``RgbaInputFile`` makes:
above the first row, its luminance with the chroma filtered there; below the
last, the last row with chroma samples. Full-resolution chroma (which
``RgbaInputFile`` cannot read) is used as it is, the edge rows repeated.
Luminance alone (``Y``, no chroma) is grey: R = G = B = Y; a missing chroma
channel is 0, as OpenEXR fills it.

The image is decoded a block of rows at a time (with the rows around that
the filters reach), so the float64 temporaries stay small whatever its size.
OpenEXR rounds every step to half; here the steps are float64, the result
float32.

References
----------
-   OpenEXR, ``src/lib/OpenEXR/ImfRgbaYca.h`` and ``ImfRgbaYca.cpp``
    (``computeYw``, ``reconstructChromaHoriz``, ``reconstructChromaVert``,
    ``YCAtoRGBA``, ``fixSaturation``), ``ImfRgbaFile.cpp``
    (``RgbaInputFile::FromYca``: the line clamping and padding).

Examples
--------
>>> yw = luminance_weights_of(None)
>>> rgb = np.array([[[0.5, 1.0, 2.0]]], np.float32)
>>> y = rgb @ yw
>>> np.allclose(yca_to_rgb(y, rgb[..., 0] / y - 1, rgb[..., 2] / y - 1, yw), rgb)
True
"""

from __future__ import annotations

import numpy as np

from usdlightcut.core.colour import CHROMATICITIES, normalised_primary_matrix
from usdlightcut.errors import BadInputError

__all__ = ["luminance_weights_of", "defines_rgb_space", "reconstruct_chroma", "yca_to_rgb", "fix_saturation",
           "decode_yca", "REC709_CHROMATICITIES"]

#: OpenEXR's default chromaticities (Rec. ITU-R BT.709): red, green, blue, white xy.
REC709_CHROMATICITIES = CHROMATICITIES["ITU-R BT.709"]

#: OpenEXR's reconstruction filter: the weights of the samples 1, 3, 5, …, 13
#: texels away (on both sides) for a texel between two chroma samples.
HALF_BAND = np.array([0.627123, -0.186077, 0.087929, -0.043159, 0.019597, -0.007540, 0.002128])

#: Texels per block of rows decoded at once (float64 temporaries of a few MB).
BLOCK_TEXELS = 1 << 18


def defines_rgb_space(chromaticities) -> bool:
    """
    Whether ``chromaticities`` (8 floats, or None for Rec.709) give usable
    ``yw``: finite, independent primaries, a green weight not 0.

    Examples
    --------
    >>> defines_rgb_space(None), defines_rgb_space((0.3, 0.3) * 4), defines_rgb_space((0.0,) * 8)
    (True, False, False)
    """
    values = np.asarray(REC709_CHROMATICITIES if chromaticities is None else chromaticities, np.float64)
    if values.size != 8:
        return False
    try:
        row = normalised_primary_matrix(values)[1]
    except BadInputError:
        return False
    return bool(np.isfinite(row).all() and abs(row.sum()) > 1e-9 and abs(row[1] / row.sum()) > 1e-6)


def luminance_weights_of(chromaticities) -> np.ndarray:
    """
    ``yw`` of an EXR header's ``chromaticities`` (8 floats; Rec.709's when
    None) as ``computeYw``: the Y row of the RGB → XYZ matrix
    (:func:`usdlightcut.core.colour.normalised_primary_matrix`) over its
    sum, signs kept — not the magnitudes the cut balances with. See
    :func:`defines_rgb_space` first.

    Examples
    --------
    >>> luminance_weights_of(None).round(4).tolist()
    [0.2126, 0.7152, 0.0722]
    """
    row = normalised_primary_matrix(REC709_CHROMATICITIES if chromaticities is None else chromaticities)[1]
    return row / row.sum()


def _reach(start: int, stop: int) -> tuple[int, int]:
    """The first and last samples the filter reaches from the texels ``start`` … ``stop - 1``."""
    return (start - 1) // 2 - (len(HALF_BAND) - 1), (stop - 1) // 2 + len(HALF_BAND)


def _gather(samples: np.ndarray, first: int, last: int, axis: int) -> np.ndarray:
    """Samples ``first`` … ``last`` along ``axis``, as float64, the end samples repeated beyond either end."""
    index = np.clip(np.arange(first, last + 1), 0, samples.shape[axis] - 1)
    return np.take(samples, index, axis=axis).astype(np.float64)


def _interpolate(samples: np.ndarray, first: int, start: int, stop: int, axis: int) -> np.ndarray:
    """
    Along ``axis``, a channel sampled at the even texels, at the texels
    ``start`` … ``stop - 1``: the sample where there is one, the half-band
    filter of the samples around between them. ``samples`` are those from
    ``first`` on (:func:`_gather` over :func:`_reach`).
    """
    samples = np.moveaxis(samples, axis, 0)
    values = np.empty((stop - start,) + samples.shape[1:], np.float64)
    first_even = start + start % 2
    values[first_even - start :: 2] = samples[first_even // 2 - first : (stop - 1) // 2 - first + 1]
    first_odd = start + 1 - start % 2
    count = len(range(first_odd, stop, 2))
    before = (first_odd - 1) // 2 - first  # the sample before the first odd texel
    between, pair = np.zeros((2, count) + samples.shape[1:], np.float64)
    for t, weight in enumerate(HALF_BAND):  # in place: one temporary for all the weights
        np.add(samples[before - t : before - t + count], samples[before + 1 + t : before + 1 + t + count], out=pair)
        pair *= weight
        between += pair
    values[first_odd - start :: 2] = between
    return np.moveaxis(values, 0, axis)


def _check_sampling(sampling: tuple[int, int]) -> None:
    if any(s not in (1, 2) for s in sampling):
        raise ValueError(f"chroma subsampling {sampling[0]}×{sampling[1]} (OpenEXR writes 1 or 2)")


def _chroma_rows(chroma: np.ndarray | None, sampling: tuple[int, int], start: int, stop: int, width: int):
    """A chroma plane at full resolution on the image rows ``start`` … ``stop - 1`` (beyond its ends too)."""
    if chroma is None:
        return np.zeros((stop - start, width), np.float64)
    x_sampling, y_sampling = sampling
    if y_sampling == 2:  # only the sample rows the filter reaches from these rows
        first, last = _reach(start, stop)
        samples = _gather(chroma, first, last, axis=0)
    else:
        samples = _gather(chroma, start, stop - 1, axis=0)
    if x_sampling == 2:  # along rows first, as OpenEXR
        column, last_column = _reach(0, width)
        samples = _interpolate(_gather(samples, column, last_column, axis=1), column, 0, width, axis=1)
    if y_sampling == 2:
        samples = _interpolate(samples, first, start, stop, axis=0)
    return samples


def reconstruct_chroma(chroma: np.ndarray, shape: tuple[int, int], sampling: tuple[int, int]) -> np.ndarray:
    """
    A chroma plane of ``sampling`` = (x, y) subsampling (1 or 2 each) at
    the full ``shape`` = (height, width).

    Examples
    --------
    >>> reconstruct_chroma(np.ones((2, 3)), (4, 6), (2, 2)).shape
    (4, 6)
    >>> bool(np.allclose(reconstruct_chroma(np.ones((2, 3)), (4, 6), (2, 2)), 1.0, atol=1e-5))
    True
    >>> ramp = reconstruct_chroma(np.arange(16.0)[None], (1, 32), (2, 1))
    >>> ramp[0, 12:17].round(4).tolist()  # the samples kept, midpoints between (away from the ends)
    [6.0, 6.5, 7.0, 7.5, 8.0]
    """
    _check_sampling(sampling)
    return _chroma_rows(np.asarray(chroma), sampling, 0, shape[0], shape[1])


def yca_to_rgb(y: np.ndarray, ry: np.ndarray, by: np.ndarray, yw: np.ndarray) -> np.ndarray:
    """RGB of luminance ``y`` and full-resolution chroma ``ry``, ``by`` (``YCAtoRGBA``)."""
    y = np.asarray(y, np.float64)
    r = (ry + 1.0) * y
    b = (by + 1.0) * y
    g = (y - r * yw[0] - b * yw[2]) / yw[1]
    rgb = np.stack([r, g, b], axis=-1)
    grey = (ry == 0) & (by == 0)  # exactly Y, without rounding
    rgb[grey] = y[grey][:, None]
    return rgb


def _saturation(rgb: np.ndarray) -> np.ndarray:
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]  # (a reduction over an axis of 3 is slow)
    largest, smallest = np.maximum(np.maximum(r, g), b), np.minimum(np.minimum(r, g), b)
    return np.where(largest > 0, 1.0 - smallest / np.where(largest > 0, largest, 1.0), 0.0)


def fix_saturation(rgb: np.ndarray, yw: np.ndarray, above: np.ndarray | None = None,
                   below: np.ndarray | None = None) -> np.ndarray:
    """
    OpenEXR's ``fixSaturation``: a texel much more saturated than the mean
    of its four diagonal neighbours is desaturated toward its largest
    channel, its luminance kept. ``above`` and ``below`` are the rows around
    ``rgb``'s (default: its first and last repeated); along a row the end
    texels repeat.
    """
    saturation = _saturation(rgb)
    above = saturation[:1] if above is None else _saturation(above[None])
    below = saturation[-1:] if below is None else _saturation(below[None])
    padded = np.pad(np.concatenate([above, saturation, below]), ((0, 0), (1, 1)), mode="edge")
    mean = np.minimum(1.0, 0.25 * (padded[:-2, :-2] + padded[:-2, 2:] + padded[2:, :-2] + padded[2:, 2:]))
    limit = np.minimum(1.0, 1.0 - (1.0 - mean) * 0.25)
    over = (saturation > mean) & (saturation > limit)
    if not np.any(over):
        return rgb
    fixed = rgb.copy()
    texels = rgb[over]
    factor = (limit[over] / saturation[over])[:, None]
    largest = texels.max(axis=-1, keepdims=True)
    out = np.maximum(largest - (largest - texels) * factor, 0.0)
    y_in, y_out = texels @ yw, out @ yw
    scale = np.where(y_out > 0, y_in / np.where(y_out > 0, y_out, 1.0), 1.0)
    fixed[over] = out * scale[:, None]
    return fixed


def _luminance_rows(rows: np.ndarray, height: int, subsampled: bool) -> np.ndarray:
    """
    The rows of Y that ``RgbaInputFile`` reads for ``rows``: above the image
    the first; below it the last but one when the chroma is subsampled
    vertically (the last row with chroma samples), else the last.
    """
    below = max(height - 2, 0) if subsampled else height - 1
    return np.where(rows < 0, 0, np.where(rows > height - 1, below, rows))


def decode_yca(y: np.ndarray, ry: np.ndarray | None, by: np.ndarray | None, chromaticities,
               ry_sampling: tuple[int, int] = (1, 1), by_sampling: tuple[int, int] = (1, 1)) -> np.ndarray:
    """
    ``(H, W, 3)`` float32 RGB of an EXR's ``Y`` and (optional) ``RY``,
    ``BY`` planes with their subsampling, as OpenEXR reads them.
    """
    y = np.asarray(y)
    height, width = y.shape
    if (ry is None and by is None) or y.size == 0:
        return np.repeat(np.asarray(y, np.float32)[..., None], 3, axis=-1)
    _check_sampling(ry_sampling)
    _check_sampling(by_sampling)
    yw = luminance_weights_of(chromaticities)
    subsampled = (ry is not None and ry_sampling[1] == 2) or (by is not None and by_sampling[1] == 2)
    rgb = np.empty((height, width, 3), np.float32)
    step = max(1, BLOCK_TEXELS // max(width, 1))
    for start in range(0, height, step):
        stop = min(height, start + step)
        rows = np.arange(start - 1, stop + 1)  # with the rows above and below, for fixSaturation
        block = yca_to_rgb(y[_luminance_rows(rows, height, subsampled)],
                           _chroma_rows(ry, ry_sampling, start - 1, stop + 1, width),
                           _chroma_rows(by, by_sampling, start - 1, stop + 1, width), yw)
        rgb[start:stop] = fix_saturation(block[1:-1], yw, above=block[0], below=block[-1])
    return rgb

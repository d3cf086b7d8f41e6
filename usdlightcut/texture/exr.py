"""
OpenEXR decoding: the headers first (deep parts refused, the layer chosen by
:mod:`usdlightcut.texture.layers`), then only the channels of that layer
(see :mod:`usdlightcut.texture` for the rules).

Only the OpenEXR binding's own errors become bad input
(:data:`LIBRARY_ERRORS`, caught around its calls alone): an error in our
code is a bug, and propagates as one.
"""

from __future__ import annotations

import contextlib
import io
import os
from dataclasses import dataclass, field
from typing import NoReturn

import Imath  # shipped with the OpenEXR binding: the legacy API's pixel types
import numpy as np
import OpenEXR

from usdlightcut.core.background import each_beside
from usdlightcut.errors import BadInputError
from usdlightcut.texture.layers import LUMINANCE_CHROMA, RGB, Layer, choose_layer
from usdlightcut.texture.yca import decode_yca, defines_rgb_space

__all__ = ["decode_exr", "DecodedExr", "LIBRARY_ERRORS", "library_error", "data_and_display_windows",
           "in_display_window", "envmap_hint", "as_float32"]

#: What the OpenEXR binding raises on a file it cannot read: pybind11 turns
#: OpenEXR's exceptions into RuntimeError (``std::runtime_error`` and Iex's
#: exceptions), ValueError (``std::invalid_argument``, ``std::domain_error``)
#: or TypeError; the legacy ``InputFile`` raises OSError. UnicodeDecodeError
#: (a ValueError) is a header string that is not UTF-8.
LIBRARY_ERRORS = (RuntimeError, ValueError, TypeError, OSError)

#: OpenEXR's ``type`` attribute of a part holding deep data.
DEEP_STORAGES = ("deepscanline", "deeptile")


def library_error(lines: list[str]) -> str | None:
    """The first error message OpenEXR printed, without the file name."""
    for line in lines:
        lowered = line.lower()
        if "exr_err" in lowered or "error" in lowered or "exception" in lowered:
            return line.split(" - ", 1)[-1].split(": ", 1)[-1].strip()
    return None


#: Most threads OpenEXR decodes a file's chunks with (one per core up to this).
MAX_DECODING_THREADS = 8


def _cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


#: Values per band of a conversion to float32 (fewer: one band, a thread would cost more than it saves).
_CONVERSION_VALUES = 3 << 20


def as_float32(pixels: np.ndarray) -> np.ndarray:
    """
    ``pixels`` as float32: half data (decoded as such) converted in bands of
    rows, one per core up to :data:`MAX_DECODING_THREADS`. Numpy's cast from
    half costs ~3 ns a value on one core, twice the decode of the file, and
    lets go of the GIL; a cast rounds each value alone, so the result is
    ``pixels.astype(np.float32)``'s whatever the cores.

    >>> half = np.array([[[0.5, 65504.0, np.inf]]], np.float16)
    >>> as_float32(half).dtype, as_float32(half).tolist()
    (dtype('float32'), [[[0.5, 65504.0, inf]]])
    """
    if pixels.dtype == np.float32:
        return pixels
    height = len(pixels)
    bands = max(1, min(_cores(), MAX_DECODING_THREADS, pixels.size // _CONVERSION_VALUES, height))
    if bands == 1:
        return pixels.astype(np.float32)
    converted = np.empty(pixels.shape, np.float32)
    edges = [height * band // bands for band in range(bands + 1)]
    each_beside(lambda rows: np.copyto(converted[rows], pixels[rows]),
                [slice(a, b) for a, b in zip(edges[:-1], edges[1:])])
    return converted


@contextlib.contextmanager
def _decoding_threads():
    """
    OpenEXR's process-wide thread pool sized to the cores while a file is
    decoded, then as it was: its default, no pool, decodes the chunks one
    after the other on one core (the pixels are the same either way).
    """
    if not hasattr(OpenEXR, "set_global_thread_count"):  # a binding without the pool's controls
        yield
        return
    before = OpenEXR.global_thread_count()
    wanted = min(MAX_DECODING_THREADS, _cores())
    if wanted > before:
        OpenEXR.set_global_thread_count(wanted)
    try:
        yield
    finally:
        if wanted > before:
            OpenEXR.set_global_thread_count(before)


@contextlib.contextmanager
def _library_calls(name: str, doing: str):
    """Errors the OpenEXR binding raises within become bad input "cannot ``doing`` EXR texture"."""
    try:
        yield
    except UnicodeDecodeError:  # a damaged header: a name or string that is not UTF-8
        raise BadInputError(f"cannot decode EXR texture {name!r}: its header is damaged") from None
    except LIBRARY_ERRORS as error:
        detail = str(error).strip().splitlines()[0] if str(error).strip() else "unreadable"
        raise BadInputError(f"cannot {doing} EXR texture {name!r}: {detail}") from None


def _open_exr(source: str | bytes, header_only: bool = False):
    if isinstance(source, (bytes, bytearray, memoryview)):
        return OpenEXR.File(io.BytesIO(source), header_only=header_only)
    return OpenEXR.File(source, header_only=header_only)


@dataclass
class PartHeader:
    """What the header of one part says: its name, storage, channels (with their subsampling)."""

    index: int
    name: str
    storage: str
    sampling: dict[str, tuple[int, int]]
    header: dict = field(repr=False)

    @property
    def deep(self) -> bool:
        return self.storage in DEEP_STORAGES


@dataclass
class DecodedExr:
    """
    The pixels of the chosen layer, ``(H, W, 3)`` or ``(H, W, 1)`` for
    luminance (data window only), and what was read.
    """

    pixels: np.ndarray
    layer: Layer
    header: dict
    multipart: bool


def _storage(header: dict) -> str:
    value = header.get("type")
    return "scanlineimage" if value is None else str(getattr(value, "name", value))


def read_part_headers(source: str | bytes, name: str) -> list[PartHeader]:
    """The headers of every part, without decoding pixels."""
    with _library_calls(name, "read"):
        with _open_exr(source, header_only=True) as exr:
            parts = [(part.name(), dict(part.header),
                      {c.name: (int(c.xSampling), int(c.ySampling)) for c in part.header.get("channels", [])})
                     for part in exr.parts]
    return [PartHeader(index, part_name, _storage(header), sampling, header)
            for index, (part_name, header, sampling) in enumerate(parts)]


def refuse_deep(name: str, part: PartHeader) -> NoReturn:
    raise BadInputError(f"texture {name!r} is a deep EXR ({part.storage}): usdlightcut reads flat images only")


def _check_sampling(name: str, layer: Layer, part: PartHeader) -> None:
    """Only chroma may be subsampled, and only as OpenEXR writes it (1 or 2 each way)."""
    for channel in layer.channels:
        sampling = part.sampling.get(channel, (1, 1))
        chroma = layer.kind == LUMINANCE_CHROMA and channel != layer.channels[0]
        if sampling != (1, 1) and not (chroma and set(sampling) <= {1, 2}):
            raise BadInputError(
                f"texture {name!r}: channel {channel!r} is subsampled {sampling[0]}×{sampling[1]}; "
                "usdlightcut reads full-resolution channels (and chroma RY, BY subsampled 2×2)"
            )


def _group_pixels(planes: dict[str, np.ndarray], wanted: list[str]) -> np.ndarray:
    """
    ``(H, W, k)`` pixels of ``wanted`` (all full resolution) from a decoded
    part's pixels, by the binding's names (``RGB``, ``RGBA``, ``beauty`` for
    a layer's R, G, B(, A) interleaved; else one name a channel).
    """
    if len(wanted) == 3 and wanted[0].endswith("R"):
        prefix = wanted[0][:-1].rstrip(".")
        group = planes.get(prefix) if prefix else planes.get("RGB", planes.get("RGBA"))
        if group is not None and group.ndim == 3 and group.shape[-1] >= 3:
            return group[..., :3]
    if len(wanted) == 1:
        return planes[wanted[0]][..., None]
    return np.stack([planes[name] for name in wanted], axis=-1)


def _read_channels(path: str, name: str, wanted: list[str], header: dict) -> np.ndarray:
    """Decode only ``wanted`` from a file's first part, as float32 planes, stacked (read-only views)."""
    (x0, y0), (x1, y1) = (tuple(map(int, w)) for w in header["dataWindow"])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    with _library_calls(name, "decode"), _decoding_threads():
        reader = OpenEXR.InputFile(path)
        try:
            data = reader.channels(wanted, Imath.PixelType(Imath.PixelType.FLOAT))
        finally:
            reader.close()
    if width <= 0 or height <= 0:
        return np.zeros((max(height, 0), max(width, 0), len(wanted)), np.float32)
    planes = [np.frombuffer(plane, dtype=np.float32).reshape(height, width) for plane in data]
    if len(planes) == 1:
        return planes[0][..., None]
    return np.stack(planes, axis=-1)


def _luminance_chroma_to_rgb(name: str, layer: Layer, part: PartHeader, planes: list[np.ndarray]) -> np.ndarray:
    """RGB of a luminance/chroma layer's planes (Y, then RY and/or BY at their own size)."""
    chromaticities = part.header.get("chromaticities")
    if not defines_rgb_space(chromaticities):
        raise BadInputError(f"texture {name!r}: its chromaticities {chromaticities} define no RGB space "
                            "to decode its luminance and chroma in")
    chroma = dict(zip(layer.channels[1:], planes[1:]))
    suffix = layer.prefix + "." if layer.prefix else ""
    ry, by = chroma.get(suffix + "RY"), chroma.get(suffix + "BY")
    return decode_yca(planes[0], ry, by, chromaticities,
                      part.sampling.get(suffix + "RY", (1, 1)), part.sampling.get(suffix + "BY", (1, 1)))


def _decoded_part(source: str | bytes, name: str, layer: Layer, part: PartHeader) -> dict[str, np.ndarray] | None:
    """
    The whole part decoded: its pixels by the binding's names, or None if
    the file gave less than its header promised (truncated: OpenEXR says why
    on stderr, and returns what it could read).
    """
    with _library_calls(name, "decode"), _decoding_threads():
        with _open_exr(source) as exr:  # closing it empties its channel dicts, not the arrays
            parts = exr.parts
            decoded = ({key: channel.pixels for key, channel in parts[part.index].channels.items()}
                       if part.index < len(parts) else {})
    interleaved = layer.prefix or ("RGB" if "RGB" in decoded else "RGBA")  # the binding's name of R, G, B(, A)
    complete = (layer.kind == RGB and interleaved in decoded) or all(c in decoded for c in layer.channels)
    return decoded if complete else None


def _decode_layer(source: str | bytes, name: str, layer: Layer, part: PartHeader) -> np.ndarray | None:
    """The pixels of ``layer``: only its channels when others are beside them, else the whole part."""
    full_resolution = all(part.sampling.get(c, (1, 1)) == (1, 1) for c in layer.channels)
    alpha = (layer.prefix + "." if layer.prefix else "") + "A"
    extra = set(part.sampling) - set(layer.channels) - {alpha}
    if isinstance(source, str) and part.index == 0 and extra and full_resolution and hasattr(OpenEXR, "InputFile"):
        pixels = _read_channels(source, name, list(layer.channels), part.header)
    else:
        decoded = _decoded_part(source, name, layer, part)
        if decoded is None:
            return None
        if not full_resolution:  # subsampled chroma: the planes at their own sizes
            return _luminance_chroma_to_rgb(name, layer, part, [decoded[c] for c in layer.channels])
        pixels = _group_pixels(decoded, list(layer.channels))
    if layer.kind == LUMINANCE_CHROMA:
        return _luminance_chroma_to_rgb(name, layer, part, [pixels[..., k] for k in range(pixels.shape[-1])])
    return pixels


def decode_exr(source: str | bytes, name: str, layer: str | None = None) -> DecodedExr | None:
    """The pixels of the chosen layer of an EXR (path or bytes), or None if it has no image data."""
    parts = read_part_headers(source, name)
    if not parts or not any(part.sampling for part in parts):
        return None
    if all(part.deep for part in parts):
        refuse_deep(name, parts[0])
    chosen = choose_layer([(part.name, sorted(part.sampling)) for part in parts], name, layer)
    part = parts[chosen.part]
    if part.deep:
        refuse_deep(name, part)
    _check_sampling(name, chosen, part)
    pixels = _decode_layer(source, name, chosen, part)
    if pixels is None:
        return None
    return DecodedExr(pixels, chosen, part.header, multipart=len(parts) > 1)


def data_and_display_windows(header: dict):
    """(data window, display window) as ((x0, y0), (x1, y1)) pairs, or None."""
    try:
        data, display = header["dataWindow"], header["displayWindow"]
        data = tuple(map(int, data[0])), tuple(map(int, data[1]))
        display = tuple(map(int, display[0])), tuple(map(int, display[1]))
    except (KeyError, TypeError, ValueError, IndexError):
        return None
    return None if data == display else (data, display)


def in_display_window(pixels: np.ndarray, data, display, dtype=None) -> np.ndarray:
    """
    The display window is the environment; texels outside the data window
    are black (EXR leaves them undefined). ``dtype``: of the result (the
    pixels' own by default), converted as they are placed.
    """
    (dx0, dy0), (dx1, dy1) = data
    (wx0, wy0), (wx1, wy1) = display
    full = np.zeros((wy1 - wy0 + 1, wx1 - wx0 + 1, pixels.shape[2]), dtype=dtype or pixels.dtype)
    # Overlap of the two windows, in display coordinates.
    x0, y0 = max(dx0, wx0), max(dy0, wy0)
    x1, y1 = min(dx1, wx1), min(dy1, wy1)
    if x0 <= x1 and y0 <= y1:
        full[y0 - wy0 : y1 - wy0 + 1, x0 - wx0 : x1 - wx0 + 1] = pixels[
            y0 - dy0 : y1 - dy0 + 1, x0 - dx0 : x1 - dx0 + 1
        ]
    return full


def envmap_hint(header: dict) -> str | None:
    value = header.get("envmap")
    if value is None:
        return None
    text = str(value).lower()
    if "latlong" in text:
        return "latlong"
    if "cube" in text:
        return "cube"
    return text

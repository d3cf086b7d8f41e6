"""
Texture loading
===============

-   :class:`Texture`: linear RGB texels of an environment map and what was
    read to get them.
-   :func:`load_texture`: read an OpenEXR file (path or bytes), or, with
    the ``oiio`` extra, any image OpenImageIO reads (Radiance ``.hdr``,
    float TIFF …).
-   :func:`constant_texture`: the texture of a dome without a texture file.

Only the channels needed are read: the header is read first and the
channels are chosen by name. A file with other channels than those (and
alpha) — render passes, depth — has only the chosen ones decoded (as
float32, by OpenEXR itself), so a dozen passes cost what the RGB costs; a
plain RGB(A) file is decoded whole, straight into one interleaved array that
is used without a copy. From bytes (a texture inside a usdz package) the
whole part is decoded.

Channel choice, in order: ``R``, ``G``, ``B``; a layer group with R, G, B
(``diffuse.R`` …, the first by name); a luminance channel ``Y`` (or
``layer.Y``), used for all three channels without being copied. Anything
else is rejected, naming the channels found. In a multi-part file the first
part with such channels is used.

The display window is the environment: a smaller (or offset) data window is
placed in it, black around.

**Bad texels** (:data:`BAD_TEXEL_POLICIES`) — NaN, ±inf and negative values
are counted (:attr:`Texture.bad_texels`) and, by ``bad_texels``:

-   ``"zero"`` (default): all become 0 — they carry no light we can trust;
-   ``"clamp"``: +inf becomes the channel's largest finite value, NaN,
    −inf and negatives become 0;
-   ``"error"``: the texture is refused.
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass, field

import numpy as np

from usdlightcut.diagnostics import captured_stderr
from usdlightcut.errors import BadInputError, require_file

__all__ = [
    "Texture",
    "load_texture",
    "constant_texture",
    "CONSTANT_TEXTURE_SIZE",
    "BAD_TEXEL_POLICIES",
]

#: What :func:`load_texture` does with NaN, ±inf and negative texels.
BAD_TEXEL_POLICIES = ("zero", "clamp", "error")

#: Texel kinds counted in :attr:`Texture.bad_texels`.
_BAD_KINDS = ("nan", "posinf", "neginf", "negative")

#: Grid used for a dome without a texture: fine enough for N in the
#: thousands, small enough to cost nothing.
CONSTANT_TEXTURE_SIZE = (128, 256)


@dataclass
class Texture:
    """
    Attributes
    ----------
    rgb
        ``(H, W, 3)`` float32 (or a float32 view), linear values.
    channels
        The channel names that were read, e.g. ``"R,G,B"`` or ``"Y"``.
    envmap
        The EXR header's ``envmap`` hint (``"latlong"``, ``"cube"``) or None.
    chromaticities
        The EXR header's primaries and white point (8 floats) or None.
    bad_texels
        Texels with a NaN, +inf, −inf or negative channel (keys ``nan``,
        ``posinf``, ``neginf``, ``negative``), before repair.
    """

    rgb: np.ndarray
    channels: str
    envmap: str | None = None
    bad_texels: dict[str, int] = field(default_factory=lambda: dict.fromkeys(_BAD_KINDS, 0))
    chromaticities: tuple[float, ...] | None = None

    @property
    def repaired_texels(self) -> int:
        """Texels that had at least one bad channel."""
        return self.bad_texels.get("any", sum(self.bad_texels.values()))

    @property
    def shape(self) -> tuple[int, int]:
        return self.rgb.shape[0], self.rgb.shape[1]


def constant_texture() -> Texture:
    """A texture of ones: the radiance of a dome is then its colour × intensity."""
    rgb = np.broadcast_to(np.float32(1.0), CONSTANT_TEXTURE_SIZE + (3,))
    return Texture(rgb=rgb, channels="constant")


def _library_error(lines: list[str]) -> str | None:
    """The first error message OpenEXR printed, without the file name."""
    for line in lines:
        lowered = line.lower()
        if "exr_err" in lowered or "error" in lowered or "exception" in lowered:
            return line.split(" - ", 1)[-1].split(": ", 1)[-1].strip()
    return None


def _open_exr(source: str | bytes, name: str, header_only: bool = False):
    import OpenEXR

    try:
        if isinstance(source, (bytes, bytearray, memoryview)):
            return OpenEXR.File(io.BytesIO(source), header_only=header_only)
        return OpenEXR.File(source, header_only=header_only)
    except Exception as error:  # the binding raises RuntimeError or TypeError
        detail = str(error).strip().splitlines()[0] if str(error).strip() else "unreadable"
        raise BadInputError(f"cannot read EXR texture {name!r}: {detail}") from None


def _select_names(names: list[str]) -> tuple[list[str], str] | None:
    """
    The channels to read among ``names``: three for RGB, one for luminance;
    and how to describe them. None if there is nothing RGB-like.

    Examples
    --------
    >>> _select_names(["A", "B", "G", "R", "Z"])
    (['R', 'G', 'B'], 'R,G,B')
    >>> _select_names(["diffuse.B", "diffuse.G", "diffuse.R", "N.x"])
    (['diffuse.R', 'diffuse.G', 'diffuse.B'], 'diffuse.R,diffuse.G,diffuse.B')
    >>> _select_names(["Y"]), _select_names(["Z"])
    ((['Y'], 'Y'), None)
    """
    present = set(names)
    prefixes = sorted({name[: -len(".R")] for name in names if name.endswith(".R")})
    for prefix in [""] + [p + "." for p in prefixes]:
        rgb = [prefix + c for c in "RGB"]
        if present.issuperset(rgb):
            return rgb, ",".join(rgb)
    for name in sorted(names):
        if name == "Y" or name.endswith(".Y"):
            return [name], name
    return None


def _group_pixels(channels: dict, wanted: list[str]) -> np.ndarray:
    """``(H, W, k)`` pixels of ``wanted`` from a decoded part's channel dict."""
    if len(wanted) == 3:
        prefix = wanted[0][:-1].rstrip(".")
        group = channels.get(prefix or "RGB") if prefix else channels.get("RGB", channels.get("RGBA"))
        if group is not None and group.pixels.ndim == 3:
            return group.pixels[..., :3]
    if len(wanted) == 1 and wanted[0] in channels:
        return channels[wanted[0]].pixels[..., None]
    planes = [channels[name].pixels for name in wanted]
    return np.stack(planes, axis=-1)


def _windows(header: dict):
    """(data window, display window) as ((x0, y0), (x1, y1)) pairs, or None."""
    try:
        data, display = header["dataWindow"], header["displayWindow"]
        data = tuple(map(int, data[0])), tuple(map(int, data[1]))
        display = tuple(map(int, display[0])), tuple(map(int, display[1]))
    except (KeyError, TypeError, ValueError, IndexError):
        return None
    return None if data == display else (data, display)


def _in_display_window(pixels: np.ndarray, data, display) -> np.ndarray:
    """
    The display window is the environment; texels outside the data window
    are black (EXR leaves them undefined).
    """
    (dx0, dy0), (dx1, dy1) = data
    (wx0, wy0), (wx1, wy1) = display
    full = np.zeros((wy1 - wy0 + 1, wx1 - wx0 + 1, pixels.shape[2]), dtype=pixels.dtype)
    # Overlap of the two windows, in display coordinates.
    x0, y0 = max(dx0, wx0), max(dy0, wy0)
    x1, y1 = min(dx1, wx1), min(dy1, wy1)
    if x0 <= x1 and y0 <= y1:
        full[y0 - wy0 : y1 - wy0 + 1, x0 - wx0 : x1 - wx0 + 1] = pixels[
            y0 - dy0 : y1 - dy0 + 1, x0 - dx0 : x1 - dx0 + 1
        ]
    return full


def _envmap_hint(header: dict) -> str | None:
    value = header.get("envmap")
    if value is None:
        return None
    text = str(value).lower()
    if "latlong" in text:
        return "latlong"
    if "cube" in text:
        return "cube"
    return text


def load_texture(source: str | bytes, name: str | None = None, *, bad_texels: str = "zero") -> Texture:
    """
    Decode an OpenEXR environment map.

    Parameters
    ----------
    source
        A file path, or the file's bytes (e.g. from inside a usdz package).
    name
        How to name the file in messages; defaults to ``source`` if a path.
    bad_texels
        One of :data:`BAD_TEXEL_POLICIES`.

    Returns
    -------
    Texture

    Raises
    ------
    BadInputError
        Missing, unreadable, corrupt, empty or channel-less files, and bad
        texels under ``bad_texels="error"``.
    """
    if bad_texels not in BAD_TEXEL_POLICIES:
        raise BadInputError(f"--bad-texels must be one of {', '.join(BAD_TEXEL_POLICIES)}, not {bad_texels!r}")
    if name is None:
        name = source if isinstance(source, str) else "<bytes>"
    if isinstance(source, str):
        require_file(source, "texture", name)
    if isinstance(source, str) and not source.lower().endswith(".exr"):
        pixels, used, header = _read_with_openimageio(source, name)
        counts = _hygiene(pixels, bad_texels, name)
        rgb = np.broadcast_to(pixels, pixels.shape[:2] + (3,))
        return Texture(rgb=rgb, channels=used, bad_texels=counts)
    messages: list[str] = []
    with captured_stderr(messages, descriptors=(1, 2)):
        decoded = _decode(source, name)
    problem = _library_error(messages)
    if problem is not None or decoded is None:
        raise BadInputError(
            f"EXR texture {name!r} is corrupt or truncated: {problem or 'no image data'}"
        )
    pixels, used, header = decoded
    windows = _windows(header)
    if windows is not None:
        pixels = _in_display_window(pixels, *windows)
    if pixels.shape[0] == 0 or pixels.shape[1] == 0:
        raise BadInputError(f"texture {name!r} has no pixels ({pixels.shape[1]}x{pixels.shape[0]})")
    if pixels.dtype != np.float32:
        # Half data read from bytes: one conversion, then fast float32 maths.
        pixels = pixels.astype(np.float32)
    counts = _hygiene(pixels, bad_texels, name)
    # A luminance channel stands for all three without being copied.
    rgb = np.broadcast_to(pixels, pixels.shape[:2] + (3,))
    chromaticities = header.get("chromaticities")
    if chromaticities is not None:
        chromaticities = tuple(float(c) for c in np.asarray(chromaticities, np.float64).ravel())
    return Texture(rgb=rgb, channels=used, envmap=_envmap_hint(header), bad_texels=counts,
                   chromaticities=chromaticities)


def _read_with_openimageio(path: str, name: str):
    """(pixels, channel description, header) of a non-EXR image, via OpenImageIO."""
    try:
        import OpenImageIO as oiio
    except ImportError:
        extension = os.path.splitext(path)[1] or "(no extension)"
        raise BadInputError(
            f"texture {name!r}: reading {extension} files needs OpenImageIO: "
            "pip install 'usdlightcut[oiio]' (OpenEXR files need nothing more)"
        ) from None
    image = oiio.ImageInput.open(path)
    if image is None:
        raise BadInputError(f"cannot read texture {name!r}: {oiio.geterror().strip() or 'unreadable'}")
    try:
        spec = image.spec()
        if spec.format.basetype not in (oiio.HALF, oiio.FLOAT, oiio.DOUBLE):
            raise BadInputError(
                f"texture {name!r} holds {spec.format} values, not HDR: a dome needs linear "
                "half or float radiance (EXR, Radiance .hdr, float TIFF)"
            )
        names = list(spec.channelnames)
        pixels = image.read_image(0, 0, 0, spec.nchannels, "float")
        problem = image.geterror()
    finally:
        image.close()
    if pixels is None or problem:
        raise BadInputError(f"cannot decode texture {name!r}: {problem.strip() or 'unreadable'}")
    pixels = np.asarray(pixels, np.float32).reshape(spec.height, spec.width, spec.nchannels)
    chosen = _select_names(names)
    if chosen is None:
        if spec.nchannels >= 3:  # unnamed channels: the first three are RGB
            chosen = (names[:3], ",".join(names[:3]))
        elif spec.nchannels == 1:
            chosen = (names[:1], names[0] if names else "Y")
        else:
            _no_channels(name, names)
    wanted, used = chosen
    indices = [names.index(n) for n in wanted]
    pixels = pixels[..., indices] if indices != list(range(len(indices))) else pixels[..., : len(indices)]
    return pixels, used, {}


def _decode(source: str | bytes, name: str):
    """(pixels, channel description, header) of the first RGB-like part, or None if empty."""
    import OpenEXR

    if isinstance(source, str):
        with _open_exr(source, name, header_only=True) as exr:
            try:
                parts = [(_flat_names(part), dict(part.header)) for part in exr.parts]
            except UnicodeDecodeError:  # a damaged header: a name or string that is not UTF-8
                raise BadInputError(f"cannot decode EXR texture {name!r}: its header is damaged") from None
        if not parts or not any(names for names, _ in parts):
            return None
        for index, (names, header) in enumerate(parts):
            chosen = _select_names(names)
            if chosen is None:
                continue
            wanted, used = chosen
            # Other channels than these (and alpha), e.g. render passes: decode
            # only ours. Otherwise the whole part, straight into one array.
            extra = set(names) - set(wanted) - {"A", wanted[0][:-1] + "A"}
            if index == 0 and extra and hasattr(OpenEXR, "InputFile"):
                return _read_channels(source, name, wanted, header), used, header
            break
        else:
            _no_channels(name, [n for names, _ in parts for n in names])
    with _open_exr(source, name) as exr:
        try:
            all_names: list[str] = []
            for part in exr.parts:
                names = _flat_names(part)
                all_names.extend(names)
                chosen = _select_names(names)
                if chosen is not None:
                    wanted, used = chosen
                    return _group_pixels(part.channels, wanted), used, dict(part.header)
        except Exception as error:
            raise BadInputError(f"cannot decode EXR texture {name!r}: {error}") from None
    if not all_names:
        return None
    _no_channels(name, all_names)


def _flat_names(part) -> list[str]:
    """Channel names of a part from its header (groups such as ``RGB`` expanded)."""
    names = sorted(channel.name for channel in part.header.get("channels", []))
    return names or sorted(part.channels)


def _no_channels(name: str, names: list[str]):
    raise BadInputError(
        f"texture {name!r} has no RGB or Y channels (found: {', '.join(sorted(names)) or 'none'})"
    )


def _read_channels(path: str, name: str, wanted: list[str], header: dict) -> np.ndarray:
    """Decode only ``wanted`` from a single-part file, as float32 planes, stacked."""
    import OpenEXR
    import Imath  # noqa: F401 - shipped with the OpenEXR binding; pixel types

    (x0, y0), (x1, y1) = (tuple(map(int, w)) for w in header["dataWindow"])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    try:
        reader = OpenEXR.InputFile(path)
        try:
            data = reader.channels(wanted, Imath.PixelType(Imath.PixelType.FLOAT))
        finally:
            reader.close()
    except Exception as error:
        raise BadInputError(f"cannot decode EXR texture {name!r}: {str(error).strip() or 'unreadable'}") from None
    if width <= 0 or height <= 0:
        return np.zeros((max(height, 0), max(width, 0), len(wanted)), np.float32)
    planes = [np.frombuffer(plane, dtype=np.float32).reshape(height, width) for plane in data]
    if len(planes) == 1:
        return planes[0][..., None]
    return np.stack(planes, axis=-1)


def _hygiene(pixels: np.ndarray, policy: str, name: str) -> dict[str, int]:
    """
    Count bad texels and repair them in place by ``policy``, a block of rows
    at a time (no full-size temporaries).
    """
    height, width = pixels.shape[:2]
    step = max(1, (1 << 20) // max(width, 1))
    counts = dict.fromkeys(_BAD_KINDS, 0)
    counts["any"] = 0
    blocks = []
    for start in range(0, height, step):
        block = pixels[start : start + step]
        if np.isfinite(block).all() and not (block < 0).any():
            continue
        nan, posinf, neginf = np.isnan(block), np.isposinf(block), np.isneginf(block)
        negative = block < 0  # −inf included; counted apart below
        counts["nan"] += int(nan.any(axis=-1).sum())
        counts["posinf"] += int(posinf.any(axis=-1).sum())
        counts["neginf"] += int(neginf.any(axis=-1).sum())
        counts["negative"] += int((negative & ~neginf).any(axis=-1).sum())
        counts["any"] += int((nan | posinf | negative).any(axis=-1).sum())
        blocks.append((start, nan, posinf, negative))
    if not counts["any"]:
        return counts
    if policy == "error":
        found = ", ".join(f"{counts[k]} {k}" for k in _BAD_KINDS if counts[k])
        raise BadInputError(f"texture {name!r} has bad texels ({found}); see --bad-texels")
    if policy == "clamp" and counts["posinf"]:
        finite_max = np.zeros(pixels.shape[-1], np.float32)
        for start in range(0, height, step):
            block = pixels[start : start + step]
            finite = np.where(np.isfinite(block), block, 0.0)
            finite_max = np.maximum(finite_max, finite.reshape(-1, pixels.shape[-1]).max(axis=0))
    for start, nan, posinf, negative in blocks:
        block = pixels[start : start + step]
        block[nan | negative] = 0.0
        if policy == "clamp" and counts["posinf"]:
            block[posinf] = np.broadcast_to(finite_max, block.shape)[posinf]
        else:
            block[posinf] = 0.0
    return counts

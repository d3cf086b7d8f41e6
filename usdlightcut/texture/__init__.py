"""
Texture loading
===============

-   :class:`Texture`: linear RGB texels of an environment map and what was
    read to get them.
-   :func:`load_texture`: read an OpenEXR file (path or bytes), or, with
    the ``oiio`` extra, any image OpenImageIO reads (Radiance ``.hdr``,
    float TIFF …).
-   :func:`constant_texture`: the texture of a dome without a texture file.

Only the channels needed are read: the headers are read first, deep parts
refused ("reads flat images only"), and the layer chosen by name. A part
with other channels than the layer's (and its alpha) — render passes, depth
— has only the layer's decoded (as float32, by OpenEXR itself), so a dozen
passes cost what the RGB costs; a plain RGB(A) file is decoded whole,
straight into one interleaved array that is used without a copy. From bytes
(a texture inside a usdz package) the whole file is decoded. OpenEXR decodes
the file's chunks on every core (its thread pool, sized for the decode and
then put back as it was); half texels become float32 once, as they are
placed.

**Which layer** (:mod:`usdlightcut.texture.layers`). A layer is a group of
channels of one part: ``R``, ``G``, ``B`` (``beauty.R`` … under a prefix),
else luminance ``Y`` with the chroma ``RY``, ``BY`` there are; in a
multi-part file a part's name names the layer of its unprefixed channels.
The layer read is, in order: the one ``layer`` names (``--layer NAME``); the
only one; the unprefixed channels of a single-part file (the image itself);
the layer named ``beauty``, then ``rgba``, ``rgb``, ``combined`` (case
aside). Two layers or more and none of these — passes such as ``albedo``
and ``diffuse``, stereo views, parts ``left`` and ``right`` — is bad input
that names them and ``--layer NAME``: each carries only some of the light.
Anything without a layer is rejected, naming the channels found.
:attr:`Texture.layer` and :attr:`Texture.part` say what was read.

**Luminance/chroma** (:mod:`usdlightcut.texture.yca`): ``Y``, ``RY``,
``BY`` (chroma at full resolution or subsampled 2 × 2) are decoded to RGB as
OpenEXR's ``RgbaInputFile`` decodes them, with the RGB → Y weights of the
header's chromaticities. Luminance alone is grey: ``Y`` stands for all three
channels without being copied.

The display window is the environment: a smaller (or offset) data window is
placed in it, black around.

**Bad texels** (:data:`BAD_TEXEL_POLICIES`) — NaN, ±inf and negative values
are counted (:attr:`Texture.bad_texels`) and, by ``bad_texels``:

-   ``"zero"`` (default): all become 0 — they carry no light we can trust;
-   ``"clamp"``: +inf becomes the channel's largest finite value, NaN,
    −inf and negatives become 0;
-   ``"error"``: the texture is refused.

Repair writes into the decoded pixels, or into a copy of them when they are
read-only (planes decoded into bytes) or broadcast; a clean file is not
copied.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from usdlightcut.diagnostics import captured_stderr
from usdlightcut.errors import BadInputError, require_file
from usdlightcut.texture.exr import (as_float32, data_and_display_windows, decode_exr, envmap_hint, in_display_window,
                                    library_error)
from usdlightcut.texture.hygiene import BAD_KINDS, BAD_TEXEL_POLICIES, repair_bad_texels
from usdlightcut.texture.layers import PREFERRED_LAYERS
from usdlightcut.texture.oiio import read_with_openimageio

__all__ = [
    "Texture",
    "DeferredTexture",
    "load_texture",
    "constant_texture",
    "CONSTANT_TEXTURE_SIZE",
    "BAD_TEXEL_POLICIES",
    "PREFERRED_LAYERS",
]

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
        The channel names that were read, e.g. ``"R,G,B"``, ``"Y"`` or
        ``"sky.Y,sky.RY,sky.BY"``.
    envmap
        The EXR header's ``envmap`` hint (``"latlong"``, ``"cube"``) or None.
    chromaticities
        The EXR header's primaries and white point (8 floats) or None.
    bad_texels
        Texels with a NaN, +inf, −inf or negative channel (keys ``nan``,
        ``posinf``, ``neginf``, ``negative``), before repair.
    layer
        The layer read, as ``--layer`` names it (``"beauty"``, a part's
        name, ``"main.beauty"``); None for the unprefixed channels of a
        single-part file, and for a constant dome.
    part
        The index of the part read in a multi-part EXR; None otherwise.
    pixel_type
        How the file stores the texels read: ``"half"`` or ``"float"`` (a
        residual dome texture is written the same way).
    """

    rgb: np.ndarray
    channels: str
    envmap: str | None = None
    bad_texels: dict[str, int] = field(default_factory=lambda: dict.fromkeys(BAD_KINDS, 0))
    chromaticities: tuple[float, ...] | None = None
    layer: str | None = None
    part: int | None = None
    pixel_type: str = "float"

    @property
    def repaired_texels(self) -> int:
        """Texels that had at least one bad channel."""
        return self.bad_texels.get("any", sum(self.bad_texels.values()))

    @property
    def shape(self) -> tuple[int, int]:
        return self.rgb.shape[0], self.rgb.shape[1]


class DeferredTexture(Texture):
    """
    A :class:`Texture` whose facts are known (from an earlier decode of the
    same bytes) and whose pixels are decoded by ``load()`` when first read:
    a run that needs only the facts never decodes. ``load`` returns the
    ``(H, W, 3)`` texels; its shape must be ``shape``.

    >>> texture = DeferredTexture((2, 4), lambda: np.ones((2, 4, 3), np.float32), channels="R,G,B")
    >>> texture.shape, texture.decoded, float(texture.rgb.sum()), texture.decoded
    ((2, 4), False, 24.0, True)
    """

    def __init__(self, shape: tuple[int, int], load, **facts):
        self._size, self._load, self._rgb = (int(shape[0]), int(shape[1])), load, None
        super().__init__(rgb=None, **facts)

    @property
    def rgb(self) -> np.ndarray:
        if self._rgb is None:
            pixels = self._load()
            if pixels.shape[:2] != self._size:
                raise BadInputError(f"the texture decoded as {pixels.shape[1]}x{pixels.shape[0]}, not the "
                                    f"{self._size[1]}x{self._size[0]} it was; run again")
            self._rgb = pixels
        return self._rgb

    @rgb.setter
    def rgb(self, value) -> None:  # the dataclass's __init__ sets it (None: not decoded yet)
        if value is not None:
            self._rgb = value

    @property
    def decoded(self) -> bool:
        """Whether the pixels have been decoded."""
        return self._rgb is not None

    @property
    def shape(self) -> tuple[int, int]:
        return self._size


def constant_texture() -> Texture:
    """A texture of ones: the radiance of a dome is then its colour × intensity."""
    rgb = np.broadcast_to(np.float32(1.0), CONSTANT_TEXTURE_SIZE + (3,))
    return Texture(rgb=rgb, channels="constant")


def load_texture(source: str | bytes, name: str | None = None, *, bad_texels: str = "zero",
                 layer: str | None = None) -> Texture:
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
    layer
        The layer (or part) to read, by name (``--layer NAME``); by default
        the one the rule of this module chooses. ``""`` is the unprefixed
        channels.

    Returns
    -------
    Texture

    Raises
    ------
    BadInputError
        Missing, unreadable, corrupt, empty, deep or channel-less files; no
        such ``layer``, or several layers and none the whole image; bad
        texels under ``bad_texels="error"``.
    """
    if bad_texels not in BAD_TEXEL_POLICIES:
        raise BadInputError(f"--bad-texels must be one of {', '.join(BAD_TEXEL_POLICIES)}, not {bad_texels!r}")
    if name is None:
        name = source if isinstance(source, str) else "<bytes>"
    if isinstance(source, str):
        require_file(source, "texture", name)
    if isinstance(source, str) and not source.lower().endswith(".exr"):
        pixels, chosen = read_with_openimageio(source, name, layer)
        pixels, counts = repair_bad_texels(pixels, bad_texels, name)
        return Texture(rgb=np.broadcast_to(pixels, pixels.shape[:2] + (3,)), channels=chosen.description,
                       bad_texels=counts, layer=chosen.name or None)
    messages: list[str] = []
    with captured_stderr(messages, descriptors=(1, 2)):
        decoded = decode_exr(source, name, layer)
    problem = library_error(messages)
    if problem is not None or decoded is None:
        raise BadInputError(
            f"EXR texture {name!r} is corrupt or truncated: {problem or 'no image data'}"
        )
    pixels, header = decoded.pixels, decoded.header
    pixel_type = "half" if pixels.dtype == np.float16 else "float"
    windows = data_and_display_windows(header)
    if windows is not None:  # placed in a float32 display window: the one conversion of half data
        pixels = in_display_window(pixels, *windows, dtype=np.float32)
    if pixels.shape[0] == 0 or pixels.shape[1] == 0:
        raise BadInputError(f"texture {name!r} has no pixels ({pixels.shape[1]}x{pixels.shape[0]})")
    # Half data decoded as such: one conversion (on every core), then fast float32 maths.
    pixels = as_float32(pixels)
    pixels, counts = repair_bad_texels(pixels, bad_texels, name)
    # A luminance channel stands for all three without being copied.
    rgb = np.broadcast_to(pixels, pixels.shape[:2] + (3,))
    chromaticities = header.get("chromaticities")
    if chromaticities is not None:
        chromaticities = tuple(float(c) for c in np.asarray(chromaticities, np.float64).ravel())
    return Texture(rgb=rgb, channels=decoded.layer.description, envmap=envmap_hint(header), bad_texels=counts,
                   chromaticities=chromaticities, layer=decoded.layer.name or None,
                   part=decoded.layer.part if decoded.multipart else None, pixel_type=pixel_type)

"""
Other HDR formats than EXR (Radiance ``.hdr``, float TIFF …) through
OpenImageIO, the ``oiio`` extra.
"""

from __future__ import annotations

import os

import numpy as np

from usdlightcut.errors import BadInputError
from usdlightcut.texture.layers import LUMINANCE, LUMINANCE_CHROMA, RGB, Layer, choose_layer, layers_of
from usdlightcut.texture.yca import decode_yca

__all__ = ["read_with_openimageio"]


def _unnamed_layer(name: str, names: list[str]) -> Layer:
    """Channels with other names than R, G, B, Y: the first three are RGB, a single one luminance."""
    if len(names) >= 3:
        return Layer(0, "", "", "", RGB, tuple(names[:3]))
    if len(names) == 1:
        return Layer(0, "", "", "", LUMINANCE, tuple(names))
    return choose_layer([("", names)], name)  # refused, naming the channels


def read_with_openimageio(path: str, name: str, layer: str | None = None) -> tuple[np.ndarray, Layer]:
    """
    The pixels of a non-EXR image via OpenImageIO, ``(H, W, 3)`` or
    ``(H, W, 1)`` for luminance, and the layer read (chosen as in an EXR).
    """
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
    if layer is None and not layers_of([("", names)]):
        chosen = _unnamed_layer(name, names)
    else:
        chosen = choose_layer([("", names)], name, layer)
    indices = [names.index(n) for n in chosen.channels]
    if chosen.kind == LUMINANCE_CHROMA:  # full resolution: the formats OpenImageIO reads here do not subsample
        chroma = dict(zip(chosen.channels[1:], indices[1:]))
        ry, by = (pixels[..., chroma[c]] if c in chroma else None
                  for c in (chosen.channels[0][:-1] + "RY", chosen.channels[0][:-1] + "BY"))
        return decode_yca(pixels[..., indices[0]], ry, by, None), chosen
    if indices == list(range(len(indices))):
        return pixels[..., : len(indices)], chosen
    return pixels[..., indices], chosen

"""
Other HDR formats than EXR (Radiance ``.hdr``, float TIFF …) through
OpenImageIO, the ``oiio`` extra.
"""

from __future__ import annotations

import os

import numpy as np

from usdlightcut.errors import BadInputError
from usdlightcut.texture.exr import no_channels, select_channels

__all__ = ["read_with_openimageio"]


def read_with_openimageio(path: str, name: str):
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
    chosen = select_channels(names)
    if chosen is None:
        if spec.nchannels >= 3:  # unnamed channels: the first three are RGB
            chosen = (names[:3], ",".join(names[:3]))
        elif spec.nchannels == 1:
            chosen = (names[:1], names[0] if names else "Y")
        else:
            no_channels(name, names)
    wanted, used = chosen
    indices = [names.index(n) for n in wanted]
    pixels = pixels[..., indices] if indices != list(range(len(indices))) else pixels[..., : len(indices)]
    return pixels, used, {}

"""
OpenEXR decoding: the header first, then only the channels chosen by name
(see :mod:`usdlightcut.texture` for the rules).
"""

from __future__ import annotations

import io

import numpy as np

from usdlightcut.errors import BadInputError

__all__ = ["decode_exr", "select_channels", "no_channels", "library_error", "data_and_display_windows",
           "in_display_window", "envmap_hint"]


def library_error(lines: list[str]) -> str | None:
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


def select_channels(names: list[str]) -> tuple[list[str], str] | None:
    """
    The channels to read among ``names``: three for RGB, one for luminance;
    and how to describe them. None if there is nothing RGB-like.

    Examples
    --------
    >>> select_channels(["A", "B", "G", "R", "Z"])
    (['R', 'G', 'B'], 'R,G,B')
    >>> select_channels(["diffuse.B", "diffuse.G", "diffuse.R", "N.x"])
    (['diffuse.R', 'diffuse.G', 'diffuse.B'], 'diffuse.R,diffuse.G,diffuse.B')
    >>> select_channels(["Y"]), select_channels(["Z"])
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


def data_and_display_windows(header: dict):
    """(data window, display window) as ((x0, y0), (x1, y1)) pairs, or None."""
    try:
        data, display = header["dataWindow"], header["displayWindow"]
        data = tuple(map(int, data[0])), tuple(map(int, data[1]))
        display = tuple(map(int, display[0])), tuple(map(int, display[1]))
    except (KeyError, TypeError, ValueError, IndexError):
        return None
    return None if data == display else (data, display)


def in_display_window(pixels: np.ndarray, data, display) -> np.ndarray:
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


def decode_exr(source: str | bytes, name: str):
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
            chosen = select_channels(names)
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
            no_channels(name, [n for names, _ in parts for n in names])
    with _open_exr(source, name) as exr:
        try:
            all_names: list[str] = []
            for part in exr.parts:
                names = _flat_names(part)
                all_names.extend(names)
                chosen = select_channels(names)
                if chosen is not None:
                    wanted, used = chosen
                    return _group_pixels(part.channels, wanted), used, dict(part.header)
        except Exception as error:
            raise BadInputError(f"cannot decode EXR texture {name!r}: {error}") from None
    if not all_names:
        return None
    no_channels(name, all_names)


def _flat_names(part) -> list[str]:
    """Channel names of a part from its header (groups such as ``RGB`` expanded)."""
    names = sorted(channel.name for channel in part.header.get("channels", []))
    return names or sorted(part.channels)


def no_channels(name: str, names: list[str]):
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

"""
Colour spaces of environment textures
=====================================

-   :func:`resolve_color_space`: which colour space a dome texture is in,
    and the luminance weights that follow from it.
-   :func:`luminance_weights_from_chromaticities`: weights from an EXR
    ``chromaticities`` header.
-   :func:`encode_srgb`: linear [0, 1] to the sRGB transfer function, for
    the pictures (the preview and the render check's images).

The median cut balances luminance, so the weights must be those of the
texture's own primaries and white point (the Y row of its RGB → XYZ
matrix), not BT.709's for every texture. In order: ``--colorspace``; a
``colorSpace`` authored on ``inputs:texture:file``; the EXR
``chromaticities``; else ``lin_rec709``. colour-science derives the
matrices. The lights' colours are in that same colour space (the
texture's, which a renderer takes to be its rendering space unless told
otherwise); a named non-Rec.709 space is written as ``colorSpace``
metadata (its ``Gf.ColorSpace`` name, e.g. ``lin_ap1_scene``) on every
light's ``inputs:color``; a space known only from EXR chromaticities gets
no label.

A space whose luminance has a negative weight (ACES2065-1's blue primary
lies outside the spectral locus, with Y < 0) is balanced with that weight's
magnitude, renormalised (for ACES2065-1: 0.301, 0.636, 0.063): a texel must
never carry negative "energy" in the cut or the fit, nor zero energy while
it emits (its light would be dropped). Only the balance (which texels share
a region) and the fit's objective use the weights; every light still
carries the RGB sums of its texels, and the fit keeps every channel's
energy, so nothing is lost.
"""

from __future__ import annotations

import warnings

import numpy as np

from usdlightcut.errors import BadInputError

__all__ = ["BT709_LUMINANCE", "COLOR_SPACES", "DEFAULT_COLOR_SPACE", "resolve_color_space", "luminance_weights",
           "luminance_weights_from_chromaticities", "encode_srgb"]

#: Rec. ITU-R BT.709-6 item 3.3: Y = 0.2126 R + 0.7152 G + 0.0722 B.
BT709_LUMINANCE = np.array([0.2126, 0.7152, 0.0722])

DEFAULT_COLOR_SPACE = "lin_rec709"

#: The ``colorSpace`` label (a ``Gf.ColorSpace`` name) written on the
#: lights' colours for each accepted name.
USD_LABELS = {
    "ITU-R BT.709": "lin_rec709_scene",
    "ACEScg": "lin_ap1_scene",
    "ITU-R BT.2020": "lin_rec2020_scene",
    "ACES2065-1": "lin_ap0_scene",
    "P3-D65": "lin_p3d65_scene",
}

#: Names accepted (lower case; USD / OCIO usage) → colour-science's.
COLOR_SPACES = {
    "lin_rec709": "ITU-R BT.709",
    "lin_srgb": "ITU-R BT.709",
    "lin_rec709_scene": "ITU-R BT.709",
    "acescg": "ACEScg",
    "lin_ap1": "ACEScg",
    "lin_ap1_scene": "ACEScg",
    "aces2065-1": "ACES2065-1",
    "lin_ap0": "ACES2065-1",
    "lin_rec2020": "ITU-R BT.2020",
    "lin_rec2020_scene": "ITU-R BT.2020",
    "lin_p3d65": "P3-D65",
    "lin_p3d65_scene": "P3-D65",
}


def _colour():
    # colour-science warns on import about optional SciPy/Matplotlib features,
    # sets numpy's print options for the whole process, and puts stand-ins
    # (mocks) for missing SciPy/Matplotlib into sys.modules, where a host's
    # own `import scipy` would find them: undo all three.
    import sys
    from unittest import mock

    before = set(sys.modules)
    options = np.get_printoptions()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import colour
    np.set_printoptions(**options)
    for name in set(sys.modules) - before:
        if isinstance(sys.modules.get(name), mock.Mock):
            del sys.modules[name]
    return colour


def _checked(weights: np.ndarray, name: str) -> np.ndarray:
    """
    The Y row as balancing weights, summing to 1. A negative weight is taken
    as its magnitude: set to 0, a pure-blue region would weigh nothing and
    make no light, and its energy would be lost.
    """
    weights = np.abs(np.asarray(weights, np.float64))
    if not weights.sum() > 0:
        raise BadInputError(f"colour space {name}: its luminance weights are not positive")
    return weights / weights.sum()


def luminance_weights(name: str) -> np.ndarray:
    """
    Luminance weights of a named colour space.

    Examples
    --------
    >>> luminance_weights("lin_rec709").round(4).tolist()
    [0.2126, 0.7152, 0.0722]
    >>> luminance_weights("ACEScg").round(4).tolist()
    [0.2722, 0.6741, 0.0537]
    >>> luminance_weights("ACES2065-1").round(4).tolist()  # Y = 0.344 R + 0.728 G − 0.072 B
    [0.3006, 0.6364, 0.063]
    """
    key = name.lower()
    if key == DEFAULT_COLOR_SPACE:
        return BT709_LUMINANCE.copy()
    if key not in COLOR_SPACES:
        raise BadInputError(
            f"unknown colour space {name!r}; known: {', '.join(sorted(set(COLOR_SPACES)))}"
        )
    space = _colour().RGB_COLOURSPACES[COLOR_SPACES[key]]
    return _checked(np.asarray(space.matrix_RGB_to_XYZ)[1], name)


def luminance_weights_from_chromaticities(chromaticities) -> np.ndarray:
    """Weights from an EXR ``chromaticities`` (red, green, blue, white xy)."""
    values = np.asarray(chromaticities, np.float64).reshape(4, 2)
    matrix = _colour().normalised_primary_matrix(values[:3], values[3])
    return _checked(np.asarray(matrix)[1], "of the EXR chromaticities")


def _is_rec709(chromaticities) -> bool:
    rec709 = np.array([0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290])
    return bool(np.allclose(np.asarray(chromaticities, np.float64), rec709, atol=1e-4))


def resolve_color_space(override: str | None, authored: str | None, chromaticities) -> tuple[str, np.ndarray, str]:
    """
    ``(name, luminance weights, where it came from)`` for a texture.

    Examples
    --------
    >>> name, weights, source = resolve_color_space(None, None, None)
    >>> name, source
    ('lin_rec709', 'default')
    """
    if override:
        return override, luminance_weights(override), "--colorspace"
    if authored:
        return authored, luminance_weights(authored), "colorSpace on inputs:texture:file"
    if chromaticities is not None:
        if _is_rec709(chromaticities):
            return DEFAULT_COLOR_SPACE, BT709_LUMINANCE.copy(), "EXR chromaticities"
        return "EXR chromaticities", luminance_weights_from_chromaticities(chromaticities), "EXR chromaticities"
    return DEFAULT_COLOR_SPACE, BT709_LUMINANCE.copy(), "default"


def encode_srgb(linear: np.ndarray) -> np.ndarray:
    """
    The sRGB encoding (IEC 61966-2-1) of linear values, clipped to [0, 1]
    first: ``12.92·x`` up to 0.0031308, else ``1.055·x^(1/2.4) − 0.055``.

    colour-science has it (``colour.models.eotf_inverse_sRGB``, the same
    numbers), but importing colour-science takes 0.44 s (measured; more
    than the preview it would serve) and needs the care of :func:`_colour`;
    the formula is two lines.

    Examples
    --------
    >>> encode_srgb(np.array([-1.0, 0.0031308, 0.18, 1.0, 2.0])).round(6).tolist()
    [0.0, 0.04045, 0.461356, 1.0, 1.0]
    """
    x = np.clip(linear, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)

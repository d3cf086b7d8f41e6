"""
Colour spaces of environment textures
=====================================

-   :func:`resolve_color_space`: which colour space a dome texture is in,
    and the luminance weights that follow from it.
-   :func:`luminance_weights_from_chromaticities`: weights from an EXR
    ``chromaticities`` header.
-   :func:`normalised_primary_matrix`: the RGB → XYZ matrix of primaries
    and a white point (SMPTE RP 177).
-   :func:`encode_srgb`: linear [0, 1] to the sRGB transfer function, for
    the pictures (the preview and the render check's images).

The median cut balances luminance, so the weights must be those of the
texture's own primaries and white point (the Y row of its RGB → XYZ
matrix), not BT.709's for every texture. In order: ``--colorspace``; a
``colorSpace`` authored on ``inputs:texture:file``; the EXR
``chromaticities``; else ``lin_rec709``. The matrices are derived here from
the primaries and white points of the standards (:data:`CHROMATICITIES`),
with numpy: importing colour-science for one 3×3 matrix cost 0.6–16 s of
start-up (its own dependencies), and the tests check the matrices against
its. The lights' colours are in that same colour space (the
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

import numpy as np

from usdlightcut.errors import BadInputError

__all__ = ["BT709_LUMINANCE", "CHROMATICITIES", "COLOR_SPACES", "DEFAULT_COLOR_SPACE", "resolve_color_space",
           "luminance_weights", "luminance_weights_from_chromaticities", "normalised_primary_matrix", "encode_srgb"]

#: Rec. ITU-R BT.709-6 item 3.3: Y = 0.2126 R + 0.7152 G + 0.0722 B.
BT709_LUMINANCE = np.array([0.2126, 0.7152, 0.0722])

DEFAULT_COLOR_SPACE = "lin_rec709"

#: CIE 1931 xy of the red, green and blue primaries and of the white point
#: (the layout of an EXR ``chromaticities`` header), by colour-science's
#: name of the space.
CHROMATICITIES = {
    # Rec. ITU-R BT.709-6, items 1.3 and 1.4; white D65.
    "ITU-R BT.709": (0.640, 0.330, 0.300, 0.600, 0.150, 0.060, 0.3127, 0.3290),
    # Rec. ITU-R BT.2020-2, table 3, items 3.3 and 3.4; white D65.
    "ITU-R BT.2020": (0.708, 0.292, 0.170, 0.797, 0.131, 0.046, 0.3127, 0.3290),
    # ACES AP1, Academy S-2014-004 (ACEScg); the ACES white, about D60.
    "ACEScg": (0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767),
    # ACES AP0, SMPTE ST 2065-1:2012; the same white.
    "ACES2065-1": (0.7347, 0.2653, 0.0000, 1.0000, 0.0001, -0.0770, 0.32168, 0.33767),
    # The DCI-P3 primaries (SMPTE RP 431-2) with the D65 white, SMPTE EG 432-1:2010.
    "P3-D65": (0.680, 0.320, 0.265, 0.690, 0.150, 0.060, 0.3127, 0.3290),
}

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


def normalised_primary_matrix(chromaticities) -> np.ndarray:
    """
    The RGB → XYZ matrix of the primaries and white point ``chromaticities``
    (red, green, blue, white xy: 8 floats), normalised so that RGB = 1 is
    the white with Y = 1 (SMPTE RP 177-1993, section 3.3).

    The columns of P are the primaries' XYZ with Y = 1, ``(x/y, 1,
    (1 − x − y)/y)``; W is the white's; the scales S = P⁻¹ W make the
    primaries add up to the white, and M = P · diag(S). Its Y row is the
    luminance of each primary.

    Raises
    ------
    BadInputError
        The primaries are not independent (P is singular) or a y is 0.

    Examples
    --------
    >>> normalised_primary_matrix(CHROMATICITIES["ITU-R BT.709"])[1].round(4).tolist()
    [0.2126, 0.7152, 0.0722]
    >>> normalised_primary_matrix(CHROMATICITIES["ITU-R BT.709"]).sum(axis=1).round(4).tolist()  # D65
    [0.9505, 1.0, 1.0891]
    """
    xy = np.asarray(chromaticities, np.float64).reshape(4, 2)
    x, y = xy[:, 0], xy[:, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        xyz = np.stack([x / y, np.ones(4), (1.0 - x - y) / y])  # columns: red, green, blue, white
    primaries, white = xyz[:, :3], xyz[:, 3]
    if not np.all(np.isfinite(xyz)) or np.linalg.matrix_rank(primaries) < 3:
        raise BadInputError(f"chromaticities {xy.ravel().tolist()} define no RGB space")
    scales = np.linalg.solve(primaries, white)
    return primaries * scales[None, :]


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
    return _checked(normalised_primary_matrix(CHROMATICITIES[COLOR_SPACES[key]])[1], name)


def luminance_weights_from_chromaticities(chromaticities) -> np.ndarray:
    """
    Weights from an EXR ``chromaticities`` (red, green, blue, white xy).

    Examples
    --------
    >>> luminance_weights_from_chromaticities(CHROMATICITIES["ITU-R BT.2020"]).round(4).tolist()
    [0.2627, 0.678, 0.0593]
    """
    return _checked(normalised_primary_matrix(chromaticities)[1], "of the EXR chromaticities")


def _is_rec709(chromaticities) -> bool:
    rec709 = np.array(CHROMATICITIES["ITU-R BT.709"])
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
    numbers), but importing colour-science takes 0.44 s or more (measured;
    more than the preview it would serve); the formula is two lines.

    Examples
    --------
    >>> encode_srgb(np.array([-1.0, 0.0031308, 0.18, 1.0, 2.0])).round(6).tolist()
    [0.0, 0.04045, 0.461356, 1.0, 1.0]
    """
    x = np.clip(linear, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)

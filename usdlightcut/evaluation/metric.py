"""
The error metric: relative RMS of luminance
===========================================

-   :func:`irradiance_error`: how far an approximation is from the truth,
    over a set of shading points, in luminance and per channel.
-   :func:`sampling_error`: how far that relRMS may be from the one over
    every point, when the points are a sample.

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

from usdlightcut.core.colour import BT709_LUMINANCE

__all__ = ["irradiance_error", "sampling_error"]


def irradiance_error(reference: np.ndarray, approximation: np.ndarray, weights: np.ndarray = BT709_LUMINANCE) -> dict:
    """
    Errors of ``approximation`` against ``reference`` (``(K, 3)`` RGB):
    ``relRMS`` (RMS error over RMS reference, in luminance), ``maxRel``
    (largest relative luminance error where the reference exceeds 1% of its
    maximum) and ``relRMSrgb`` (relRMS per channel); luminance with
    ``weights`` (the texture's colour space). Against a reference without
    light the errors are NaN and ``undefined`` is True.

    Examples
    --------
    >>> e = irradiance_error(np.ones((4, 3)), np.full((4, 3), 1.01))
    >>> round(e["relRMS"], 12), round(e["maxRel"], 12)
    (0.01, 0.01)
    """
    if np.shape(reference) != np.shape(approximation):
        raise ValueError(f"reference {np.shape(reference)} and approximation {np.shape(approximation)} differ in shape")
    y_ref = reference @ weights
    y_app = approximation @ weights
    rms = float(np.sqrt(np.mean(y_ref**2))) if y_ref.size else 0.0
    if not rms > 0:
        # Against no light at all, a relative error means nothing: never report it as 0 (perfect).
        return {"relRMS": float("nan"), "maxRel": float("nan"), "relRMSrgb": [float("nan")] * 3, "undefined": True}
    rel_rms = float(np.sqrt(np.mean((y_app - y_ref) ** 2)) / rms)
    mask = y_ref > 0.01 * y_ref.max()
    max_rel = float(np.max(np.abs(y_app - y_ref)[mask] / y_ref[mask])) if np.any(mask) else 0.0
    channel_rms = np.sqrt(np.mean(reference**2, axis=0))
    channel_err = np.sqrt(np.mean((approximation - reference) ** 2, axis=0))
    rgb = [float(e / r) if r > 0 else 0.0 for e, r in zip(channel_err, channel_rms)]
    return {"relRMS": rel_rms, "maxRel": max_rel, "relRMSrgb": rgb}


def sampling_error(truth: np.ndarray, approximation: np.ndarray, weights: np.ndarray, count: int) -> float:
    """
    Standard error of the relRMS (luminance) of ``approximation`` against
    ``truth`` (rows: the sample's points, ``count`` draws of ``len/count``
    rows each, row ``k`` in draw ``k % count``: the glossy effect's normals
    with all their views, the shadow's ground points one each), by the delta
    method as if the draws were independent; NaN where the truth has no
    light.

    Examples
    --------
    Half the normals see their radiance 10 % high, half exact: relRMS
    R = √(0.01/2) and SE = SD(a − R²b)/(√K·2R) with a − R²b = ±0.005.

    >>> truth = np.ones((4, 3))
    >>> rig = truth * np.array([1.1, 1.0, 1.1, 1.0])[:, None]
    >>> r = np.sqrt(0.005)
    >>> bool(np.isclose(sampling_error(truth, rig, np.full(3, 1 / 3), 4), np.std([0.005, -0.005] * 2, ddof=1) / (2 * 2 * r)))
    True
    """
    reference, approximated = truth @ weights, approximation @ weights
    error = ((approximated - reference) ** 2).reshape(-1, count).sum(axis=0)
    squared = (reference**2).reshape(-1, count).sum(axis=0)
    if not squared.mean() > 0:
        return float("nan")
    ratio = error.mean() / squared.mean()
    if ratio == 0.0:
        return 0.0
    spread = np.std(error - ratio * squared, ddof=1) / math.sqrt(count) / squared.mean()
    return float(spread / (2.0 * math.sqrt(ratio)))

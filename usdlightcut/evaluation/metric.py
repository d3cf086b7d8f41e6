"""
The error metric: relative RMS of luminance
===========================================

-   :func:`irradiance_error`: how far an approximation is from the truth,
    over a set of shading points, in luminance and per channel.

This module knows nothing of USD.
"""

from __future__ import annotations

import numpy as np

from usdlightcut.core.colour import BT709_LUMINANCE

__all__ = ["irradiance_error"]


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

"""
The dome's rotation from its transform
======================================

-   :func:`linear_part`: the 3×3 linear part of a ``Gf.Matrix4d``.
-   :func:`orthogonal_factor`: its rotation, scale and shear removed (the
    orthogonal polar factor), after refusing NaN, ±inf and degenerate
    scales, and scaling it exactly into range first.
-   :func:`pole_axis_rotation`: DomeLight_1's pole axis.
"""

from __future__ import annotations

import numpy as np
from pxr import Usd, UsdGeom, UsdLux

from usdlightcut.errors import BadInputError
from usdlightcut.usd.orientation import power_of_two_scaled

__all__ = ["linear_part", "checked_linear", "orthogonal_factor", "pole_axis_rotation"]


def linear_part(matrix) -> np.ndarray:
    """3×3 linear part of a Gf.Matrix4d, for column vectors (Gf is row-vector)."""
    return np.array([[matrix[i][j] for j in range(3)] for i in range(3)]).T


def checked_linear(linear: np.ndarray, what: str) -> np.ndarray:
    """
    ``linear`` scaled by a power of two into a range where no product
    under- or overflows (:func:`usdlightcut.usd.orientation.power_of_two_scaled`),
    after refusing NaN, ±inf and a scale lost to underflow.
    """
    if not np.all(np.isfinite(linear)):
        raise BadInputError(f"{what}: its local-to-world transform is not finite (NaN or inf, or a scale "
                            "beyond a double)")
    if not np.max(np.abs(linear)) > np.finfo(np.float64).tiny:
        raise BadInputError(f"{what} has a degenerate (zero-scale) transform")
    return power_of_two_scaled(linear)


def orthogonal_factor(linear: np.ndarray, what: str) -> np.ndarray:
    u, singular, vt = np.linalg.svd(checked_linear(linear, what))
    if singular[-1] <= 1e-12 * singular[0]:
        raise BadInputError(f"{what} has a degenerate (zero-scale) transform")
    return u @ vt


def pole_axis_rotation(stage: Usd.Stage, dome: UsdLux.DomeLight_1) -> np.ndarray:
    """
    DomeLight_1's pole axis: "Z" (or "scene" on a Z-up stage) turns the
    texture's top from +Y to +Z by +90° about X before the dome's transform.
    """
    pole = dome.GetPoleAxisAttr().Get() or "scene"
    z_up = pole == "Z" or (pole == "scene" and UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z)
    if not z_up:
        return np.eye(3)
    return np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])

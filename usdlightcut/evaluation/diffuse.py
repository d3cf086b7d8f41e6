"""
The diffuse effect: irradiance on every normal
==============================================

-   :func:`environment_irradiance`: the dome's ``E(n) = ∫ L max(0, n·ω) dω``.
-   :func:`lights_irradiance`: the lights', each a uniform cone.
-   :class:`DiffuseTruth`: the dome's irradiance on :data:`DIFFUSE_NORMALS`
    normals, against which rigs are measured.

**Aggregation and its error.** Each block keeps its vector irradiance
``M_b = Σ L Δω d``, so ``Σ_b max(0, n·M_b)`` is exact for every block
wholly above or below the horizon of n; a block the horizon crosses errs by
at most its energy times ``sin`` of its angular size, which bounds the
error (``bound``: a worst case, far above the error itself).

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

from usdlightcut.core.irradiance import block_size, cap_irradiance, moment_irradiance
from usdlightcut.core.rig import DistantLight
from usdlightcut.evaluation.blocks import BlockSums, block_moments
from usdlightcut.evaluation.directions import sphere_normals
from usdlightcut.evaluation.effect import Dome, RigLighting
from usdlightcut.evaluation.metric import irradiance_error

__all__ = ["DIFFUSE_NORMALS", "DIFFUSE_CELLS", "environment_irradiance", "lights_irradiance", "DiffuseTruth"]

#: Normals the diffuse effect is measured on.
DIFFUSE_NORMALS = 1500
#: Blocks of the texture for the diffuse truth.
DIFFUSE_CELLS = 1 << 17


def environment_irradiance(
    rgb: np.ndarray,
    normals: np.ndarray,
    *,
    scale: np.ndarray | None = None,
    rotation: np.ndarray | None = None,
    block: int = 1,
    single: bool = False,
    sums: BlockSums | None = None,
) -> tuple[np.ndarray, float]:
    """
    Irradiance ``E(n) = ∫ L(ω) max(0, n·ω) dω`` of a latlong environment.

    Parameters
    ----------
    rgb
        ``(H, W, 3)`` texture.
    normals
        ``(K, 3)`` unit normals in the world frame.
    scale
        RGB factor from texture to radiance.
    rotation
        Dome-to-world rotation.
    block
        Texels per block side (1 = exact per texel).
    single
        float32 products summed in float64 (relative rounding about 1e-7,
        far below a block's aggregation error; half the time).
    sums
        The map's :class:`BlockSums`, when it has them.

    Returns
    -------
    tuple
        ``(E, bound)``: ``(K, 3)`` RGB irradiance and a bound on the block
        aggregation's error relative to the environment's total energy.

    Examples
    --------
    A constant dome of radiance L gives πL to every normal:

    >>> E, bound = environment_irradiance(np.ones((64, 128, 3)), sphere_normals(8))
    >>> bool(np.allclose(E, np.pi, rtol=1e-3))
    True
    """
    scale = np.ones(3) if scale is None else np.asarray(scale, np.float64)
    rotation = np.eye(3) if rotation is None else np.asarray(rotation, np.float64)
    block = max(1, int(block))
    _, moment = block_moments(rgb, scale, block, sums)
    normals_local = np.asarray(normals, np.float64) @ rotation  # n·(R m) = (Rᵀn)·m
    result = moment_irradiance(normals_local, moment, single=single)
    block_angle = block * math.pi / rgb.shape[0]
    bound = math.sin(min(block_angle * math.sqrt(2.0), math.pi / 2)) if block > 1 else 0.0
    return result, bound


def lights_irradiance(lights: list[DistantLight], normals: np.ndarray) -> np.ndarray:
    """
    Irradiance of distant lights on each normal, each light a cone of
    uniform radiance (``inputs:angle``) normalised so that a surface facing
    it receives E⊥ (``inputs:normalize = true``): the closed form of
    :func:`usdlightcut.core.irradiance.cap_irradiance`.

    Examples
    --------
    >>> from usdlightcut.core.rig import Region
    >>> light = DistantLight(np.array([0.0, 1.0, 0.0]), np.ones(3), 0.0, Region(0, 1, 0, 1), 1.0)
    >>> lights_irradiance([light], np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]))[:, 0].tolist()
    [1.0, 0.0]
    """
    normals = np.asarray(normals, np.float64)
    if not lights:
        return np.zeros((len(normals), 3))
    directions = np.array([light.direction for light in lights], np.float64)
    half_angle = np.radians([light.angle for light in lights]) / 2.0
    illuminance = np.array([light.illuminance for light in lights], np.float64)
    return cap_irradiance(normals @ directions.T, half_angle) @ illuminance


class DiffuseTruth:
    """
    The dome's irradiance on :data:`DIFFUSE_NORMALS` normals from blocks of
    about ``fraction ×`` :data:`DIFFUSE_CELLS` (float32 products: rounding
    1e-7 relative), checked against blocks twice as large.
    """

    cells = DIFFUSE_CELLS

    def __init__(self, dome: Dome, fraction: float):
        height, width = dome.rgb.shape[:2]
        self.weights = dome.luminance_weights
        self.normals = sphere_normals(DIFFUSE_NORMALS)
        block = block_size(height, width, int(DIFFUSE_CELLS * fraction))
        at = dict(scale=dome.scale, rotation=dome.rotation, single=True, sums=dome.sums)
        self.irradiance, bound = environment_irradiance(dome.rgb, self.normals, block=block, **at)
        coarse, _ = environment_irradiance(dome.rgb, self.normals, block=2 * block, **at)
        rms = float(np.sqrt(np.mean((self.irradiance @ self.weights) ** 2)))
        self.aggregation = {
            "quarterBlocksChange": irradiance_error(self.irradiance, coarse)["relRMS"],
            # The bound is relative to the dome's energy; the error, to the RMS irradiance.
            "bound": bound * dome.energy / rms if rms > 0 else 0.0,
            "texelsPerBlock": block,
        }

    def measure(self, rig: RigLighting, report: dict) -> dict:
        """``diffuse``: the lights' irradiance plus the dome's diffuse share, against the truth."""
        approximation = lights_irradiance(rig.lights, self.normals) + rig.dome_diffuse * self.irradiance
        return {"diffuse": irradiance_error(self.irradiance, approximation, self.weights)}

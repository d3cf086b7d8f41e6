"""
The diffuse effect: irradiance on every normal
==============================================

-   :func:`environment_irradiance`: the dome's ``E(n) = ∫ L max(0, n·ω) dω``.
-   :func:`lights_irradiance`: the lights', each a uniform cone.
-   :class:`DiffuseTruth`: the dome's irradiance on :data:`DIFFUSE_NORMALS`
    normals, with a certified bound, against which rigs are measured.

**Aggregation and its error.** Each block keeps its vector irradiance
``M_b = Σ L Δω d``, so ``Σ_b max(0, n·M_b)`` is exact for every block
wholly above or below the horizon of n; a block the horizon crosses errs by
at most the gap between the chord of ``max(0, x)`` over the range of ``n·d``
in its cap and the term itself (:class:`_Horizons`), at most its energy times
``sin`` of its angular size, which bounds the error (``bound``: a worst case,
far above the error itself).

This module knows nothing of USD.
"""

from __future__ import annotations

import math
import threading

import numpy as np

from usdlightcut.core.irradiance import cap_irradiance, moment_irradiance
from usdlightcut.core.rig import DistantLight
from usdlightcut.evaluation.blocks import BlockSums, block_moments
from usdlightcut.evaluation.cells import Cells, horizon_range, lit_above
from usdlightcut.evaluation.refinement import CertifiedTruth
from usdlightcut.evaluation.directions import sphere_normals
from usdlightcut.evaluation.effect import Dome, RigLighting
from usdlightcut.evaluation.metric import irradiance_error

__all__ = ["DIFFUSE_NORMALS", "DIFFUSE_CELLS", "environment_irradiance", "lights_irradiance", "DiffuseTruth"]

#: Normals the diffuse effect is measured on.
DIFFUSE_NORMALS = 1500
#: Blocks of the texture of :func:`environment_irradiance`'s default caller
#: before the truth's cells were certified (kept for the benchmarks).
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


class _Horizons:
    """
    Irradiance on each normal as a :class:`~usdlightcut.evaluation.cells.CellTruth`:
    a cell's term ``max(0, n·M)`` per channel is exact unless the normal's
    horizon crosses the cell's cap. Then every texel's ``x = n·d`` lies in
    ``[a, b]``, ``a = sin(e − δ) < 0 < b = sin(e + δ)`` (``e`` the elevation
    of the cap's centre above the horizon, ``δ`` its radius), and the chord
    of the convex ``max(0, x)`` over that interval lies above it, while
    Jensen puts the cell's term below the texels' sum:

        max(0, X) ≤ Σ_t E_t max(0, x_t) ≤ b (X − a E) / (b − a),

    ``E = Σ E_t`` and ``X = n·M = Σ E_t x_t`` the cell's energy and moment
    along n, per channel. The difference of the two sides is the share: at
    most ``E · min(−a, b)``, the energy of the thinner side's cap, and
    smaller the more of the cell's light is on one side.
    """

    def __init__(self, normals: np.ndarray, weights: np.ndarray):
        self.normals = normals  #: in the dome's frame
        self.points = len(normals)
        self.magnitudes = np.abs(np.asarray(weights, np.float64))  # the luminance of the channels' bounds
        # n·M of the last pairs asked, per thread: a round asks for their terms, then for their shares.
        self._last = threading.local()

    # np.take, not fancy indexing: the same rows gathered, several times faster for rows of a 2-D array.
    def _along(self, cells: Cells, point: np.ndarray, cell: np.ndarray) -> np.ndarray:
        """``X = n·M`` per pair and channel ``(P, 3)``."""
        last = getattr(self._last, "pairs", None)
        if last is None or last[0] is not cells or last[1] is not point or last[2] is not cell:
            along = np.einsum("pk,pck->pc", np.take(self.normals, point, axis=0), np.take(cells.moment, cell, axis=0))
            self._last.pairs = last = (cells, point, cell, along)
        return last[3]

    def contributions(self, cells: Cells, point: np.ndarray, cell: np.ndarray) -> np.ndarray:
        return np.maximum(self._along(cells, point, cell), 0.0)

    def shares(self, cells: Cells, point: np.ndarray, cell: np.ndarray) -> np.ndarray:
        cosine = np.einsum("pk,pk->p", np.take(self.normals, point, axis=0), np.take(cells.centre, cell, axis=0))
        return self._shares(cosine, cells, point, cell)

    def all_contributions(self, cells: Cells) -> np.ndarray:
        return moment_irradiance(self.normals, cells.moment, single=True)

    def all_shares(self, cells: Cells) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        cosine = self.normals @ cells.centre.T
        point, cell = np.nonzero(np.abs(cosine) < np.sin(np.minimum(cells.radius, 0.5 * math.pi)))
        share = self._shares(cosine[point, cell], cells, point, cell)
        return point[share > 0], cell[share > 0], share[share > 0]

    def _shares(self, cosine: np.ndarray, cells: Cells, point: np.ndarray, cell: np.ndarray) -> np.ndarray:
        low, high = horizon_range(cosine, np.take(cells.radius, cell))
        crossed = (low < 0.0) & (high > 0.0)
        energy = np.take(cells.energy, cell, axis=0)
        along = self._along(cells, point, cell)
        gap = lit_above(along, energy, low, high) - np.maximum(along, 0.0)
        return np.where(crossed, gap @ self.magnitudes, 0.0)


class DiffuseTruth(CertifiedTruth):
    """
    The dome's irradiance on :data:`DIFFUSE_NORMALS` normals, summed over
    cells refined where a horizon crosses them until the certified bound
    (:class:`usdlightcut.evaluation.refinement.Refinement`) is at most the dome's
    ``accuracy``; the aggregation's ``bound`` is the one reached.
    """

    def __init__(self, dome: Dome, fraction: float, saved: dict | None = None):
        self.weights = dome.luminance_weights
        self.normals = sphere_normals(DIFFUSE_NORMALS)
        self._certify(dome, _Horizons(self.normals @ dome.rotation, dome.luminance_weights), saved)  # n·(R m) = (Rᵀn)·m

    def measure(self, rig: RigLighting, report: dict) -> dict:
        """``diffuse``: the lights' irradiance plus the dome's diffuse share, against the truth."""
        approximation = lights_irradiance(rig.lights, self.normals) + rig.dome_diffuse * self.irradiance
        return {"diffuse": irradiance_error(self.irradiance, approximation, self.weights)}

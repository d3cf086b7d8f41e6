"""
The shadow effect: a sphere's shadow on the ground
==================================================

-   :func:`ground_points`: the canonical occluder case, ground points
    around a unit sphere resting on the ground.
-   :func:`environment_shadow`, :func:`lights_shadow`: the ground's
    irradiance under the dome and under the lights, with exact ray–sphere
    visibility.
-   :class:`ShadowTruth`: the dome's, against which rigs are measured.

Both sides are point sources (:mod:`usdlightcut.evaluation.directions`);
the ground normal is the world's up.

This module knows nothing of USD.
"""

from __future__ import annotations

import math
import threading

import numpy as np

from usdlightcut.core.geometry import tangent_frame, unit
from usdlightcut.core.irradiance import block_size
from usdlightcut.evaluation.cells import GRID_CELLS, Cells
from usdlightcut.evaluation.diffuse import environment_irradiance, lights_irradiance
from usdlightcut.evaluation.refinement import CertifiedTruth
from usdlightcut.evaluation.directions import CONE_SAMPLES, dome_points, light_points
from usdlightcut.evaluation.effect import Dome, RigLighting
from usdlightcut.evaluation.metric import irradiance_error, sampling_error

__all__ = ["SHADOW_DISTANCES", "SHADOW_AZIMUTHS", "SHADOW_CELLS", "ground_points", "environment_shadow",
           "lights_shadow", "ShadowTruth"]

#: Distances from the sphere's contact point of the ground points, in radii.
SHADOW_DISTANCES = (0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0)
#: Ground points at each distance.
SHADOW_AZIMUTHS = 12
#: Blocks of the texture for the shadow truth (a shadow's edge needs them fine).
SHADOW_CELLS = 1 << 19


def ground_points(up: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    The canonical occluder case: ``(points, centre)`` — ground points
    (plane through the origin, normal ``up``) at :data:`SHADOW_DISTANCES`
    from the contact point of a unit sphere of centre ``up``.

    Examples
    --------
    >>> points, centre = ground_points(np.array([0.0, 0.0, 2.0]))
    >>> points.shape, centre.tolist(), bool(np.allclose(points[:, 2], 0))
    ((96, 3), [0.0, 0.0, 1.0], True)
    """
    up = unit(up)
    frame = tangent_frame(up)
    azimuth = 2.0 * math.pi * (np.arange(SHADOW_AZIMUTHS) + 0.5) / SHADOW_AZIMUTHS
    rho, phi = np.meshgrid(np.array(SHADOW_DISTANCES), azimuth, indexing="ij")
    local = np.stack([rho * np.cos(phi), rho * np.sin(phi), np.zeros_like(rho)], -1).reshape(-1, 3)
    return local @ frame.T, up.copy()


def _shadowed_irradiance(points, up, centre, directions, energies) -> np.ndarray:
    """``Σ_j E_j max(0, up·l_j) V(p, l_j)`` with V = 0 where the ray meets the unit sphere."""
    cosine = np.maximum(directions @ up, 0.0)
    result = np.zeros((len(points), 3))
    for index, point in enumerate(points):
        to_centre = centre - point
        along = directions @ to_centre
        blocked = (along > 0.0) & (to_centre @ to_centre - along * along < 1.0)
        result[index] = (cosine * ~blocked) @ energies
    return result


def environment_shadow(rgb, points, up, centre, *, scale, rotation, luminance_weights, cells=SHADOW_CELLS, sums=None):
    """Ground irradiance under the dome with the sphere's shadow (RGB per point)."""
    return _shadowed_irradiance(points, up, centre, *dome_points(rgb, scale, rotation, luminance_weights, cells, sums))


def lights_shadow(lights, points, up, centre, *, samples=CONE_SAMPLES):
    """Ground irradiance under the lights (uniform cones) with the sphere's shadow."""
    return _shadowed_irradiance(points, up, centre, *light_points(lights, samples))


#: Slack (relative to a cell's energy) on the moments' first-moment bounds of
#: :class:`_Silhouettes`: the block sums add float32 rounding (~1e-7) to them.
MOMENT_SLACK = 1e-6


class _Silhouettes:
    """
    The ground's irradiance at each point as a
    :class:`~usdlightcut.evaluation.cells.CellTruth`. A cell's term is
    ``max(0, up·M)`` per channel where its cap lies wholly outside the cone
    the sphere subtends (exact but across the ground's horizon, where it
    errs as a diffuse cell does), 0 where wholly inside (exact), and the
    middle of an interval that holds the texels' true sum where the
    sphere's silhouette crosses the cap (:meth:`_across`), its half-width
    the share.
    """

    def __init__(self, points, up, centre, rotation, weights):
        self.weights = np.abs(weights)
        to_centre = centre - points
        distance = np.linalg.norm(to_centre, axis=1)
        # Frame of the dome: d·(R u) = (Rᵀd)·u.
        self.axis = (to_centre / distance[:, None]) @ rotation
        self.cone = np.arcsin(np.minimum(1.0, 1.0 / distance))  # the unit sphere's angular radius
        self.up = up @ rotation
        self.points = len(points)
        # The last pairs' terms, per thread (a round's pairs come in two halves on two threads):
        # contributions and shares ask for the same pairs.
        self._last = threading.local()
        self._pairs: tuple | None = None

    def _terms(self, cells: Cells, point: np.ndarray, cell: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per pair: the RGB term ``(P, 3)`` and its share of the bound ``(P,)``."""
        # np.take, not fancy indexing: the same rows gathered, several times faster for rows of a 2-D array.
        radius, centre = cells.radius[cell], np.take(cells.centre, cell, axis=0)
        angle = np.arccos(np.clip(np.einsum("pk,pk->p", np.take(self.axis, point, axis=0), centre), -1.0, 1.0))
        elevation = np.arcsin(np.clip(centre @ self.up, -1.0, 1.0))
        cone = self.cone[point]
        # A one-texel cell (radius 0) is a point: wholly on one side.
        outside = (angle - radius > cone) | ((radius == 0) & (angle >= cone))
        inside = ~outside & ((angle + radius < cone) | (radius == 0))
        lit = np.einsum("k,pck->pc", self.up, np.take(cells.moment, cell, axis=0))
        term = np.where(outside[:, None], np.maximum(lit, 0.0), 0.0)
        # Wholly visible but across the ground's horizon: what of the cap may lie on the other side of it.
        beyond = np.sin(np.maximum(0.0, np.minimum(radius, 0.5 * math.pi) - np.abs(elevation)))
        share = np.where(outside & (np.abs(elevation) < radius), cells.luminance[cell] * beyond, 0.0)
        across = np.nonzero(~outside & ~inside)[0]
        if len(across):
            term[across], share[across] = self._across(cells, point[across], cell[across], radius[across],
                                                       angle[across], elevation[across])
        return term, share

    def _across(self, cells: Cells, point, cell, radius, angle, elevation) -> tuple[np.ndarray, np.ndarray]:
        """
        A cap the silhouette crosses: the middle and half-width (in
        luminance) of an interval of its texels' true sum ``T = Σ_vis e g``
        (``g = max(0, up·d)``, visible: ``x = axis·d ≤ s = cos σ``), per
        channel, from what the cell knows — its energy E, its moment's
        ``X = axis·M = Σ e x`` and the ranges of x and g over the cap:

        -   the blocked energy B and the visible one V = E − B are at most
            ``(X − x_lo E)/(s − x_lo)`` and ``(x_hi E − X)/(x_hi − s)``
            (Markov: ``Σ e (x − x_lo) ≥ (s − x_lo) B``, likewise V);
        -   ``T ≥ g_lo V`` and ``T ≤ g_hi V``; ``T = L − Σ_blocked e g``
            with the cell's lit ``L`` between ``max(0, up·M)`` and that plus
            what lies below the horizon.
        """
        energy, moment = np.take(cells.energy, cell, axis=0), np.take(cells.moment, cell, axis=0)
        axis = np.take(self.axis, point, axis=0)
        x_lo, x_hi = np.cos(np.minimum(angle + radius, math.pi)), np.cos(np.maximum(angle - radius, 0.0))
        s = np.cos(self.cone[point])
        first = np.einsum("pk,pck->pc", axis, moment)  # X per channel
        slack = MOMENT_SLACK * energy

        def most(numerator, gap):  # at most the energy; a gap of 0 says nothing
            bounded = np.divide(np.maximum(numerator + slack, 0.0), gap[:, None], out=energy.copy(),
                                where=gap[:, None] > 0)
            return np.minimum(bounded, energy)

        blocked_most = most(first - x_lo[:, None] * energy, s - x_lo)
        visible_most = most(x_hi[:, None] * energy - first, x_hi - s)
        g_lo = np.sin(np.clip(elevation - radius, 0.0, 0.5 * math.pi))[:, None]
        g_hi = np.sin(np.clip(elevation + radius, 0.0, 0.5 * math.pi))[:, None]
        lit = np.einsum("k,pck->pc", self.up, moment)
        lit_lo = np.maximum(lit, 0.0)
        below = np.sin(np.clip(radius - elevation, 0.0, 0.5 * math.pi))[:, None]  # the lowest texel's −g
        lit_hi = np.minimum(g_hi * energy, lit + energy * below)
        low = np.maximum.reduce([np.zeros_like(lit), lit_lo - g_hi * blocked_most, g_lo * (energy - blocked_most)])
        high = np.minimum(lit_hi - g_lo * (energy - visible_most), g_hi * visible_most)
        high = np.maximum(high, low)
        return 0.5 * (low + high), 0.5 * (high - low) @ self.weights

    def _remembered(self, cells: Cells, point: np.ndarray, cell: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        last = getattr(self._last, "pairs", None)
        if last is None or last[0] is not cells or last[1] is not point or last[2] is not cell:
            self._last.pairs = last = (cells, point, cell, self._terms(cells, point, cell))
        return last[3]

    def contributions(self, cells: Cells, point: np.ndarray, cell: np.ndarray) -> np.ndarray:
        return self._remembered(cells, point, cell)[0]

    def shares(self, cells: Cells, point: np.ndarray, cell: np.ndarray) -> np.ndarray:
        return self._remembered(cells, point, cell)[1]

    def _every_pair(self, cells: Cells) -> tuple[np.ndarray, np.ndarray]:
        # The same arrays for all_contributions and all_shares of one grid, whose terms are then remembered.
        if self._pairs is None or self._pairs[0] is not cells:
            self._pairs = (cells, *np.divmod(np.arange(self.points * len(cells)), len(cells)))
        return self._pairs[1], self._pairs[2]

    def all_contributions(self, cells: Cells) -> np.ndarray:
        point, cell = self._every_pair(cells)
        terms = self.contributions(cells, point, cell)
        return np.stack([np.bincount(point, terms[:, c], self.points) for c in range(3)], axis=1)

    def all_shares(self, cells: Cells) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        point, cell = self._every_pair(cells)
        share = self.shares(cells, point, cell)
        return point[share > 0], cell[share > 0], share[share > 0]


class ShadowTruth(CertifiedTruth):
    """
    The ground's irradiance under the dome at :func:`ground_points` of
    :attr:`Dome.up`, summed over cells refined where the sphere's silhouette
    or the ground's horizon crosses them until the certified bound is at
    most the dome's ``accuracy``.
    """

    def __init__(self, dome: Dome, fraction: float, saved: dict | None = None):
        self.weights = dome.luminance_weights
        self.up = unit(dome.up)
        self.points, self.centre = ground_points(self.up)
        self._certify(dome, _Silhouettes(self.points, self.up, self.centre, dome.rotation, self.weights), saved)
        self._dome = dome

    def open_sky(self) -> np.ndarray:
        """The dome's irradiance on the ground with nothing on it (RGB): what a dome that casts no shadow gives."""
        if not hasattr(self, "_open_sky"):
            dome = self._dome
            height, width = dome.rgb.shape[:2]
            self._open_sky = environment_irradiance(dome.rgb, self.up[None], scale=dome.scale, rotation=dome.rotation,
                                                    block=block_size(height, width, GRID_CELLS), sums=dome.sums)[0][0]
        return self._open_sky

    def measure(self, rig: RigLighting, report: dict) -> dict:
        """
        ``shadow``: the lights plus the dome's diffuse share (occluded, or
        not: ``rig.dome_shadows``), with the relRMS's ``samplingError``, each
        ground point one draw: the 96 points are a sample of the ground, and
        a sun's shadow edge falls between them (sun_sky: the relRMS of other
        96-point sets 0.30–1.54× the ground's; ``benchmarks/shadow_sampling.py``).
        """
        if rig.dome_shadows or not rig.dome_diffuse and not rig.dome_lights:
            lit = lights_shadow(rig.lights, self.points, self.up, self.centre)
            approximation = lit + rig.dome_diffuse * self.irradiance
        else:
            own = len(rig.lights) - rig.dome_lights
            lit = lights_shadow(rig.lights[:own], self.points, self.up, self.centre)
            unoccluded = lights_irradiance(rig.lights[own:], self.up[None])[0] + rig.dome_diffuse * self.open_sky()
            approximation = lit + unoccluded[None, :]
        return {"shadow": {**irradiance_error(self.irradiance, approximation, self.weights),
                           "samplingError": sampling_error(self.irradiance, approximation, self.weights,
                                                           len(self.points))}}

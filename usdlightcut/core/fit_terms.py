"""
Terms of the irradiance fit beside its irradiance rows
======================================================

The fit (:mod:`usdlightcut.core.fit`) minimises the squared error of the
lights' irradiance at fixed normals. Alone, that objective moves energy
wherever diffuse irradiance does not see it, and glossy reflections do
(issue 19: worse than the plain cut on glossy at N ≥ 128). Two terms keep
the lights what a glossy surface needs, each with a strength that
:mod:`usdlightcut.core.glossy_keeping` chooses:

-   :class:`Prior`: Tikhonov rows toward each light's own cut light,
    ``λ_d·√K·W₀ᵢ·(dᵢ − d₀ᵢ)`` (a displacement in irradiance units) and
    ``λ_w·√K·(Wᵢ − W₀ᵢ)``, ``λ_w = DIRECTION_TO_WEIGHT·λ_d``.
-   :class:`GlossyRows`: the lights' GGX radiance at fixed normal × view
    pairs (:mod:`usdlightcut.core.glossy_rows`) against the dome's, each
    roughness's rows scaled by ``μ_α`` so that a relative glossy error weighs
    ``κ²`` times the same relative diffuse error.

Both are used by the Levenberg–Marquardt step (cost, normal equations and
gradient) and by the weights' convex fit (extra rows).

This module knows nothing of USD.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from usdlightcut.core.glossy_rows import GlossySample, cone_rows

__all__ = ["DIRECTION_TO_WEIGHT", "Prior", "GlossyGoal", "GlossyRows", "FitTerms"]

#: λ_w / λ_d. A light's move by δ costs a GGX lobe of width α about what a
#: relative change δ/α of its weight does; 0.3 ≈ the bar's roughnesses. Under
#: the bar's rule the ratio hardly matters (1 : 0.1 and 1 : 1 meet the same
#: cases, ``benchmarks/results/glossy_fit_experiments.md``).
DIRECTION_TO_WEIGHT = 0.3


@dataclass(frozen=True)
class Prior:
    """Tikhonov rows toward ``directions`` and luminance ``weights`` (``(N, 3)``, ``(N,)``), strengths already × √K."""

    directions: np.ndarray
    weights: np.ndarray
    direction_strength: float
    weight_strength: float

    @classmethod
    def of(cls, directions, weights, strength: float, normals: int) -> "Prior":
        root = math.sqrt(normals)
        return cls(np.array(directions, np.float64), np.array(weights, np.float64), strength * root,
                   DIRECTION_TO_WEIGHT * strength * root)

    def part(self, lights: slice | np.ndarray, share: float) -> "Prior":
        """The prior of some lights fitted as a block of energy ``share``: their own weights rescaled to it."""
        weights = self.weights[lights]
        total = float(weights.sum())
        return Prior(self.directions[lights], weights * (share / total) if total > 0 else weights,
                     self.direction_strength, self.weight_strength)

    def taken(self, order: np.ndarray) -> "Prior":
        """The prior of the lights reordered by ``order`` (the block fit's partitions)."""
        return Prior(self.directions[order], self.weights[order], self.direction_strength, self.weight_strength)

    def cost(self, directions: np.ndarray, weights: np.ndarray) -> float:
        moved = (self.direction_strength * self.weights)[:, None] * (directions - self.directions)
        return float(np.sum(moved * moved)) + self.weight_strength**2 * float(np.sum((weights - self.weights) ** 2))

    def add_to(self, normal_matrix, gradient, directions, weights, frames, total: float) -> None:
        """Its Gauss–Newton terms, in place: parameters (logits, first tangent, second tangent) per light."""
        count = len(directions)
        stiffness = (self.direction_strength * self.weights) ** 2
        offset = directions - self.directions
        index = np.arange(count)
        for axis, at in ((0, count), (1, 2 * count)):
            normal_matrix[at + index, at + index] += stiffness
            gradient[at : at + count] -= stiffness * np.sum(offset * frames[..., axis], axis=1)
        if self.weight_strength:
            # ∂w_i/∂s_j = w_i (δ_ij − w_j / W): the softmax's Jacobian.
            jacobian = weights[:, None] * (np.eye(count) - weights[None, :] / total)
            strength = self.weight_strength**2
            normal_matrix[:count, :count] += strength * (jacobian.T @ jacobian)
            gradient[:count] -= strength * (jacobian.T @ (weights - self.weights))

    def weight_rows(self, emitted: np.ndarray, count: int) -> tuple[np.ndarray, np.ndarray]:
        """Rows ``λ_w·√K·I`` and their wanted ``λ_w·√K·W₀`` (RGB) for the weights' convex fit."""
        return self.weight_strength * np.eye(count), self.weight_strength * emitted


@dataclass(frozen=True)
class GlossyGoal:
    """The dome's glossy at ``sample`` (luminance ``(A·P,)`` and RGB ``(A·P, 3)``), to be fitted at strength ``kappa``."""

    sample: GlossySample
    dome: np.ndarray
    dome_rgb: np.ndarray
    kappa: float


@dataclass(frozen=True)
class GlossyRows:
    """The lights' glossy at ``sample`` against ``dome`` (luminance and RGB), scaled per roughness."""

    sample: GlossySample
    dome: np.ndarray  # (A·P,) luminance
    dome_rgb: np.ndarray  # (A·P, 3)
    scales: np.ndarray  # (A·P,) μ_α of each row
    half_angles: np.ndarray
    facing: np.ndarray
    _last: dict = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def of(cls, sample: GlossySample, dome: np.ndarray, dome_rgb: np.ndarray, kappa: float, *,
           directions, half_angles, facing, start, diffuse_wanted) -> "GlossyRows":
        """
        Rows whose relative error weighs ``kappa²`` the relative diffuse error:
        ``μ_α = κ·rms(E)/rms(G_α(start))·√(K/P)`` with ``G_α(start)`` the
        cut's own glossy (``start``: luminances, ``diffuse_wanted``: the
        diffuse rows' wanted values, K of them).
        """
        half_angles, facing = np.asarray(half_angles, np.float64), np.asarray(facing, np.float64)
        pairs = len(sample.normals)
        own = (start * facing) @ cone_rows(directions, half_angles, sample)
        scales = np.empty(len(own))
        energy = math.sqrt(float(np.mean(diffuse_wanted**2)))
        for index in range(len(sample.alphas)):
            part = slice(index * pairs, (index + 1) * pairs)
            level = math.sqrt(float(np.mean(own[part] ** 2)))
            scales[part] = kappa * energy / level * math.sqrt(len(diffuse_wanted) / pairs) if level > 0 else 0.0
        return cls(sample, dome * scales, dome_rgb * scales[:, None], scales, half_angles, facing)

    def kernel(self, directions: np.ndarray, slope: bool = False):
        """
        ``(N, A·P)`` per unit emitted energy (and its two tangent derivatives
        with ``slope``). Made with the slopes and kept for the last
        directions: a trial step that is taken is where the next step reads
        its cost and slopes (the rows are the same bits either way).
        """
        key = directions.tobytes()
        if key not in self._last:
            factor = self.facing[:, None] * self.scales[None, :]
            made = tuple(part * factor for part in cone_rows(directions, self.half_angles, self.sample, slope=True))
            self._last.clear()
            self._last[key] = made
        made = self._last[key]
        return made if slope else made[0]


@dataclass(frozen=True)
class FitTerms:
    """What the fit adds to its irradiance rows: a :class:`Prior`, :class:`GlossyRows`, or both (either may be None)."""

    prior: Prior | None = None
    glossy: GlossyRows | None = None

    @classmethod
    def of(cls, prior: float, glossy: GlossyGoal | None, directions, luminance, half_angles, facing,
           wanted) -> "FitTerms | None":
        """The prior of strength ``prior`` toward the cut's lights and ``glossy``'s rows; None for neither."""
        if not prior and (glossy is None or glossy.kappa <= 0):
            return None
        rows = None
        if glossy is not None and glossy.kappa > 0:
            rows = GlossyRows.of(glossy.sample, glossy.dome, glossy.dome_rgb, glossy.kappa, directions=directions,
                                 half_angles=half_angles, facing=facing, start=luminance, diffuse_wanted=wanted)
        return cls(Prior.of(directions, luminance, prior, len(wanted)) if prior else None, rows)

    def cost(self, directions: np.ndarray, weights: np.ndarray) -> float:
        """The terms' squared residuals at luminance ``weights``."""
        cost = self.prior.cost(directions, weights) if self.prior is not None else 0.0
        if self.glossy is not None:
            residual = self.glossy.dome - weights @ self.glossy.kernel(directions)
            cost += float(residual @ residual)
        return cost

    def add_to(self, normal_matrix, gradient, directions, weights, frames, total: float) -> None:
        """The glossy rows' and the prior's Gauss–Newton terms added to the irradiance rows', in place."""
        if self.glossy is not None:
            rows, first, second = self.glossy.kernel(directions, slope=True)
            residual = self.glossy.dome - weights @ rows
            jacobian = np.concatenate([(rows - (self.glossy.dome - residual)[None, :] / total) * weights[:, None],
                                       first * weights[:, None], second * weights[:, None]])
            normal_matrix += jacobian @ jacobian.T
            gradient += jacobian @ residual
        if self.prior is not None:
            self.prior.add_to(normal_matrix, gradient, directions, weights, frames, total)

    def weight_rows(self, kernel, channels, directions, emitted):
        """The weights' fit rows ``(rows, N)`` and wanted values ``(rows, 3)`` with the terms' rows below."""
        kernels, wanted = [kernel], [channels]
        if self.glossy is not None:
            kernels.append(self.glossy.kernel(directions).T)
            wanted.append(self.glossy.dome_rgb)
        if self.prior is not None and self.prior.weight_strength:
            rows, values = self.prior.weight_rows(emitted, len(directions))
            kernels.append(rows)
            wanted.append(values)
        return np.vstack(kernels), np.vstack(wanted)

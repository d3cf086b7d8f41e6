"""
Least-squares refit of distant lights to the dome's irradiance
==============================================================

-   :func:`refit_lights`: move and reweigh lights so that their irradiance
    matches a target (:func:`usdlightcut.core.irradiance.irradiance_target`,
    also importable from here), the energy kept exactly.
-   :func:`refit_environment`: both, sized for the number of lights, the
    targets kept for the next N.

Why. Median cut places one light per region at its energy centroid with the
region's energy: exact in energy, not in the picture (a cone only
approximates its region). The irradiance is what our users compare. So
the lights' emitted energies ``u_i`` (``∫ L dω``, E⊥ / f_i) and directions
``d_i`` are fitted, by Levenberg–Marquardt, to minimise

    Σ_k ( Σ_i u_i · f_i · c_i(n_k · d_i) − E(n_k) )²  +  h² ( Σ_i u_i a_i(ŷ · d_i) − W_up )²

over fixed normals ``n_k``: ``c_i`` is the cap kernel of light i
(:func:`usdlightcut.core.irradiance.cap_irradiance`, its angle kept from
the median cut), ``E`` the dome's irradiance, ``f_i`` the light's facing
fraction (:func:`usdlightcut.core.lights.facing_fraction`) for lights of
the soft rule, 1 for the hard rule's (E⊥ = W: no horizon row either, the
fit of those is what it was before the soft rule). The weights are written
``u = W · softmax(s)``: positive, summing to the dome's energy W at every
step. The second term (soft rule only) is the *horizon row*: the lights'
energy above the map's horizon (``a_i``, the cone's share above it,
:func:`usdlightcut.core.irradiance.cap_fraction_above`; ŷ the map's +Y) is
the dome's (``W_up``, :func:`usdlightcut.core.irradiance.energy_above_horizon`).
Unoccluded irradiance barely sees that split, a ground plane all of it:
without the row the fit moved 5 % of the courtyard's energy from below the
horizon to just above (Mitsuba at N = 16: the sphere 3.5 % too bright,
image error 2.6 %; with it 1.4 %). ``h``: :data:`HORIZON_WEIGHT`.

Colour: with the directions fixed, each RGB channel's weights are fitted to
that channel's irradiance and horizon row, a convex problem on the simplex
``{u ≥ 0, Σ u = channel energy}``, started from each region's own colour:
every channel keeps its emitted energy exactly.

Cost. Up to :data:`GROUP_LIGHTS` lights move together: each of the 20
steps forms the dense normal equations, K·(3N)², and solves them, (3N)³.
More move by blocks of nearby lights (:func:`_fit_by_blocks`):
K·N·3·GROUP_LIGHTS a sweep instead of K·(3N)². Above :data:`MOVE_LIMIT`
lights only the weights are fitted. The targets are kept per dome and size
(``targets``), a large one summed by groups of blocks. At 1024×512
(``benchmarks/bench_fit.py``) N = 128 and 256 cost 0.34–0.40 and 0.65–0.73 s
CPU against 0.93 and 3.2 s moving all the lights together. The fit normals
are a Fibonacci set turned by a fixed irrational rotation (an evaluator's
own Fibonacci normals never coincide with them).

Measured on the three shared HDRIs (diffuse relRMS, N = 16 / 64):
median cut 4.2 / 1.9 %, 4.7 / 1.0 %, 3.5 / 0.80 %; with the fit
0.56 / 0.11 %, 0.24 / 0.09 %, 0.90 / 0.16 % (courtyard, studio, sunset;
hard rule; the soft rule's at N = 16: see docs/accuracy.md).

This module knows nothing of USD.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from usdlightcut.core.geometry import nearby_blocks, tangent_frame
from usdlightcut.core.irradiance import (
    FIT_NORMALS, DomeTargets, IrradianceTarget, cap_fraction_above, cap_irradiance, fit_normals,
    irradiance_target,
)
from usdlightcut.core.fit_targets import fit_target_size
from usdlightcut.core.fit_terms import FitTerms, GlossyGoal, Prior
from usdlightcut.core.lights import facing_fraction
from usdlightcut.core.rig import DistantLight
from usdlightcut.core.simplex_fit import fit_weights

# OpenBLAS's threads make the small dense solves ~10× slower on a busy
# machine, and one thread keeps the sums' order, hence the result, fixed.
from threadpoolctl import threadpool_limits

__all__ = ["IrradianceTarget", "irradiance_target", "refit_lights", "refit_environment", "fit_normals",
           "MOVE_LIMIT", "GROUP_LIGHTS", "FIT_NORMALS", "HORIZON_WEIGHT"]

#: Most lights whose directions are fitted.
MOVE_LIMIT = 256

#: Most lights moved together; more are moved by blocks of this many.
GROUP_LIGHTS = 64

#: Fewer texels per light than this: no fit (see :func:`refit_environment`).
MIN_TEXELS_PER_LIGHT = 64

#: Levenberg–Marquardt limits: 20 steps give all but ~5 % of the gain of 60
#: on the shared HDRIs at N = 64, in a third of the time (blocks: 20 sweeps;
#: 15 lose 4 % of the accuracy on average at N = 96–256).
_ITERATIONS = 20
_RELATIVE_GAIN = 1e-6

#: The horizon row's weight h, × √K/4 for K normals (1: an error δ·W above the horizon costs what δ of a
#: mean irradiance, W/4 for a constant dome, does on every normal). At N = 16, 0.05–0.2 match the courtyard's
#: split to 0.1 % of W and keep the diffuse error of all four samples; from 0.5 the fit of studio and
#: sun_sky (keys at the horizon) falls into worse minima.
HORIZON_WEIGHT = 0.1


@dataclass
class _Damping:
    """Levenberg–Marquardt damping of one set of lights, kept from step to step."""

    value: float = 1e-3
    # Marquardt's ÷3 / ×4 for lights fitted together; for blocks, Nielsen's
    # rule (from the gain ratio), which rejects fewer trial steps, and the
    # normal equations in float32 (their rounding, 1e-7, is far below a step's).
    blocks: bool = False
    nu: float = 2.0

    def accepted(self, gain_ratio: float) -> None:
        if self.blocks:
            self.value = max(self.value * max(1.0 / 3.0, 1.0 - (2.0 * gain_ratio - 1.0) ** 3), 1e-9)
            self.nu = 2.0
        else:
            self.value = max(self.value / 3.0, 1e-9)

    def rejected(self) -> None:
        if self.blocks:
            self.value, self.nu = self.value * self.nu, 2.0 * self.nu
        else:
            self.value *= 4.0


def _softmax(logits: np.ndarray, total: float) -> np.ndarray:
    share = np.exp(logits - logits.max())
    return total * share / share.sum()


def _kernel(cosines, cones, horizon):
    """
    ``(kernel, slope)``: per light (rows; ``cones``: half-angle, facing
    fraction) the irradiance per unit of emitted energy on each normal
    (columns; ``cosines`` = n·d), and its derivative in n·d; with ``horizon``
    > 0 the last normal is the horizon row's up: ``horizon`` × share above.
    """
    kernel, slope = cap_irradiance(cosines, np.ascontiguousarray(cones[:, 0])[:, None], slope=True)
    kernel, slope = kernel * cones[:, 1:], slope * cones[:, 1:]
    if horizon:
        share, share_slope = cap_fraction_above(cosines[:, -1], cones[:, 0], slope=True)
        kernel[:, -1], slope[:, -1] = horizon * share, horizon * share_slope
    return kernel, slope


def _step(normals, wanted, total, directions, logits, cones, cap, damping: _Damping, horizon: float,
          terms: FitTerms | None = None):
    """
    One Levenberg–Marquardt step on ``Σ_k (Σ_i w_i c_i(n_k·d_i) − wanted_k)²``
    with ``w = total · softmax(logits)``, over the logits and the directions
    (two tangent offsets per light, renormalised); ``cap`` is :func:`_kernel`
    at ``directions`` (``(N, K)``: each light's row contiguous). Returns the
    new ``(directions, logits, cap, relative gain)``, or None when no damping
    below 1e8 lowers the cost. ``terms`` (:mod:`usdlightcut.core.fit_terms`)
    adds a prior's and glossy rows' cost, normal equations and gradient.
    """
    kernel, slope = cap
    count = len(directions)
    w = _softmax(logits, total)
    residual = wanted - w @ kernel
    cost = float(residual @ residual) + (terms.cost(directions, w) if terms else 0.0)
    if cost == 0.0:
        return None
    # ∂model/∂s_j = w_j (c_j − model/W);  ∂model/∂(d_j + a t) / ∂a = w_j c'_j (n·t).
    # Transposed, a row per parameter: the products run along contiguous rows.
    jacobian = np.empty((3 * count, len(normals)), np.float32 if damping.blocks else np.float64)
    jacobian[:count] = (kernel - (wanted - residual)[None, :] / total) * w[:, None]
    frames = tangent_frame(directions)
    first, second = frames[..., 0], frames[..., 1]
    weighted_slope = slope * w[:, None]
    jacobian[count : 2 * count] = weighted_slope * (first @ normals.T)
    jacobian[2 * count :] = weighted_slope * (second @ normals.T)
    normal_matrix = np.asarray(jacobian @ jacobian.T, np.float64)
    gradient = np.asarray(jacobian @ residual.astype(jacobian.dtype), np.float64)
    if terms:
        terms.add_to(normal_matrix, gradient, directions, w, frames, total)
    diagonal = np.diag(np.diag(normal_matrix) + 1e-12 * np.trace(normal_matrix) / len(normal_matrix))
    while damping.value < 1e8:
        step = np.linalg.solve(normal_matrix + damping.value * diagonal, gradient)
        trial = directions + step[count : 2 * count, None] * first + step[2 * count :, None] * second
        trial /= np.linalg.norm(trial, axis=1, keepdims=True)
        trial_cap = _kernel(trial @ normals.T, cones, horizon)
        trial_weights = _softmax(logits + step[:count], total)
        trial_residual = wanted - trial_weights @ trial_cap[0]
        trial_cost = float(trial_residual @ trial_residual)
        if terms:
            trial_cost += terms.cost(trial, trial_weights)
        if trial_cost < cost:
            predicted = float(step @ (damping.value * (diagonal @ step) + gradient))
            damping.accepted((cost - trial_cost) / predicted if predicted > 0 else 0.0)
            return trial, logits + step[:count], trial_cap, (cost - trial_cost) / cost
        damping.rejected()
    return None


def _fit(normals, wanted, total, directions, start, cones, horizon,
         terms: FitTerms | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The fitted directions and luminances: together, or by blocks of nearby lights (no glossy rows then)."""
    logits = np.log(np.maximum(start, total * 1e-12))
    if len(directions) > GROUP_LIGHTS:
        if terms is not None and terms.glossy is not None:
            raise ValueError(f"glossy rows are fitted with at most {GROUP_LIGHTS} lights")
        return _fit_by_blocks(normals, wanted, total, directions, _softmax(logits, total), cones, horizon,
                              terms.prior if terms is not None else None)
    cap = _kernel(directions @ normals.T, cones, horizon)
    damping, small_gains = _Damping(), 0
    for _ in range(_ITERATIONS):
        step = _step(normals, wanted, total, directions, logits, cones, cap, damping, horizon, terms)
        if step is None:
            break
        directions, logits, cap, gain = step
        small_gains = small_gains + 1 if gain < _RELATIVE_GAIN else 0
        if small_gains >= 3:
            break
    return directions, _softmax(logits, total)


def _fit_by_blocks(normals, wanted, total, directions, w, cones, horizon,
                   prior: Prior | None = None) -> tuple[np.ndarray, np.ndarray]:
    """
    Block coordinate descent: each sweep, one step on each block of nearby
    lights (its share of the energy kept), the others' irradiance held. The
    sweeps alternate between two partitions, the second of the lights turned
    by a fixed rotation, so that energy flows between blocks. Measured at
    N = 96–256 on the shared HDRIs and a synthetic sky: with one partition
    the worst case is 45 % above the error of the lights fitted together;
    alternating, 12 %, and as good on average.
    """
    partitions = [nearby_blocks(directions, GROUP_LIGHTS), nearby_blocks(directions @ _TURN.T, GROUP_LIGHTS)]
    dampings = [[_Damping(blocks=True) for _ in groups] for groups in partitions]
    kernel, slope = _kernel(directions @ normals.T, cones, horizon)
    order = np.arange(len(directions))  # lights in the current partition's order
    for sweep in range(_ITERATIONS):
        groups = partitions[sweep % 2]
        # The lights reordered block by block, so that each block is a slice.
        here = np.concatenate(groups)
        where = np.argsort(order)[here]
        directions, w, cones, order = directions[where], w[where], cones[where], here
        kernel, slope = kernel[where], slope[where]
        prior = prior.taken(where) if prior is not None else None
        bounds = np.cumsum([0] + [len(group) for group in groups])
        model, moved = w @ kernel, False
        for a, b, damping in zip(bounds[:-1], bounds[1:], dampings[sweep % 2]):
            share = float(w[a:b].sum())
            others = model - w[a:b] @ kernel[a:b]
            terms = FitTerms(prior.part(slice(a, b), share)) if prior is not None else None
            step = _step(normals, wanted - others, share, directions[a:b], np.log(np.maximum(w[a:b], share * 1e-12)),
                         cones[a:b], (kernel[a:b], slope[a:b]), damping, horizon, terms) if share > 0 else None
            if step is not None:
                directions[a:b], logits, (kernel[a:b], slope[a:b]), _ = step
                w[a:b] = _softmax(logits, share)
                model, moved = others + w[a:b] @ kernel[a:b], True
        if not moved:
            break
    inverse = np.argsort(order)
    return directions[inverse], w[inverse]


#: The second partition's turn: any rotation far from the identity will do.
_TURN = np.array([[0.36, 0.48, -0.8], [-0.8, 0.6, 0.0], [0.48, 0.64, 0.6]])


def refit_lights(
    lights: list[DistantLight], target: IrradianceTarget, *, move: bool = True, soft: bool = False,
    prior: float = 0.0, glossy: GlossyGoal | None = None,
) -> list[DistantLight]:
    """
    Lights with emitted energies and directions fitted to ``target``, in the
    same order; their angles and regions are kept.

    If ``move``, luminances and directions are first fitted together to the
    luminance irradiance (Levenberg–Marquardt); then, directions fixed, each
    RGB channel's weights to that channel's, from the region's colour. Each
    channel's Σ E⊥ (``soft``: the emitted Σ E⊥ / f, with the horizon row of
    ``target.above``) stays what the lights had, to rounding.

    Examples
    --------
    Two lights, one of them wrong in both direction and weight, are put
    right:

    >>> from usdlightcut.core.rig import Region
    >>> n = fit_normals(512)
    >>> up, side = np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, 0.0])
    >>> e = 3.0 * np.maximum(n @ up, 0) + 1.0 * np.maximum(n @ side, 0)
    >>> t = IrradianceTarget(n, np.stack([e, e, e], 1), np.full(3, 1 / 3))
    >>> tilted = np.array([0.1, 0.0, 1.0]) / np.hypot(0.1, 1.0)
    >>> start = [DistantLight(up, np.full(3, 2.0), 0.0, Region(0, 1, 0, 1), 0.5),
    ...          DistantLight(tilted, np.full(3, 2.0), 0.0, Region(0, 1, 1, 2), 0.5)]
    >>> a, b = refit_lights(start, t)
    >>> a.direction.round(6).tolist(), a.illuminance.round(6).tolist()
    ([0.0, 1.0, 0.0], [3.0, 3.0, 3.0])
    >>> (b.direction.round(6) + 0.0).tolist(), b.illuminance.round(6).tolist()
    ([1.0, 0.0, 0.0], [1.0, 1.0, 1.0])
    """
    if not lights:
        return []
    weights = target.luminance_weights
    directions = np.array([light.direction for light in lights], np.float64)
    angles = np.array([light.angle for light in lights], np.float64)
    half_angle = np.radians(angles) / 2.0
    # Hard rigs: f = 1 and no horizon row, the arithmetic of E⊥ = W exactly (×1 and ÷1 are exact).
    facing = facing_fraction(angles) if soft else np.ones(len(lights))
    cones = np.stack([half_angle, facing], axis=1)
    emitted = np.array([light.illuminance for light in lights], np.float64) / facing[:, None]
    normals, channels, horizon = target.normals, target.irradiance, 0.0
    if soft and target.above is not None and HORIZON_WEIGHT > 0:  # the horizon row
        horizon = HORIZON_WEIGHT * math.sqrt(len(normals)) / 4.0
        normals = np.vstack([normals, [[0.0, 1.0, 0.0]]])
        channels = np.vstack([channels, horizon * np.asarray(target.above, np.float64)])
    start_luminance = emitted @ weights
    energy = emitted.sum(axis=0)
    terms = FitTerms.of(prior, glossy, directions, start_luminance, half_angle, facing, channels @ weights)
    with threadpool_limits(limits=1, user_api="blas"):
        if move:
            directions, luminance = _fit(normals, channels @ weights, float(weights @ energy), directions,
                                         start_luminance, cones, horizon, terms)
            with np.errstate(invalid="ignore", divide="ignore"):
                chroma = np.where(start_luminance[:, None] > 0, emitted / start_luminance[:, None], 1.0)
            start = chroma * luminance[:, None]
        else:
            start = emitted
        kernel = cap_irradiance(normals @ directions.T, half_angle) * facing
        if horizon:
            kernel[-1] = horizon * cap_fraction_above(directions[:, 1], half_angle)
        if terms is not None:
            kernel, channels = terms.weight_rows(kernel, channels, directions, emitted)
        fitted = fit_weights(kernel, channels, energy, start)
    if not (np.all(np.isfinite(fitted)) and np.all(np.isfinite(directions))):
        return list(lights)  # a numerical failure must not cost the rig: keep the median cut's
    captured = float((fitted @ weights).sum())
    illuminance = fitted * facing[:, None]
    return [replace(light, direction=directions[i], illuminance=illuminance[i],
                    energy_fraction=float(fitted[i] @ weights) / captured if captured > 0 else 0.0)
            for i, light in enumerate(lights)]



def refit_environment(rgb: np.ndarray, lights: list[DistantLight], *, scale: np.ndarray,
                      luminance_weights: np.ndarray, targets: dict | None = None,
                      soft: bool = False) -> list[DistantLight]:
    """
    :func:`refit_lights` (``soft``: lights of the soft rule) against the
    irradiance (and horizon split) of ``rgb``, with a target sized for the
    light count. ``targets``, if given,
    keeps the targets (by map, scale, weights and size) and their block sums
    for the next fit. Up to :data:`MOVE_LIMIT` lights the directions move
    too; above it only the weights are fitted. A map with fewer than
    :data:`MIN_TEXELS_PER_LIGHT` texels per light keeps the median cut's
    lights: its regions are a few texels each, already close to the point
    sources they stand for (maps of 256×128 and up are fitted up to 512).
    """
    count = len(lights)
    height, width = rgb.shape[:2]
    if height * width < MIN_TEXELS_PER_LIGHT * count:
        return list(lights)
    dome = DomeTargets.shared(targets, rgb, scale, luminance_weights)
    return refit_lights(lights, dome.target(*fit_target_size(count)), move=count <= MOVE_LIMIT, soft=soft)


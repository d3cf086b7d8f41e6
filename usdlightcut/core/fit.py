"""
Least-squares refit of distant lights to the dome's irradiance
==============================================================

-   :func:`irradiance_target`: the dome's RGB irradiance on a set of
    normals, from energy-preserving blocks of the texture.
-   :func:`refit_lights`: move and reweigh lights so that their irradiance
    matches the target, the energy kept exactly.
-   :func:`refit_environment`: both, sized for the number of lights.

Why. Median cut places one light per region at its energy centroid with the
region's energy. That is exact in energy but not in the picture: a point
carrying a region's energy lights the normals facing it by ``E·cos`` where
the region gives ``|Σ L Δω d|·cos`` (less), and it misses the region's light
past the horizon. The regions are a good start; the irradiance itself is
what our users compare. So the lights' luminances ``w_i`` and directions
``d_i`` are fitted, by Levenberg–Marquardt, to minimise

    Σ_k ( Σ_i w_i · c_i(n_k · d_i) − E(n_k) )²

over a fixed set of normals ``n_k``, where ``c_i`` is the cap kernel of
light i (its ``inputs:angle`` kept from the median cut;
:func:`usdlightcut.core.irradiance.cap_irradiance`) and ``E`` the dome's
irradiance. The weights are written ``w = W · softmax(s)``: they stay
positive and sum to the dome's energy ``W`` exactly at every step, so the
energy constraint never has to be enforced or repaired.

Colour: with the directions fixed, each RGB channel's weights are fitted to
that channel's irradiance, a convex least-squares problem on the simplex
``{w ≥ 0, Σ w = channel energy}`` (accelerated projected gradient), started
from each region's own colour. Every channel keeps its energy exactly.

Above :data:`MOVE_LIMIT` lights only the weights are fitted: the dense
normal equations of the direction fit cost K·(3N)², and the gain shrinks as
the lights get many.

The fit normals are a Fibonacci set turned by a fixed irrational rotation,
so that an evaluator's own Fibonacci normals never coincide with them.

Measured on the three shared HDRIs (diffuse relRMS, N = 16 / 64):
median cut 4.2 / 1.9 %, 4.7 / 1.0 %, 3.5 / 0.80 %; with the fit
0.56 / 0.11 %, 0.24 / 0.09 %, 0.90 / 0.16 % (courtyard, studio, sunset).

This module knows nothing of USD.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from usdlightcut.core.geometry import tangent_frame
from usdlightcut.core.irradiance import block_size, cap_irradiance, moment_irradiance
from usdlightcut.core.projection.latlong import block_sums, row_solid_angles
from usdlightcut.core.projection.sphere import fibonacci_sphere
from usdlightcut.core.rig import DistantLight

# OpenBLAS's threads make the small dense solves ~10× slower on a busy
# machine, and one thread keeps the sums' order, hence the result, fixed.
from threadpoolctl import threadpool_limits

__all__ = [
    "IrradianceTarget",
    "irradiance_target",
    "refit_lights",
    "refit_environment",
    "fit_normals",
    "MOVE_LIMIT",
    "FIT_NORMALS",
]

#: Normals the fit matches irradiance on.
FIT_NORMALS = 1024

#: Blocks of the target at most (a 2K map becomes 128×64 blocks of 16²).
#: Measured on the shared HDRIs, the target's own error (relRMS against
#: per-texel integration) is 0.02–0.04 % with 8192 blocks and falls about
#: 4× for each 4× more blocks.
TARGET_CELLS = 1 << 13

#: Most lights whose directions are fitted (3N unknowns, dense normal
#: equations: the cost grows as K·N²).
MOVE_LIMIT = 256

#: Fewer texels per light than this: no fit (see :func:`refit_environment`).
MIN_TEXELS_PER_LIGHT = 64

#: Levenberg–Marquardt limits: 20 steps give all but ~5 % of the gain of 60
#: on the shared HDRIs at N = 64, in a third of the time.
_ITERATIONS = 20
_RELATIVE_GAIN = 1e-6

#: Accelerated projected-gradient steps of the (convex) weight fit.
_WEIGHT_ITERATIONS = 150


def fit_normals(count: int = FIT_NORMALS) -> np.ndarray:
    """
    ``count`` unit normals: a Fibonacci spiral turned by a fixed rotation.

    Examples
    --------
    >>> n = fit_normals(64)
    >>> n.shape, bool(np.allclose(np.linalg.norm(n, axis=1), 1))
    ((64, 3), True)
    """
    spiral = fibonacci_sphere(count, phase=1.0)
    # Rotation by 1 radian about (1, 2, 3)/√14: any fixed irrational turn will do.
    axis = np.array([1.0, 2.0, 3.0]) / math.sqrt(14.0)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    turn = np.eye(3) + math.sin(1.0) * k + (1.0 - math.cos(1.0)) * (k @ k)
    return spiral @ turn.T


@dataclass(frozen=True)
class IrradianceTarget:
    """The dome's irradiance on :attr:`normals`, in the dome's frame."""

    normals: np.ndarray  # (K, 3)
    irradiance: np.ndarray  # (K, 3) RGB irradiance
    luminance_weights: np.ndarray  # (3,)


def irradiance_target(
    rgb: np.ndarray,
    *,
    scale: np.ndarray,
    luminance_weights: np.ndarray,
    normals: np.ndarray | None = None,
    cells: int = TARGET_CELLS,
) -> IrradianceTarget:
    """
    The dome's RGB irradiance ``E(n) = Σ_b max(0, n·M_b)`` over blocks
    ``b`` (at most ``cells`` of them), each kept as its vector irradiance
    ``M_b``: exact for every block wholly above or below the horizon of n.

    Examples
    --------
    A constant dome of radiance 1 gives π everywhere:

    >>> t = irradiance_target(np.ones((32, 64, 3)), scale=np.ones(3),
    ...                       luminance_weights=np.array([0.2126, 0.7152, 0.0722]))
    >>> bool(np.allclose(t.irradiance, np.pi, rtol=2e-3))
    True
    """
    height, width = rgb.shape[:2]
    normals = fit_normals() if normals is None else np.asarray(normals, np.float64)
    scale = np.asarray(scale, np.float64)
    _, moments = block_sums(rgb, row_solid_angles(height, width), block_size(height, width, cells))
    moments *= scale[None, :, None]
    moments = moments[np.any(moments != 0.0, axis=(1, 2))]
    # float32 products: the target's own error (blocks) is 1e-4, far above
    # float32's 1e-7, and the products are the cost.
    irradiance = moment_irradiance(normals, moments, single=True)
    return IrradianceTarget(normals, irradiance, np.asarray(luminance_weights, np.float64))


def _fit(
    normals: np.ndarray,
    wanted: np.ndarray,
    total: float,
    directions: np.ndarray,
    start: np.ndarray,
    half_angle: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """
    Levenberg–Marquardt on ``Σ_k (Σ_i w_i c_i(n_k·d_i) − wanted_k)²`` with
    ``w = total · softmax(s)``, over ``s`` and the directions (two tangent
    offsets per light, renormalised after each step).
    """
    count = len(directions)

    def weights_of(logits: np.ndarray) -> np.ndarray:
        share = np.exp(logits - logits.max())
        return total * share / share.sum()

    def evaluate(dirs, logits):
        kernel, slope = cap_irradiance(normals @ dirs.T, half_angle, slope=True)
        w = weights_of(logits)
        residual = wanted - kernel @ w
        return kernel, slope, w, residual, float(residual @ residual)

    logits = np.log(np.maximum(start, total * 1e-12))
    kernel, slope, w, residual, cost = evaluate(directions, logits)
    damping = 1e-3
    small_gains = 0
    for _ in range(_ITERATIONS):
        # ∂model/∂s_j = w_j (c_j − model/W);  ∂model/∂(d_j + a t) / ∂a = w_j c'_j (n·t).
        model = wanted - residual
        frames = tangent_frame(directions)
        first, second = frames[..., 0], frames[..., 1]
        weighted_slope = slope * w[None, :]
        jacobian = np.concatenate(
            [
                (kernel - model[:, None] / total) * w[None, :],
                weighted_slope * (normals @ first.T),
                weighted_slope * (normals @ second.T),
            ],
            axis=1,
        )
        normal_matrix = jacobian.T @ jacobian
        gradient = jacobian.T @ residual
        diagonal = np.diag(np.diag(normal_matrix) + 1e-12 * np.trace(normal_matrix) / len(normal_matrix))
        accepted = False
        while damping < 1e8:
            step = np.linalg.solve(normal_matrix + damping * diagonal, gradient)
            trial_dirs = directions + step[count : 2 * count, None] * first + step[2 * count :, None] * second
            trial_dirs /= np.linalg.norm(trial_dirs, axis=1, keepdims=True)
            trial = evaluate(trial_dirs, logits + step[:count])
            if trial[-1] < cost:
                gain = (cost - trial[-1]) / cost
                directions, logits = trial_dirs, logits + step[:count]
                kernel, slope, w, residual, cost = trial
                damping = max(damping / 3.0, 1e-9)
                small_gains = small_gains + 1 if gain < _RELATIVE_GAIN else 0
                accepted = True
                break
            damping *= 4.0
        if not accepted or small_gains >= 3 or cost == 0.0:
            break
    return directions, w


def _project_to_simplex(values: np.ndarray, total: float) -> np.ndarray:
    """Nearest point of ``{w ≥ 0, Σ w = total}`` (Duchi et al. 2008, fig. 1)."""
    if not np.all(np.isfinite(values)):
        return np.full_like(values, np.nan)  # refit_lights then keeps the median cut's lights
    ordered = np.sort(values)[::-1]
    excess = np.cumsum(ordered) - total
    index = np.arange(1, len(values) + 1)
    last = np.nonzero(ordered - excess / index > 0)[0][-1]
    return np.maximum(values - excess[last] / (last + 1.0), 0.0)


def _fit_weights(kernel: np.ndarray, wanted: np.ndarray, total: float, start: np.ndarray) -> np.ndarray:
    """
    ``argmin ‖kernel·w − wanted‖²`` over ``w ≥ 0, Σ w = total``: a convex
    problem, solved by accelerated projected gradient (FISTA, Beck &
    Teboulle 2009) from ``start``, at cost O(K·N) per iteration.
    """
    if len(start) == 1:
        return np.array([total])
    # Lipschitz constant of the gradient: ‖kernel‖₂², by power iteration.
    vector = np.full(kernel.shape[1], 1.0 / math.sqrt(kernel.shape[1]))
    for _ in range(30):
        image = kernel.T @ (kernel @ vector)
        norm = float(np.linalg.norm(image))
        if norm == 0.0:
            return _project_to_simplex(start, total)
        vector = image / norm
    step = 1.0 / (1.01 * norm)
    w = _project_to_simplex(start, total)
    momentum_point, t = w.copy(), 1.0
    for _ in range(_WEIGHT_ITERATIONS):
        gradient = kernel.T @ (kernel @ momentum_point - wanted)
        following = _project_to_simplex(momentum_point - step * gradient, total)
        t_next = 0.5 * (1.0 + math.sqrt(1.0 + 4.0 * t * t))
        momentum_point = following + ((t - 1.0) / t_next) * (following - w)
        w, t = following, t_next
    return w


def refit_lights(
    lights: list[DistantLight], target: IrradianceTarget, *, move: bool = True
) -> list[DistantLight]:
    """
    Lights with luminances and directions fitted to ``target``, in the same
    order; their angles and regions are kept.

    If ``move``, the luminances and directions are first fitted together to
    the luminance irradiance (Levenberg–Marquardt). Then, directions fixed,
    each RGB channel's weights are fitted to that channel's irradiance
    (a convex problem), starting from the region's colour. Each channel's
    sum stays what the lights carried (the dome's energy, from the exact
    region sums), to rounding.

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
    illuminance = np.array([light.illuminance for light in lights], np.float64)
    half_angle = np.radians([light.angle for light in lights]) / 2.0
    normals, channels = target.normals, target.irradiance
    start_luminance = illuminance @ weights
    energy = illuminance.sum(axis=0)
    with threadpool_limits(limits=1, user_api="blas"):
        if move:
            directions, luminance = _fit(
                normals, channels @ weights, float(weights @ energy),
                directions, start_luminance, half_angle,
            )
            with np.errstate(invalid="ignore", divide="ignore"):
                chroma = np.where(start_luminance[:, None] > 0, illuminance / start_luminance[:, None], 1.0)
            start = chroma * luminance[:, None]
        else:
            start = illuminance
        kernel = cap_irradiance(normals @ directions.T, half_angle)
        fitted = np.zeros_like(illuminance)
        for channel in range(3):
            if energy[channel] > 0:
                fitted[:, channel] = _fit_weights(
                    kernel, channels[:, channel], float(energy[channel]), start[:, channel]
                )
    if not (np.all(np.isfinite(fitted)) and np.all(np.isfinite(directions))):
        return list(lights)  # a numerical failure must not cost the rig: keep the median cut's
    captured = float((fitted @ weights).sum())
    return [
        replace(
            light,
            direction=directions[i],
            illuminance=fitted[i],
            energy_fraction=float(fitted[i] @ weights) / captured if captured > 0 else 0.0,
        )
        for i, light in enumerate(lights)
    ]


def refit_environment(
    rgb: np.ndarray,
    lights: list[DistantLight],
    *,
    scale: np.ndarray,
    luminance_weights: np.ndarray,
    targets: dict | None = None,
) -> list[DistantLight]:
    """
    :func:`refit_lights` against the irradiance of ``rgb``, with a target
    sized for the light count (kept in ``targets``, if given, for the next
    fit of the same map and scale: the budget fits many N): up to :data:`MOVE_LIMIT` lights the
    directions move too; above it only the weights are fitted (the cost of
    moving grows as N², and many lights leave little to gain from it).
    A map with fewer than :data:`MIN_TEXELS_PER_LIGHT` texels per light
    keeps the median cut's lights: its regions are a handful of texels each,
    already close to the point sources they stand for, and the target could
    not be finer than the rig (real maps, 256×128 and up, are fitted up to
    512 lights).
    """
    count = len(lights)
    height, width = rgb.shape[:2]
    if height * width < MIN_TEXELS_PER_LIGHT * count:
        return list(lights)
    move = count <= MOVE_LIMIT
    # Measured on the samples: beyond 64 lights the fit needs more normals
    # than unknowns by a wider margin (2048 for up to 256 lights, else it
    # fits the normals rather than the sphere) and a finer target (its own
    # error must stay below the rig's: 256 blocks per light).
    if count <= 64:
        normals, cells = FIT_NORMALS, TARGET_CELLS
    else:
        normals, cells = max(2 * FIT_NORMALS, 4 * count), 256 * count
    target = None if targets is None else targets.get((normals, cells))
    if target is None:
        target = irradiance_target(rgb, scale=scale, luminance_weights=luminance_weights,
                                   normals=fit_normals(normals), cells=cells)
        if targets is not None:
            targets[(normals, cells)] = target
    return refit_lights(lights, target, move=move)

"""
Evaluation: how far a rig's light is from the dome's, effect by effect
======================================================================

Truth is brute-force integration over the dome's latlong texture; the rig is
read as UsdLux lights are rendered: each DistantLight a uniform cone of its
``inputs:angle`` whose facing irradiance is E⊥ (``normalize = true``).

-   **diffuse**: irradiance ``E(n) = ∫ L max(0, n·ω) dω`` over
    :data:`DIFFUSE_NORMALS` normals — :func:`environment_irradiance`,
    :func:`lights_irradiance`.
-   **glossy**: radiance reflected towards a viewer by a GGX microfacet
    BRDF (Walter et al. 2007; height-correlated Smith masking, Heitz 2014;
    Fresnel 1, so that the error is the lighting's, not the material's) at
    roughnesses :data:`GLOSSY_ROUGHNESS`, over normals and views at
    :data:`VIEW_ANGLES` from each normal — :func:`environment_glossy`,
    :func:`lights_glossy`.
-   **shadow**: irradiance on the ground around a unit sphere resting on it
    (ground normal = the world's up), with exact ray–sphere visibility —
    :func:`environment_shadow`, :func:`lights_shadow`.
-   **render cost**: how many importance-sampled dome samples per shading
    point give the same diffuse error as the rig — :func:`dome_samples_for_error`.

:func:`evaluate_lights` runs them and returns a report.

**Aggregation and its error.** The texture is summed into blocks
(:func:`usdlightcut.projection.block_sums`). For diffuse each block keeps its
vector irradiance ``M_b = Σ L Δω d``, so ``Σ_b max(0, n·M_b)`` is exact for
every block wholly above or below the horizon of n; a block the horizon
crosses errs by at most its energy times ``sin`` of its angular size, which
bounds the error (``bound`` of :func:`environment_irradiance`: a worst case,
far above the error itself). Glossy and shadow blocks are points at their
energy centroid. Every truth is also computed with a quarter of the blocks
(``aggregation`` in the report, ``quarterBlocksChange``): halving the block
side leaves an error of change/(2ᵖ − 1), p the order, so the error left is
at most the change itself (a first-order error such as a shadow edge
crossing a block) and a third of it for a second-order one. Where the
blocks are already single texels (small maps), the truth is exact up to the
texel's own extent and the change reads 0.

This module knows nothing of USD.
"""

from __future__ import annotations

import math

import numpy as np

from usdlightcut.projection.latlong import block_sums, coarser_block_sums, row_solid_angles
from usdlightcut.projection.sphere import fibonacci_sphere
from usdlightcut.refit import block_size, cap_irradiance, moment_irradiance
from usdlightcut.rig import DistantLight
from usdlightcut.sampling.summed_area import BT709_LUMINANCE

__all__ = [
    "EFFECTS",
    "GLOSSY_ROUGHNESS",
    "VIEW_ANGLES",
    "sphere_normals",
    "environment_irradiance",
    "lights_irradiance",
    "irradiance_error",
    "ggx_reflectance",
    "environment_glossy",
    "lights_glossy",
    "ground_points",
    "environment_shadow",
    "lights_shadow",
    "dome_samples_for_error",
    "DomeReference",
    "BlockSums",
    "evaluate_lights",
]

#: Effects :func:`evaluate_lights` knows.
EFFECTS = ("diffuse", "glossy", "shadow")

#: GGX roughnesses α of the glossy effect.
GLOSSY_ROUGHNESS = (0.2, 0.5, 0.8)

#: Angles (degrees) between the normal and each view of the glossy effect.
VIEW_ANGLES = (0.0, 45.0, 75.0)

DIFFUSE_NORMALS = 1500
GLOSSY_NORMALS = 96
#: Blocks of the texture for the diffuse, glossy and shadow truths.
DIFFUSE_CELLS = 1 << 17
GLOSSY_CELLS = 1 << 15
SHADOW_CELLS = 1 << 19
#: Blocks for the variance of dome sampling (a ratio, not a small error).
RENDER_COST_CELLS = 1 << 13
#: Directions per cone light where visibility or a BRDF varies across it.
CONE_SAMPLES = 64


def sphere_normals(count: int) -> np.ndarray:
    """
    ``count`` unit vectors on a Fibonacci spiral (equal-area, deterministic).

    Examples
    --------
    >>> n = sphere_normals(100)
    >>> n.shape, bool(np.allclose(np.linalg.norm(n, axis=1), 1))
    ((100, 3), True)
    """
    return fibonacci_sphere(count)


class BlockSums:
    """
    The :func:`usdlightcut.projection.block_sums` of one map at any block
    size, each computed once, and a coarser one from a finer one
    (:func:`usdlightcut.projection.coarser_block_sums`) instead of another
    pass over the texels: the truths of every effect, and their quarter-block
    checks, share one pass at the finest block.
    """

    def __init__(self, rgb: np.ndarray):
        self.rgb = rgb
        self._sums: dict[int, tuple] = {}

    def __call__(self, block: int) -> tuple[np.ndarray, np.ndarray]:
        if block not in self._sums:
            finer = [b for b in self._sums if b < block and block % b == 0 and (block // b) & (block // b - 1) == 0]
            if finer:
                b = max(finer)
                energy, moment, rows, columns = self._sums[b]
                while b < block:
                    energy, moment, rows, columns = coarser_block_sums(energy, moment, rows, columns)
                    b *= 2
            else:
                height, width = self.rgb.shape[:2]
                energy, moment = block_sums(self.rgb, row_solid_angles(height, width), block)
                rows, columns = -(-height // block), -(-width // block)
            self._sums[block] = (energy, moment, rows, columns)
        return self._sums[block][:2]


def _blocks(rgb: np.ndarray, scale: np.ndarray, block: int, sums: BlockSums | None = None):
    """RGB energy ``(B, 3)`` and per-channel vector irradiance ``(B, 3, 3)`` of k×k blocks."""
    energy, moment = (sums or BlockSums(rgb))(block)
    return energy * scale, moment * scale[None, :, None]


def _point_blocks(rgb, scale, rotation, luminance_weights, cells, sums=None) -> tuple[np.ndarray, np.ndarray]:
    """Blocks as points: world direction of the luminance centroid, RGB energy; empty blocks dropped."""
    height, width = rgb.shape[:2]
    energy, moment = _blocks(rgb, scale, block_size(height, width, cells), sums)
    keep = energy @ luminance_weights > 0
    centroid = np.einsum("bck,c->bk", moment[keep], luminance_weights)
    length = np.linalg.norm(centroid, axis=1, keepdims=True)
    directions = centroid / np.where(length > 0, length, 1.0)
    return directions @ np.asarray(rotation, np.float64).T, energy[keep]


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
    _, moment = _blocks(rgb, scale, block, sums)
    normals_local = np.asarray(normals, np.float64) @ rotation  # n·(R m) = (Rᵀn)·m
    result = moment_irradiance(normals_local, moment, single=single)
    block_angle = block * math.pi / rgb.shape[0]
    bound = math.sin(min(block_angle * math.sqrt(2.0), math.pi / 2)) if block > 1 else 0.0
    return result, bound


def _cone_directions(half_angle: float, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """
    Stratified directions over a cone about +Z with equal solid angle each,
    and weights so that a facing surface receives exactly 1.
    """
    if half_angle <= 0.0:
        return np.array([[0.0, 0.0, 1.0]]), np.ones(1)
    rings = max(1, int(round(math.sqrt(samples / 2))))
    per_ring = max(1, samples // rings)
    cos_max = math.cos(half_angle)
    ring = (np.arange(rings) + 0.5) / rings
    cos_theta = 1.0 - ring * (1.0 - cos_max)
    phi = 2.0 * math.pi * (np.arange(per_ring) + 0.5) / per_ring
    cos_theta, phi = np.meshgrid(cos_theta, phi, indexing="ij")
    sin_theta = np.sqrt(np.maximum(0.0, 1.0 - cos_theta**2))
    local = np.stack(
        [sin_theta * np.cos(phi), sin_theta * np.sin(phi), cos_theta], -1
    ).reshape(-1, 3)
    weights = np.ones(len(local)) / local[:, 2].sum()
    return local, weights


def _frame(axis: np.ndarray) -> np.ndarray:
    """Rotation whose third column is ``axis``."""
    z = axis / np.linalg.norm(axis)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], axis=1)


def _cone_points(lights: list[DistantLight], samples: int) -> tuple[np.ndarray, np.ndarray]:
    """Every light as sample directions ``(S, 3)`` with RGB weights ``(S, 3)`` (E⊥-normalised)."""
    directions, energies = [], []
    for light in lights:
        local, weights = _cone_directions(math.radians(light.angle) / 2.0, samples)
        directions.append(local @ _frame(light.direction).T)
        energies.append(weights[:, None] * light.illuminance[None, :])
    if not directions:
        return np.zeros((0, 3)), np.zeros((0, 3))
    return np.concatenate(directions), np.concatenate(energies)


def lights_irradiance(lights: list[DistantLight], normals: np.ndarray) -> np.ndarray:
    """
    Irradiance of distant lights on each normal, each light a cone of
    uniform radiance (``inputs:angle``) normalised so that a surface facing
    it receives E⊥ (``inputs:normalize = true``): the closed form of
    :func:`usdlightcut.refit.cap_irradiance`.

    Examples
    --------
    >>> from usdlightcut.rig import Region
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


def irradiance_error(reference: np.ndarray, approximation: np.ndarray, weights: np.ndarray = BT709_LUMINANCE) -> dict:
    """
    Errors of ``approximation`` against ``reference`` (``(K, 3)`` RGB):
    ``relRMS`` (RMS error over RMS reference, in luminance), ``maxRel``
    (largest relative luminance error where the reference exceeds 1% of its
    maximum) and ``relRMSrgb`` (relRMS per channel); luminance with
    ``weights`` (the texture's colour space).

    Examples
    --------
    >>> e = irradiance_error(np.ones((4, 3)), np.full((4, 3), 1.01))
    >>> round(e["relRMS"], 12), round(e["maxRel"], 12)
    (0.01, 0.01)
    """
    y_ref = reference @ weights
    y_app = approximation @ weights
    rms = float(np.sqrt(np.mean(y_ref**2))) if y_ref.size else 0.0
    rel_rms = float(np.sqrt(np.mean((y_app - y_ref) ** 2)) / rms) if rms > 0 else 0.0
    mask = y_ref > 0.01 * y_ref.max() if y_ref.size else y_ref.astype(bool)
    max_rel = float(np.max(np.abs(y_app - y_ref)[mask] / y_ref[mask])) if np.any(mask) else 0.0
    channel_rms = np.sqrt(np.mean(reference**2, axis=0))
    channel_err = np.sqrt(np.mean((approximation - reference) ** 2, axis=0))
    rgb = [float(e / r) if r > 0 else 0.0 for e, r in zip(channel_err, channel_rms)]
    return {"relRMS": rel_rms, "maxRel": max_rel, "relRMSrgb": rgb}


# --- glossy ---------------------------------------------------------------


def _smith_lambda(cos_theta: np.ndarray, alpha: float) -> np.ndarray:
    """Λ of the GGX distribution: (−1 + √(1 + α² tan²θ)) / 2 (Heitz 2014, eq. 72)."""
    cos2 = np.clip(cos_theta * cos_theta, 1e-12, 1.0)
    return 0.5 * (-1.0 + np.sqrt(1.0 + alpha * alpha * (1.0 - cos2) / cos2))


def ggx_reflectance(normal: np.ndarray, view: np.ndarray, light: np.ndarray, alpha: float) -> np.ndarray:
    """
    ``f(l, v)·max(0, n·l)`` of the GGX microfacet BRDF with Fresnel 1 and
    height-correlated Smith masking-shadowing:
    ``D(h)·G₂(v, l) / (4·(n·v))`` where n·l > 0 and n·v > 0, else 0.

    Broadcasts over leading axes of ``normal``, ``view`` (unit vectors)
    and ``light`` (unit vectors).

    Examples
    --------
    Mirror configuration at normal incidence: D(n) = 1/(π α²), G₂ = 1:

    >>> n = np.array([0.0, 0.0, 1.0])
    >>> round(float(ggx_reflectance(n, n, n, 0.5)), 9) == round(1 / (4 * np.pi * 0.25), 9)
    True
    """
    cos_v = np.sum(normal * view, axis=-1)
    cos_l = np.sum(normal * light, axis=-1)
    half = view + light
    half_length = np.linalg.norm(half, axis=-1)
    cos_h = np.sum(normal * half, axis=-1) / np.where(half_length > 0, half_length, 1.0)
    a2 = alpha * alpha
    denominator = cos_h * cos_h * (a2 - 1.0) + 1.0
    distribution = a2 / (math.pi * denominator * denominator)
    masking = 1.0 / (1.0 + _smith_lambda(cos_v, alpha) + _smith_lambda(cos_l, alpha))
    value = distribution * masking / (4.0 * np.where(cos_v > 0, cos_v, 1.0))
    return np.where((cos_l > 0) & (cos_v > 0) & (half_length > 0), value, 0.0)


def glossy_configurations(count: int = GLOSSY_NORMALS) -> tuple[np.ndarray, np.ndarray]:
    """
    ``(normals, views)``, each ``(count·len(VIEW_ANGLES), 3)``: every normal
    of a Fibonacci set with views tilted from it by :data:`VIEW_ANGLES`,
    towards a fixed tangent (azimuth varies with the normal).
    """
    normals = sphere_normals(count)
    views = []
    for angle in np.radians(VIEW_ANGLES):
        tangent = np.array([_frame(n)[:, 0] for n in normals])
        views.append(math.cos(angle) * normals + math.sin(angle) * tangent)
    return np.tile(normals, (len(VIEW_ANGLES), 1)), np.concatenate(views)


def _reflected(normals, views, directions, energies, alpha) -> np.ndarray:
    """``Σ_j E_j f(l_j, v) max(0, n·l_j)`` for point sources, per configuration, RGB."""
    result = np.zeros((len(normals), 3))
    for start in range(0, len(directions), 4096):
        d = directions[start : start + 4096]
        f = ggx_reflectance(normals[:, None, :], views[:, None, :], d[None, :, :], alpha)
        result += f @ energies[start : start + 4096]
    return result


def environment_glossy(rgb, normals, views, alpha, *, scale, rotation, luminance_weights, cells=GLOSSY_CELLS,
                       sums=None):
    """Radiance reflected by the GGX BRDF of roughness ``alpha`` under the dome (RGB, per configuration)."""
    directions, energies = _point_blocks(rgb, scale, rotation, luminance_weights, cells, sums)
    return _reflected(normals, views, directions, energies, alpha)


def lights_glossy(lights, normals, views, alpha, *, samples=CONE_SAMPLES):
    """Radiance reflected by the GGX BRDF under the lights, each a uniform cone."""
    directions, energies = _cone_points(lights, samples)
    return _reflected(normals, views, directions, energies, alpha)


# --- shadow ---------------------------------------------------------------

#: Distances from the sphere's contact point of the ground points, in radii.
SHADOW_DISTANCES = (0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0)
SHADOW_AZIMUTHS = 12


def ground_points(up: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    The canonical occluder case: ``(points, centre)`` — ground points
    (plane through the origin, normal ``up``) at :data:`SHADOW_DISTANCES`
    from the contact point of a unit sphere of centre ``up``.
    """
    up = np.asarray(up, np.float64) / np.linalg.norm(up)
    frame = _frame(up)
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
    directions, energies = _point_blocks(rgb, scale, rotation, luminance_weights, cells, sums)
    return _shadowed_irradiance(points, up, centre, directions, energies)


def lights_shadow(lights, points, up, centre, *, samples=CONE_SAMPLES):
    """Ground irradiance under the lights (uniform cones) with the sphere's shadow."""
    directions, energies = _cone_points(lights, samples)
    return _shadowed_irradiance(points, up, centre, directions, energies)


# --- render cost ----------------------------------------------------------


def _sampling_moments(rgb, normals, *, scale, rotation, luminance_weights, cells=DIFFUSE_CELLS, sums=None):
    """Per normal: E(n) and W·∫ Y max(0, n·ω)² dω, the two moments of the dome estimator."""
    directions, energies = _point_blocks(rgb, scale, rotation, luminance_weights, cells, sums)
    luminance = energies @ luminance_weights
    cosine = np.maximum(normals @ directions.T, 0.0)
    return cosine @ luminance, float(luminance.sum()) * ((cosine * cosine) @ luminance)


def _samples_for(moments, error: float) -> float:
    mean, second = moments
    variance = np.maximum(second - mean**2, 0.0)
    if error <= 0:
        return math.inf
    return float(np.mean(variance) / (error * error * np.mean(mean**2)))


def dome_samples_for_error(rgb, error, *, scale, rotation, luminance_weights, normals=None):
    """
    Dome samples per shading point that importance-sampled dome lighting
    needs for a diffuse relRMS of ``error`` (the rig's).

    Derivation. A renderer samples the dome with density p(ω) = Y(ω)/W,
    ``W = ∫ Y dω``; one sample estimates the luminance irradiance as
    ``Ê = W·max(0, n·ω)``, unbiased, with variance
    ``σ²(n) = W·∫ Y max(0, n·ω)² dω − E(n)²``. With S samples the mean
    squared error is σ²/S, so over the normals the relRMS is
    ``√(mean σ² / S) / √(mean E²)``; equal to ``error`` when
    ``S = mean σ² / (error² · mean E²)``. This models the renderer's light
    sampling alone; cosine-weighted BRDF sampling, combined by MIS, can do
    better where the dome is bright and smooth (on a constant dome it has no
    variance at all), so S is an upper estimate of the dome's cost.

    Examples
    --------
    A constant dome of radiance 1: W = 4π, E = π and W·∫ max(0, cos)² dω =
    4π·2π/3, so one sample's relative variance is (8π²/3 − π²)/π² = 5/3 and
    a 1% error takes 5/3·10⁴ samples:

    >>> round(dome_samples_for_error(np.ones((64, 128, 3)), 0.01, scale=np.ones(3),
    ...       rotation=np.eye(3), luminance_weights=np.full(3, 1 / 3)) / 1e4, 2)
    1.67
    """
    normals = sphere_normals(DIFFUSE_NORMALS) if normals is None else normals
    return _samples_for(_sampling_moments(rgb, normals, scale=scale, rotation=rotation,
                                          luminance_weights=luminance_weights, cells=RENDER_COST_CELLS), error)


# --- the report -----------------------------------------------------------


class DomeReference:
    """
    The dome's truth for each of ``effects``, computed once, against which
    any number of rigs are then measured with :meth:`evaluate`.

    Parameters
    ----------
    rgb
        ``(H, W, 3)`` latlong texture.
    scale
        RGB factor from texture to radiance.
    rotation
        Dome-to-world rotation.
    luminance_weights
        Of the texture's colour space.
    up
        The world's up (the ground normal of the shadow case).
    effects
        Some of :data:`EFFECTS`.
    glossy_alpha
        GGX roughnesses α of the glossy effect (default
        :data:`GLOSSY_ROUGHNESS`; a scene's, see :mod:`usdlightcut.budget`).
    blocks
        Fraction of the default block counts (:data:`DIFFUSE_CELLS`, …),
        or a dict of them by effect: ``0.25`` is 4× faster and leaves about
        2× the aggregation error, which ``aggregation`` reports as always,
        with ``texelsPerBlock`` (1: the truth is the texture's own texels).

    The diffuse truth uses float32 products (rounding 1e-7 relative).
    """

    def __init__(
        self,
        rgb: np.ndarray,
        *,
        scale: np.ndarray,
        rotation: np.ndarray,
        luminance_weights: np.ndarray = BT709_LUMINANCE,
        up: np.ndarray = np.array([0.0, 1.0, 0.0]),
        effects=EFFECTS,
        glossy_alpha=GLOSSY_ROUGHNESS,
        blocks: float | dict = 1.0,
    ):
        unknown = sorted(set(effects) - set(EFFECTS))
        if unknown:
            raise ValueError(f"unknown effect {unknown[0]!r}; choose from {', '.join(EFFECTS)}")
        self.effects = tuple(effect for effect in EFFECTS if effect in effects)
        self.weights = np.asarray(luminance_weights, np.float64)
        scale = np.asarray(scale, np.float64)
        rotation = np.asarray(rotation, np.float64)
        height, width = rgb.shape[:2]
        fraction = blocks if isinstance(blocks, dict) else dict.fromkeys(EFFECTS, blocks)
        fraction = {effect: float(fraction.get(effect, 1.0)) for effect in EFFECTS}
        # One pass over the texels at the finest block any truth needs; the rest are sums of those.
        sums = BlockSums(rgb)
        cells = {"diffuse": DIFFUSE_CELLS, "glossy": GLOSSY_CELLS, "shadow": SHADOW_CELLS}
        finest = min(block_size(height, width, int(cells[effect] * fraction[effect])) for effect in self.effects) \
            if self.effects else None
        if finest is not None:
            sums(finest)
        kw = dict(scale=scale, rotation=rotation, luminance_weights=self.weights, sums=sums)
        # In float64 from the texels: the energy ratio is checked to 1e-6.
        totals = row_solid_angles(height, width) @ rgb.sum(axis=1, dtype=np.float64)
        self.energy = float(totals @ (scale * self.weights))
        self.aggregation: dict = {}
        if "diffuse" in self.effects:
            self.normals = sphere_normals(DIFFUSE_NORMALS)
            block = block_size(height, width, int(DIFFUSE_CELLS * fraction["diffuse"]))
            self.diffuse, bound = environment_irradiance(rgb, self.normals, scale=scale, rotation=rotation, block=block,
                                                         single=True, sums=sums)
            coarse, _ = environment_irradiance(rgb, self.normals, scale=scale, rotation=rotation, block=2 * block,
                                               single=True, sums=sums)
            rms = float(np.sqrt(np.mean((self.diffuse @ self.weights) ** 2)))
            self.aggregation["diffuse"] = {
                "quarterBlocksChange": irradiance_error(self.diffuse, coarse)["relRMS"],
                "bound": bound * self.energy / rms if rms > 0 else 0.0,
                "texelsPerBlock": block,
            }
            self._render_cost = _sampling_moments(rgb, self.normals, cells=RENDER_COST_CELLS, **kw)
        if "glossy" in self.effects:
            self.configurations = glossy_configurations()
            self.glossy = {}
            worst = 0.0
            alphas = tuple(sorted({float(alpha) for alpha in glossy_alpha}))
            if not alphas or min(alphas) <= 0 or max(alphas) > 1:
                raise ValueError(f"GGX roughness must be in (0, 1], got {glossy_alpha}")
            for alpha in alphas:
                cells = int(GLOSSY_CELLS * fraction["glossy"])
                self.glossy[alpha] = environment_glossy(rgb, *self.configurations, alpha, cells=cells, **kw)
                coarse = environment_glossy(rgb, *self.configurations, alpha, cells=cells // 4, **kw)
                worst = max(worst, irradiance_error(self.glossy[alpha], coarse)["relRMS"])
            self.aggregation["glossy"] = {"quarterBlocksChange": worst,
                                          "texelsPerBlock": block_size(height, width, cells)}
        if "shadow" in self.effects:
            self.up = np.asarray(up, np.float64) / np.linalg.norm(up)
            self.points, self.centre = ground_points(self.up)
            cells = int(SHADOW_CELLS * fraction["shadow"])
            self.shadow = environment_shadow(rgb, self.points, self.up, self.centre, cells=cells, **kw)
            coarse = environment_shadow(rgb, self.points, self.up, self.centre, cells=cells // 4, **kw)
            self.aggregation["shadow"] = {"quarterBlocksChange": irradiance_error(self.shadow, coarse)["relRMS"],
                                          "texelsPerBlock": block_size(height, width, cells)}

    def evaluate(
        self,
        lights: list[DistantLight],
        *,
        specular_lights: list[DistantLight] | None = None,
        dome_diffuse: float = 0.0,
        dome_specular: float = 0.0,
    ) -> dict:
        """
        The rig's error for each effect: the approximation is what a
        renderer adds up, the lights plus what of the dome still lights.

        Parameters
        ----------
        lights
            The rig as it lights diffuse surfaces (E⊥ times each light's
            ``inputs:diffuse``, over the source dome's).
        specular_lights
            The rig as it lights glossy surfaces (``inputs:specular``);
            ``lights`` if None. Hybrid mode: none.
        dome_diffuse, dome_specular
            The dome's own multipliers beside the rig, over the source
            dome's: 0 when the rig replaces it, 1 for specular in hybrid
            mode, 1 for both in add mode (its light counted twice).

        Returns
        -------
        dict
            ``{"energy": Σ E⊥ / ∫ L dω (luminance), "diffuse": {...},
            "renderCost": {...}, "glossy": {"0.2": {...}, …},
            "shadow": {...}, "aggregation": {...}}`` for the effects of the
            reference; each error as :func:`irradiance_error` gives it.
        """
        specular_lights = lights if specular_lights is None else specular_lights
        carried = sum(float(light.illuminance @ self.weights) for light in lights)
        report: dict = {"energy": carried / self.energy if self.energy > 0 else math.nan}
        if "diffuse" in self.effects:
            approximation = lights_irradiance(lights, self.normals) + dome_diffuse * self.diffuse
            report["diffuse"] = irradiance_error(self.diffuse, approximation, self.weights)
            report["renderCost"] = {
                "lights": len(lights),
                "domeSamplesForEqualDiffuseError": _samples_for(self._render_cost, report["diffuse"]["relRMS"]),
            }
        if "glossy" in self.effects:
            report["glossy"] = {
                f"{alpha:g}": irradiance_error(
                    truth, lights_glossy(specular_lights, *self.configurations, alpha) + dome_specular * truth,
                    self.weights,
                )
                for alpha, truth in self.glossy.items()
            }
        if "shadow" in self.effects:
            approximation = lights_shadow(lights, self.points, self.up, self.centre) + dome_diffuse * self.shadow
            report["shadow"] = irradiance_error(self.shadow, approximation, self.weights)
        report["aggregation"] = self.aggregation
        return report


def evaluate_lights(rgb: np.ndarray, lights: list[DistantLight], *, effects=EFFECTS, **options) -> dict:
    """
    :meth:`DomeReference.evaluate` of ``lights`` against a reference made
    for them (keyword options go to whichever takes them).

    Examples
    --------
    One light that is the whole environment:

    >>> from usdlightcut.rig import Region
    >>> from usdlightcut.projection.latlong import texel_directions
    >>> rgb = np.zeros((32, 64, 3), np.float32); rgb[8, 20] = 1000.0
    >>> e = 1000.0 * row_solid_angles(32, 64)[8]
    >>> light = DistantLight(texel_directions(32, 64)[8, 20], np.full(3, e), 0.0, Region(8, 9, 20, 21), 1.0)
    >>> report = evaluate_lights(rgb, [light], scale=np.ones(3), rotation=np.eye(3), effects=("diffuse",))
    >>> report["diffuse"]["relRMS"] < 1e-6, round(report["energy"], 12)
    (True, 1.0)
    """
    evaluate_keys = {"specular_lights", "dome_diffuse", "dome_specular"}
    reference = DomeReference(rgb, effects=effects, **{k: v for k, v in options.items() if k not in evaluate_keys})
    return reference.evaluate(lights, **{k: v for k, v in options.items() if k in evaluate_keys})

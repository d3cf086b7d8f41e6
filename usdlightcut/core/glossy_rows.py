"""
Glossy rows: GGX radiance of cone lights and of the dome at fixed pairs
=======================================================================

-   :class:`GlossySample`: the fit's own (normal, view) pairs and GGX
    roughnesses (:data:`GLOSSY_BAR_ALPHA`).
-   :func:`cone_rows`: the radiance a GGX surface reflects at every pair
    per unit E⊥ of each light, a ``normalize = true`` uniform cone, with
    its derivatives as the light's axis moves.
-   :func:`lights_glossy`: the lights' reflected luminance, those rows
    weighted by their E⊥.
-   :func:`dome_glossy`: the dome's, from blocks of the map as point
    sources.

Why. The irradiance fit (:mod:`usdlightcut.core.fit`) moves light for
diffuse and can pay for it in glossy (issue 19). Rows of the lights'
glossy radiance against the dome's let the fit keep glossy too; the fit's
Levenberg–Marquardt needs their derivatives with respect to each light's
two tangent moves, here analytic
(:func:`usdlightcut.core.ggx_Walter2007.ggx_from_cosines` with ``slope``),
not finite differences. The sample is the fit's, not the evaluator's: the
normals of :func:`usdlightcut.core.irradiance.fit_normals` (a Fibonacci set
turned by a fixed rotation), each seen from 0°, 45° and 75° towards the
first axis of its tangent frame, so that what the fit matches is never
what the evaluator measures.

Both sides are point sources, as in the evaluator
(:mod:`usdlightcut.evaluation.glossy`): a light is the points of
:func:`usdlightcut.core.geometry.cone_directions` (weights summing to E⊥
on a surface facing it), the dome one point per block of texels at its
luminance centroid with its energy.

This module knows nothing of USD.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from threadpoolctl import threadpool_limits

from usdlightcut.core.geometry import tangent_frame, unit
from usdlightcut.core.ggx_Walter2007 import ggx_from_cosines
from usdlightcut.core.irradiance import block_size, fit_normals
from usdlightcut.core.projection.latlong import block_sums, row_solid_angles

__all__ = ["GLOSSY_BAR_ALPHA", "GLOSSY_VIEW_ANGLES", "GLOSSY_SAMPLE_NORMALS", "GLOSSY_DOME_CELLS", "GlossySample",
           "viewed_pairs", "cone_rows", "lights_glossy", "dome_glossy"]

#: GGX roughnesses of the glossy bar the fit keeps (issue 19's acceptance: α = 0.2 and 0.5).
GLOSSY_BAR_ALPHA = (0.2, 0.5)

#: Angles (degrees) between each normal and its views (the evaluator's too).
GLOSSY_VIEW_ANGLES = (0.0, 45.0, 75.0)

#: Normals of the fit's glossy sample (× 3 views: 768 pairs per roughness).
GLOSSY_SAMPLE_NORMALS = 256

#: Blocks of the map for the dome's glossy: the evaluator's truth's resolution (at 8 192 the target's own
#: error, ~0.05 %, was as large as the glossy-keeping fit's errors compared at N = 64–128).
GLOSSY_DOME_CELLS = 1 << 15

#: The smallest roughness at which :func:`dome_glossy` sums in float32 (within 6e-6 of float64 there).
_SINGLE_ALPHA = 0.2

#: Entries (point sources × pairs) of one chunk's temporaries: 512 KB each in float64, within a core's L2 cache
#: (N = 64 with slope: 83–95 ms at 2^16 to 2^18 entries, 100 ms at 2^20).
_CHUNK_ENTRIES = 1 << 16


def viewed_pairs(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    ``(normals, views)``, each ``(len(normals)·3, 3)``: every normal seen from
    :data:`GLOSSY_VIEW_ANGLES`, the views tilted towards the first axis of
    its :func:`~usdlightcut.core.geometry.tangent_frame` (so the azimuth
    varies with the normal), view-major (every normal at 0°, then at 45°,
    then at 75°). The fit's sample and the evaluator's are both made so.
    """
    tangent = tangent_frame(unit(normals))[..., 0]
    views = [math.cos(angle) * normals + math.sin(angle) * tangent for angle in np.radians(GLOSSY_VIEW_ANGLES)]
    return np.tile(normals, (len(GLOSSY_VIEW_ANGLES), 1)), np.concatenate(views)


@dataclass(frozen=True, eq=False)
class GlossySample:
    """
    (normal, view) pairs and the GGX roughnesses at which glossy radiance is
    matched: ``normals`` and ``views`` ``(P, 3)``, unit, views above their
    normals; ``alphas``.

    Examples
    --------
    >>> sample = GlossySample.of(4)
    >>> sample.normals.shape, sample.alphas, len(sample)
    ((12, 3), (0.2, 0.5), 12)
    >>> np.degrees(np.arccos(sample.cos_v[::4])).round(9).tolist()  # the views of the first normal
    [0.0, 45.0, 75.0]
    """

    normals: np.ndarray
    views: np.ndarray
    alphas: tuple

    @classmethod
    def of(cls, count: int = GLOSSY_SAMPLE_NORMALS, alphas=GLOSSY_BAR_ALPHA) -> "GlossySample":
        """
        The fit's sample: ``count`` :func:`~usdlightcut.core.irradiance.fit_normals`,
        each with views tilted by :data:`GLOSSY_VIEW_ANGLES` towards the first
        axis of its :func:`~usdlightcut.core.geometry.tangent_frame`; the
        pairs view-major (every normal at 0°, then at 45°, then at 75°).
        """
        return cls(*viewed_pairs(fit_normals(count)), tuple(float(alpha) for alpha in alphas))

    def __len__(self) -> int:
        return len(self.normals)

    @property
    def cos_v(self) -> np.ndarray:
        """n·v of every pair, ``(P,)``."""
        return np.sum(self.normals * self.views, axis=1)


def _cone_points(half_angles: np.ndarray, points: int) -> tuple[np.ndarray, np.ndarray]:
    """
    :func:`~usdlightcut.core.geometry.cone_directions`' local points of every
    half-angle at once, ``(N, K, 3)`` about +Z, and each cone's weight
    ``(N,)`` (its points all weigh the same). A cone of angle 0 is K copies
    of its axis of weight 1/K each (cone_directions gives the axis once,
    weight 1: the same sum to rounding), so that every light has K points.
    """
    rings = max(1, int(round(math.sqrt(points / 2))))
    per_ring = max(1, points // rings)
    ring = (np.arange(rings) + 0.5) / rings
    cos_max = np.cos(np.maximum(np.asarray(half_angles, np.float64), 0.0))
    cos_theta = 1.0 - ring[None, :] * (1.0 - cos_max)[:, None]
    phi = 2.0 * math.pi * (np.arange(per_ring) + 0.5) / per_ring
    cos_theta = np.repeat(cos_theta[:, :, None], per_ring, axis=2)
    sin_theta = np.sqrt(np.maximum(0.0, 1.0 - cos_theta**2))
    local = np.stack([sin_theta * np.cos(phi), sin_theta * np.sin(phi), cos_theta], -1)
    local = local.reshape(len(cos_max), rings * per_ring, 3)
    return local, 1.0 / local[:, :, 2].sum(axis=1)


def _axis_turns(frames: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    The angular velocities ``(N, 3)`` of a cone's points as its axis d moves
    along the first and the second column (x, y) of its tangent frame, the
    points following ``tangent_frame(unit(d + ε t))`` exactly: along y the
    frame turns rigidly, ``ω = d × y = −x``; along x it turns by
    ``ω = d × x = y`` and also twists about d by ``τ = (h·d)/|h × d|``
    (h the frame's helper axis, +X or +Y; ``∂x/∂ε = −d + τ y``), which moves
    a 40° cone's points by up to τ sin 40° per radian, τ reaching 2 near
    the helper's switch.
    """
    x, y, z = frames[..., 0], frames[..., 1], frames[..., 2]
    helper = np.where(np.abs(z[:, :1]) < 0.9, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    twist = np.sum(helper * z, axis=1) / np.linalg.norm(np.cross(helper, z), axis=1)
    return y + twist[:, None] * z, -x


def cone_rows(directions: np.ndarray, half_angles: np.ndarray, sample: GlossySample, points: int = 18, *,
              slope: bool = False) -> np.ndarray | tuple[np.ndarray, np.ndarray, np.ndarray]:
    """
    The GGX radiance ``Σ_k w f(l_k, v) max(0, n·l_k)`` at every pair and
    roughness of ``sample`` per unit E⊥ of each light, a ``normalize =
    true`` uniform cone of half-angle ``half_angles`` (radians) about
    ``directions`` ``(N, 3)`` sampled as
    :func:`~usdlightcut.core.geometry.cone_directions` samples it
    (``points`` directions; a cone of angle 0 is its axis): ``(N,
    len(alphas)·P)``, α-major (every pair at ``alphas[0]``, then at
    ``alphas[1]``, …).

    With ``slope = True`` also ``(d1, d2)``, the same shape: the derivative
    of each light's row as its axis d moves along the first (resp. second)
    column t of ``tangent_frame(d)``, to ``unit(d + ε t)``, its cone's points
    following that direction's frame exactly (a turn of the points, with
    the frame's twist about d along the first column:
    :func:`_axis_turns`), through the analytic slopes of
    :func:`~usdlightcut.core.ggx_Walter2007.ggx_from_cosines`, with n·v fixed
    and ``∂(n·l)/∂ε = n·(ω × l)``, ``∂(v·l)/∂ε = v·(ω × l)``.

    Vectorised over lights and their points, a chunk of lights at a time,
    the roughnesses sharing their geometry; the slopes are summed over each
    cone's points before they meet the turns (:func:`_moved`). Cost (one
    core of the shared 2-core machine, 256 normals × 3 views, 2
    roughnesses, 18 points, lights of 0–40°, best of 7): N = 16 15 ms,
    with ``slope`` 20 ms; N = 64 49 ms, with ``slope`` 76 ms (finite
    differences would be three row evaluations, 45 and 150 ms).

    Examples
    --------
    One pair at normal incidence (n = v = +Z) and a light of no angle along
    it: the mirror configuration, D(n)·G₂/(4 n·v) = 1/(4π α²); at the
    peak of the lobe moving the light changes nothing to first order:

    >>> z = np.array([[0.0, 0.0, 1.0]])
    >>> sample = GlossySample(z, z, (0.5,))
    >>> rows, d1, d2 = cone_rows(z, np.zeros(1), sample, slope=True)
    >>> bool(np.isclose(rows[0, 0], 1 / (4 * np.pi * 0.25))), abs(float(d1[0, 0])) < 1e-12, abs(float(d2[0, 0])) < 1e-12
    (True, True, True)

    A wide cone spreads the same E⊥ over the lobe, so less of it reaches
    the peak:

    >>> float(cone_rows(z, np.radians([40.0]), sample)[0, 0]) < float(rows[0, 0])
    True
    """
    directions = np.asarray(directions, np.float64).reshape(-1, 3)
    half_angles = np.broadcast_to(np.asarray(half_angles, np.float64), (len(directions),))
    frames = tangent_frame(unit(directions))
    local, weights = _cone_points(half_angles, points)
    count, per, pairs = len(directions), local.shape[1], len(sample)
    shape = (count, len(sample.alphas) * pairs)
    rows = np.empty(shape)
    d1, d2 = (np.empty(shape), np.empty(shape)) if slope else (None, None)
    turns = _axis_turns(frames) if slope else None
    cos_v = sample.cos_v[None, :]
    step = max(1, _CHUNK_ENTRIES // (per * pairs))
    for start in range(0, count, step):
        lights = slice(start, start + step)
        size = len(frames[lights])
        world = np.einsum("nij,nkj->nki", frames[lights], local[lights])  # (lights, points, 3)
        flat = world.reshape(-1, 3)
        cos_l, v_dot_l = flat @ sample.normals.T, flat @ sample.views.T
        w = weights[lights, None]
        for a, result in enumerate(ggx_from_cosines(cos_v, cos_l, v_dot_l, sample.alphas, slope=slope)):
            columns = slice(a * pairs, (a + 1) * pairs)
            value = result[0] if slope else result
            rows[lights, columns] = w * value.reshape(size, per, pairs).sum(axis=1)
            if slope:
                moved = _moved(result[1:], world, sample)
                d1[lights, columns] = w * np.einsum("npj,nj->np", moved, turns[0][lights])
                d2[lights, columns] = w * np.einsum("npj,nj->np", moved, turns[1][lights])
    return (rows, d1, d2) if slope else rows


def _moved(slopes: tuple[np.ndarray, np.ndarray], world: np.ndarray, sample: GlossySample) -> np.ndarray:
    """
    ``G (lights, P, 3)`` such that a light's row changes by ``ω·G`` as its
    points turn by ω: each point moves by ``ω × l``, so n·l by
    ``n·(ω × l) = ω·(l × n)`` and v·l by ``ω·(l × v)``; summed over the
    points with the slopes ``∂f/∂n·l`` and ``∂f/∂v·l`` that is
    ``ω·[(Σ_k ∂f/∂n·l · l_k) × n + (Σ_k ∂f/∂v·l · l_k) × v]``: two small
    batched products instead of four (points × pairs) arrays per turn.
    """
    size, per = world.shape[:2]
    by_cos_l, by_v_dot_l = (s.reshape(size, per, -1).transpose(0, 2, 1) for s in slopes)
    return np.cross(by_cos_l @ world, sample.normals) + np.cross(by_v_dot_l @ world, sample.views)


def lights_glossy(directions: np.ndarray, half_angles: np.ndarray, eperp_luminance: np.ndarray,
                  sample: GlossySample, points: int = 18) -> np.ndarray:
    """
    The lights' reflected luminance at every pair and roughness of
    ``sample``, ``(len(alphas)·P,)``: :func:`cone_rows` weighted by each
    light's E⊥ luminance ``eperp_luminance`` ``(N,)``.

    Examples
    --------
    Twice the E⊥ is twice the radiance:

    >>> sample = GlossySample.of(8)
    >>> d = np.array([[0.0, 1.0, 0.0], [0.6, 0.0, 0.8]])
    >>> one, two = (lights_glossy(d, np.radians([2.0, 10.0]), e, sample) for e in ([1.0, 3.0], [2.0, 6.0]))
    >>> one.shape, bool(np.allclose(two, 2 * one, rtol=1e-15))
    ((48,), True)
    """
    return np.asarray(eperp_luminance, np.float64) @ cone_rows(directions, half_angles, sample, points)


def _dome_points(rgb: np.ndarray, scale: np.ndarray, luminance_weights: np.ndarray,
                 cells: int, colour: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """
    The map as at most ``cells`` point sources in its own frame (+Y up):
    each block's luminance centroid ``(B, 3)`` and luminance energy ``(B,)``
    (``colour``: RGB energy ``(B, 3)``), blocks without luminance left out
    (the evaluator's :func:`usdlightcut.evaluation.directions.dome_points`
    at the identity).
    """
    height, width = rgb.shape[:2]
    energy, moment = block_sums(rgb, row_solid_angles(height, width), block_size(height, width, cells), batched=True)
    scale = np.asarray(scale, np.float64)
    weights = np.asarray(luminance_weights, np.float64)
    luminance = (energy * scale) @ weights
    keep = luminance > 0
    centroid = np.einsum("bck,c->bk", moment[keep] * scale[None, :, None], weights)
    length = np.linalg.norm(centroid, axis=1, keepdims=True)
    return centroid / np.where(length > 0, length, 1.0), (energy[keep] * scale if colour else luminance[keep])


def dome_glossy(rgb: np.ndarray, scale: np.ndarray, luminance_weights: np.ndarray, sample: GlossySample,
                cells: int = GLOSSY_DOME_CELLS, *, colour: bool = False) -> np.ndarray:
    """
    The dome's reflected luminance at every pair and roughness of
    ``sample``, ``(len(alphas)·P,)`` α-major: ``Σ_b E_b f(l_b, v) max(0,
    n·l_b)`` over at most ``cells`` blocks of the latlong map ``rgb``
    (radiance ``scale · rgb``, in the map's own frame, +Y up), each a point
    source at its luminance centroid with its luminance energy ``E_b``;
    with ``colour``, its RGB energy, ``(len(alphas)·P, 3)`` (the luminance is
    then that ``@ luminance_weights``, to rounding).

    Sources a chunk at a time (bounded temporaries), one BLAS thread (the
    same sums on every machine), each chunk's sum added in float64. At
    roughnesses of :data:`_SINGLE_ALPHA` or more the products are float32
    (the energies scaled to at most 1 first): GGX's ``(n·h)²(α² − 1) + 1``
    loses ``4ε/α²`` of itself near the lobe's peak, 6e-6 at α = 0.2 (and
    measured 6.1e-6 at most, 2.6e-6 of the largest entry, on a 1024×512
    map), within 1e-5 of float64 at half the cost; below, float64.
    Cost (one core, 1024×512 map, 256 normals × 3 views, α = 0.2 and 0.5,
    32 768 blocks): 0.44 s (float64: 0.87 s).

    Examples
    --------
    A constant white dome (radiance 1) reflects at most all of it (Fresnel
    1, no energy gained), nearly all at normal view on a smooth surface:

    >>> sample = GlossySample(np.array([[0.0, 1.0, 0.0]]), np.array([[0.0, 1.0, 0.0]]), (0.1, 0.5))
    >>> smooth, rough = dome_glossy(np.ones((64, 128, 3)), np.ones(3), np.array([0.2126, 0.7152, 0.0722]), sample)
    >>> 0.97 < float(smooth) < 1.0, float(rough) < float(smooth)
    (True, True)
    """
    directions, energy = _dome_points(rgb, scale, luminance_weights, cells, colour)
    dtype = np.float32 if min(sample.alphas) >= _SINGLE_ALPHA else np.float64
    peak = float(energy.max()) if energy.size else 1.0
    peak = peak if peak > 0 else 1.0
    directions, energy = directions.astype(dtype), (energy / peak).astype(dtype)
    normals, views = sample.normals.astype(dtype), sample.views.astype(dtype)
    cos_v = sample.cos_v[:, None].astype(dtype)
    result = np.zeros((len(sample.alphas), len(sample)) + energy.shape[1:])
    step = max(1, _CHUNK_ENTRIES // len(sample))
    with threadpool_limits(limits=1, user_api="blas"):
        for start in range(0, len(directions), step):
            d = directions[start : start + step]
            for a, value in enumerate(ggx_from_cosines(cos_v, normals @ d.T, views @ d.T, sample.alphas)):
                result[a] += value @ energy[start : start + step]
    return result.reshape((-1,) + energy.shape[1:]) * peak

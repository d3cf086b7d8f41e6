"""
The certified truths: the bound each reports holds against the texel sum computed by brute force (every
texel at its centre direction, the definition the bound refers to), refining stops once it is met, and the
truth of a smooth dome is its closed form.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import reference_solid_angles, sun_sky_map
from usdlightcut.evaluation import DomeReference
from usdlightcut.evaluation.cells import GRID_CELLS, grid_cells
from usdlightcut.evaluation.shadow import ground_points

UNIT = dict(scale=np.ones(3), rotation=np.eye(3))
WEIGHTS = np.array([0.2126, 0.7152, 0.0722])


def texel_directions(height, width):
    v = (np.arange(height) + 0.5) / height
    u = (np.arange(width) + 0.5) / width
    th, ph = np.pi * v[:, None], 2 * np.pi * u[None, :]
    return np.stack(np.broadcast_arrays(np.sin(ph) * np.sin(th), np.cos(th), -np.cos(ph) * np.sin(th)), -1)


def brute_texel_sums(rgb):
    """Every texel as a point: directions (T, 3) and RGB energies L Δω (T, 3)."""
    height, width = rgb.shape[:2]
    energy = rgb.astype(np.float64) * reference_solid_angles(height, width)[:, None, None]
    return texel_directions(height, width).reshape(-1, 3), energy.reshape(-1, 3)


def brute_irradiance(rgb, normals):
    directions, energy = brute_texel_sums(rgb)
    return np.maximum(normals @ directions.T, 0.0) @ energy


def brute_shadow(rgb, up, rotation=np.eye(3)):
    """The ground points' irradiance with the unit sphere's exact shadow, texel by texel, in the world frame."""
    directions, energy = brute_texel_sums(rgb)
    directions = directions @ rotation.T
    points, centre = ground_points(up)
    result = np.zeros((len(points), 3))
    for index, point in enumerate(points):
        to_centre = centre - point
        along = directions @ to_centre
        blocked = (along > 0) & (to_centre @ to_centre - along**2 < 1.0)
        result[index] = (np.maximum(directions @ up, 0.0) * ~blocked) @ energy
    return result


def relative_rms(truth, reference):
    y, r = truth @ WEIGHTS, reference @ WEIGHTS
    return float(np.sqrt(np.mean((y - r) ** 2)) / np.sqrt(np.mean(r**2)))


def maps():
    rng = np.random.default_rng(7)
    yield "sun and sky", sun_sky_map(64, 128, radius_deg=2.0)[0]
    noisy = rng.gamma(0.4, size=(64, 128, 3)).astype(np.float32)
    noisy[10, 40] = 4000.0  # a hot texel
    yield "gamma noise and a hot texel", noisy
    yield "one bright band", np.where(np.arange(64)[:, None, None] // 8 == 2, 50.0, 0.1) * np.ones((64, 128, 3),
                                                                                                     np.float32)


@pytest.mark.parametrize("name, rgb", list(maps()), ids=[name for name, _ in maps()])
@pytest.mark.parametrize("accuracy", [1e-2, 1e-3])
def test_the_diffuse_bound_holds_and_is_met(name, rgb, accuracy):
    reference = DomeReference(rgb, effects=("diffuse",), accuracy=accuracy, **UNIT)
    truth = reference.truths["diffuse"][0]
    bound = truth.aggregation["bound"]
    error = relative_rms(truth.irradiance, brute_irradiance(rgb, truth.normals))
    assert bound <= accuracy
    # Float32 products in the dense sums add ~1e-7 on top of what the bound covers.
    assert error <= bound + 1e-6, (error, bound)


@pytest.mark.parametrize("name, rgb", list(maps()), ids=[name for name, _ in maps()])
@pytest.mark.parametrize("accuracy", [1e-2, 2e-3])
def test_the_shadow_bound_holds_and_is_met(name, rgb, accuracy):
    up = np.array([0.0, 1.0, 0.0])
    reference = DomeReference(rgb, effects=("shadow",), accuracy=accuracy, **UNIT)
    truth = reference.truths["shadow"][0]
    bound = truth.aggregation["bound"]
    error = relative_rms(truth.irradiance, brute_shadow(rgb, up))
    assert bound <= accuracy and error <= bound + 1e-9, (error, bound)


@pytest.mark.parametrize("name, rgb", list(maps()), ids=[name for name, _ in maps()])
def test_every_cell_the_silhouette_crosses_holds_its_texels_within_its_share(name, rgb):
    # Pair by pair, not only in the RMS: each (ground point, cell) term is within its share of the sum of the
    # same term over the cell's texels, by brute force, on the grid and on its quarters.
    from usdlightcut.evaluation.cells import quarters
    from usdlightcut.evaluation.shadow import _Silhouettes

    up = np.array([0.0, 1.0, 0.0])
    points, centre = ground_points(up)
    silhouettes = _Silhouettes(points, up, centre, np.eye(3), WEIGHTS)
    directions, energy = brute_texel_sums(rgb)
    directions, energy = directions.reshape(*rgb.shape[:2], 3), energy.reshape(*rgb.shape[:2], 3)
    cells = grid_cells(rgb, np.ones(3), WEIGHTS, 16)
    crossed = 0
    for level in (cells, quarters(rgb, np.ones(3), WEIGHTS, cells)[0]):
        for c, (r0, r1, c0, c1) in enumerate(level.bounds):
            point, cell = np.arange(len(points)), np.full(len(points), c)
            terms = silhouettes.contributions(level, point, cell) @ WEIGHTS
            shares = silhouettes.shares(level, point, cell)
            d, e = directions[r0:r1, c0:c1].reshape(-1, 3), energy[r0:r1, c0:c1].reshape(-1, 3) @ WEIGHTS
            to_centre = centre - points  # (P, 3)
            along = to_centre @ d.T  # (P, T)
            visible = ~((along > 0) & ((to_centre**2).sum(axis=1)[:, None] - along**2 < 1.0))
            exact = (np.maximum(d @ up, 0.0) * e * visible).sum(axis=1)
            assert np.all(np.abs(terms - exact) <= shares + 1e-7 * e.sum()), (c, terms, exact, shares)
            crossed += int(np.sum(visible.any(axis=1) & ~visible.all(axis=1)))
    assert crossed > 100  # the test reaches the silhouettes


@pytest.mark.parametrize("name, rgb", list(maps()), ids=[name for name, _ in maps()])
def test_every_cell_a_horizon_crosses_holds_its_texels_within_its_share(name, rgb):
    # Pair by pair: each (normal, cell) term is within its share of the cell's texels' sum, by brute force.
    from usdlightcut.evaluation.cells import quarters
    from usdlightcut.evaluation.diffuse import _Horizons
    from usdlightcut.evaluation.directions import sphere_normals

    normals = sphere_normals(300)
    horizons = _Horizons(normals, WEIGHTS)
    directions, energy = brute_texel_sums(rgb)
    directions, energy = directions.reshape(*rgb.shape[:2], 3), energy.reshape(*rgb.shape[:2], 3)
    cells = grid_cells(rgb, np.ones(3), WEIGHTS, 16)
    crossed = 0
    for level in (cells, quarters(rgb, np.ones(3), WEIGHTS, cells)[0]):
        for c, (r0, r1, c0, c1) in enumerate(level.bounds):
            point, cell = np.arange(len(normals)), np.full(len(normals), c)
            terms = horizons.contributions(level, point, cell) @ WEIGHTS
            shares = horizons.shares(level, point, cell)
            d, e = directions[r0:r1, c0:c1].reshape(-1, 3), energy[r0:r1, c0:c1].reshape(-1, 3) @ WEIGHTS
            cosine = normals @ d.T
            exact = np.maximum(cosine, 0.0) @ e
            assert np.all(np.abs(terms - exact) <= shares + 1e-7 * e.sum()), (c, terms, exact, shares)
            # Never looser than the thinner side's energy, E·sin(δ − |e|), the bound before the chord's.
            elevation = np.arcsin(np.clip(normals @ level.centre[c], -1.0, 1.0))
            thinner = np.sin(np.clip(level.radius[c] - np.abs(elevation), 0.0, 0.5 * math.pi))
            assert np.all(shares <= level.luminance[c] * thinner * (1 + 1e-12) + 1e-300)
            crossed += int(np.sum((cosine > 0).any(axis=1) & (cosine < 0).any(axis=1)))
        # The dense sum with its corrections is the sum of the same terms.
        dense = horizons.all_contributions(level)
        every_point, every_cell = np.divmod(np.arange(len(normals) * len(level)), len(level))
        terms = horizons.contributions(level, every_point, every_cell)
        summed = np.stack([np.bincount(every_point, terms[:, k], len(normals)) for k in range(3)], axis=1)
        assert np.allclose(dense, summed, rtol=1e-6)
    assert crossed > 100


def test_a_rotated_dome_is_certified_in_the_world_frame():
    rgb = sun_sky_map(64, 128)[0]
    angle = 0.7
    rotation = np.array([[math.cos(angle), 0, math.sin(angle)], [0, 1, 0], [-math.sin(angle), 0, math.cos(angle)]])
    rotation = rotation @ np.array([[1, 0, 0], [0, math.cos(0.3), -math.sin(0.3)], [0, math.sin(0.3), math.cos(0.3)]])
    reference = DomeReference(rgb, scale=np.ones(3), rotation=rotation, effects=("diffuse", "shadow"), accuracy=5e-3)
    diffuse, shadow = reference.truths["diffuse"][0], reference.truths["shadow"][0]
    # The world's normals see the dome turned: n·(R d) = (Rᵀ n)·d.
    assert relative_rms(diffuse.irradiance, brute_irradiance(rgb, diffuse.normals @ rotation)) <= \
        diffuse.aggregation["bound"] + 1e-6
    world_up = np.array([0.0, 1.0, 0.0])
    assert relative_rms(shadow.irradiance, brute_shadow(rgb, world_up, rotation)) <= \
        shadow.aggregation["bound"] + 1e-9


def test_a_constant_dome_is_pi_L_within_its_bound():
    # Irradiance πL on every normal; the texel sum differs from it by the texels' own quadrature (~1e-5 here).
    reference = DomeReference(np.full((128, 256, 3), 2.0, np.float32), effects=("diffuse",), accuracy=1e-4, **UNIT)
    truth = reference.truths["diffuse"][0]
    error = float(np.max(np.abs(truth.irradiance / (2.0 * math.pi) - 1.0)))
    assert truth.aggregation["bound"] <= 1e-4 and error <= truth.aggregation["bound"] + 5e-5


def test_refining_stops_at_the_coarsest_cells_that_meet_the_bound():
    # A smooth dome meets a loose bound on the grid itself; a tighter one needs more cells, and each halving
    # of the bound costs fewer than four times the cells (the diffuse error is second order in the cell size).
    rgb = sun_sky_map(128, 256, radius_deg=4.0)[0]
    counts = []
    for accuracy in (2e-2, 2e-3, 5e-4):
        aggregation = DomeReference(rgb, effects=("diffuse",), accuracy=accuracy, **UNIT).aggregation["diffuse"]
        assert aggregation["bound"] <= accuracy and aggregation["certified"]
        counts.append(aggregation["cells"])
    assert counts[0] <= GRID_CELLS < counts[1] < counts[2]
    assert counts[2] < 4 * 4 * counts[1]


def test_the_report_tightens_the_truth_to_a_tenth_of_the_error_it_reports():
    from usdlightcut.core.cut import cut_environment
    from usdlightcut.evaluation import lights_irradiance

    rgb = sun_sky_map(64, 128)[0]
    lights = cut_environment(rgb, 64, **UNIT).lights  # a rig good to a fraction of a percent
    report = DomeReference(rgb, effects=("diffuse",), accuracy=1e-2, **UNIT).evaluate(lights)
    loose = DomeReference(rgb, effects=("diffuse",), accuracy=1e-2, tighten=None, **UNIT)
    untightened = loose.evaluate(lights)
    assert report["aggregation"]["diffuse"]["bound"] <= max(0.1 * report["diffuse"]["relRMS"], 1e-5)
    assert untightened["aggregation"]["diffuse"]["bound"] > 0.1 * untightened["diffuse"]["relRMS"]
    # Both are the rig's error within their truth's bound of the brute-force one.
    normals = loose.truths["diffuse"][0].normals
    exact = relative_rms(lights_irradiance(lights, normals), brute_irradiance(rgb, normals))
    for measured in (report, untightened):
        bound = measured["aggregation"]["diffuse"]["bound"]
        assert abs(measured["diffuse"]["relRMS"] - exact) <= bound * (1 + exact) + 1e-6


def test_cells_cover_the_map_exactly_once():
    rgb = np.random.default_rng(3).random((48, 100, 3)).astype(np.float32)  # not a power of two
    cells = grid_cells(rgb, np.ones(3), WEIGHTS, 8)
    covered = np.zeros((48, 100), int)
    for r0, r1, c0, c1 in cells.bounds:
        covered[r0:r1, c0:c1] += 1
    assert np.all(covered == 1)
    total = (rgb.astype(np.float64) * reference_solid_angles(48, 100)[:, None, None]).sum(axis=(0, 1))
    assert np.allclose(cells.energy.sum(axis=0), total, rtol=1e-6)


@pytest.mark.parametrize("shape", [(64, 128), (48, 100)])
def test_quarters_read_from_the_block_sums_are_the_texels_quarters(shape):
    from usdlightcut.evaluation.blocks import BlockSums
    from usdlightcut.evaluation.cells import quarters

    rgb = np.random.default_rng(11).gamma(0.5, size=(*shape, 3)).astype(np.float32)
    sums = BlockSums(rgb)
    sums(2)  # the finest: quarters of cells of side 4 and more come from it
    scale = np.array([1.0, 2.0, 0.5])
    cells = grid_cells(rgb, scale, WEIGHTS, 8, sums)
    for _ in range(2):
        read, read_parent = quarters(rgb, scale, WEIGHTS, cells, sums)
        summed, summed_parent = quarters(rgb, scale, WEIGHTS, cells)
        a, b = np.lexsort(read.bounds.T[::-1]), np.lexsort(summed.bounds.T[::-1])
        assert np.array_equal(read.bounds[a], summed.bounds[b]) and np.array_equal(read_parent[a], summed_parent[b])
        assert np.array_equal(read.side[a], summed.side[b])
        assert np.allclose(read.energy[a], summed.energy[b], rtol=1e-6)
        assert np.allclose(read.moment[a], summed.moment[b], rtol=1e-6, atol=1e-9 * read.energy.max())
        cells = read

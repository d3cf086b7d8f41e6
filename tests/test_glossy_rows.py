"""
The fit's glossy rows (usdlightcut.core.glossy_rows) hold: the GGX of dot
products is the BRDF and its slopes are its derivatives; a white dome
reflects what an independent quadrature of the BRDF over the hemisphere
says, never more than it receives; the dome's and the lights' rows are the
evaluator's sums on the same pairs; and the rows' derivatives as a light
moves are those of the rows themselves.
"""

import math

import numpy as np
import pytest

from usdlightcut.core.geometry import tangent_frame, unit
from usdlightcut.core.ggx_Walter2007 import ggx_from_cosines, ggx_reflectance
from usdlightcut.core.glossy_rows import (GLOSSY_BAR_ALPHA, GlossySample, cone_rows, dome_glossy,
                                          lights_glossy)
from usdlightcut.core.irradiance import fit_normals
from usdlightcut.core.rig import DistantLight, Region
from usdlightcut.evaluation import glossy as evaluator

Y = np.array([0.2126, 0.7152, 0.0722])


def random_units(rng, count):
    return unit(rng.normal(size=(count, 3)))


def test_the_dot_product_form_is_the_brdf():
    rng = np.random.default_rng(4)
    n, v, l = (random_units(rng, 4000) for _ in range(3))
    l[:20] = -v[:20]  # no half vector
    l[20:40] = v[20:40]
    for alpha in (0.05, 0.2, 0.5, 1.0):
        expected = ggx_reflectance(n, v, l, alpha)
        got = ggx_from_cosines(np.sum(n * v, 1), np.sum(n * l, 1), np.sum(v * l, 1), alpha)
        assert np.count_nonzero(expected) > 800
        np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12 * expected.max())
    # Several roughnesses at once: each the very numbers of its own call.
    cosines = np.sum(n * v, 1), np.sum(n * l, 1), np.sum(v * l, 1)
    for together, alone in zip(ggx_from_cosines(*cosines, (0.2, 0.5), slope=True),
                               (ggx_from_cosines(*cosines, a, slope=True) for a in (0.2, 0.5))):
        assert all(np.array_equal(x, y) for x, y in zip(together, alone))


@pytest.mark.parametrize("alpha", [0.1, 0.2, 0.5, 1.0])
def test_the_slopes_are_the_partial_derivatives(alpha):
    rng = np.random.default_rng(int(alpha * 10))
    n, v, l = (random_units(rng, 3000) for _ in range(3))
    cos_v, cos_l, v_dot_l = np.sum(n * v, 1), np.sum(n * l, 1), np.sum(v * l, 1)
    # Away from the kink at n·l = 0 and from v + l = 0, where the central difference straddles.
    keep = (cos_v > 0.05) & (cos_l > 0.05) & (v_dot_l > -0.9)
    cos_v, cos_l, v_dot_l = cos_v[keep], cos_l[keep], v_dot_l[keep]
    _, by_cos_l, by_v_dot_l = ggx_from_cosines(cos_v, cos_l, v_dot_l, alpha, slope=True)
    step = 1e-6
    central_l = (ggx_from_cosines(cos_v, cos_l + step, v_dot_l, alpha)
                 - ggx_from_cosines(cos_v, cos_l - step, v_dot_l, alpha)) / (2 * step)
    central_v = (ggx_from_cosines(cos_v, cos_l, v_dot_l + step, alpha)
                 - ggx_from_cosines(cos_v, cos_l, v_dot_l - step, alpha)) / (2 * step)
    # A central difference's error here: h²f'''/6 ≲ 1e-9 of f, rounding ε·f/h ≈ 1e-10 of f.
    np.testing.assert_allclose(by_cos_l, central_l, rtol=1e-6, atol=1e-7 * np.abs(central_l).max())
    np.testing.assert_allclose(by_v_dot_l, central_v, rtol=1e-6, atol=1e-7 * np.abs(central_v).max())


def smith(cos, alpha):
    """Λ of GGX (Heitz 2014, eq. 72), written out here."""
    return 0.5 * (np.sqrt(1.0 + alpha * alpha * (1.0 - cos * cos) / (cos * cos)) - 1.0)


def albedo(theta_v, alpha, nodes=400, azimuths=800):
    """
    ``∫ f(l, v) n·l dω_l`` of GGX (Fresnel 1) at a view ``theta_v`` from the
    normal, by a quadrature over the half vector h independent of the
    package: h distributed as ``D(h) n·h dω_h`` (a probability: GGX's
    normalisation) by the inverse of its CDF, ``cos²θ_h = (1 − ξ)/(1 + (α² −
    1) ξ)``, Gauss–Legendre in ξ, the midpoint rule in azimuth; with
    ``l = 2(v·h)h − v`` and ``dω_l = 4 (v·h) dω_h`` the integrand is
    ``G₂ (v·h) / (n·v · n·h)``.
    """
    x, w = np.polynomial.legendre.leggauss(nodes)
    xi, weights = 0.5 * (x + 1.0), 0.5 * w
    phi = 2 * np.pi * (np.arange(azimuths) + 0.5) / azimuths
    cos2 = (1.0 - xi) / (1.0 + (alpha * alpha - 1.0) * xi)
    cos_h, sin_h = np.sqrt(cos2)[:, None], np.sqrt(1.0 - cos2)[:, None]
    h = np.stack([sin_h * np.cos(phi), sin_h * np.sin(phi), np.broadcast_to(cos_h, (nodes, azimuths))], -1)
    v = np.array([math.sin(theta_v), 0.0, math.cos(theta_v)])
    v_dot_h = h @ v
    cos_l = (2 * v_dot_h[..., None] * h - v)[..., 2]
    seen = (v_dot_h > 0) & (cos_l > 0)
    masking = 1.0 / (1.0 + smith(v[2], alpha) + smith(np.where(seen, cos_l, 1.0), alpha))
    return float(weights @ np.where(seen, masking * v_dot_h / (v[2] * h[..., 2]), 0.0).mean(axis=1))


def test_a_white_dome_reflects_at_most_what_it_receives():
    # The quadrature has converged (doubling its nodes moves it by < 4e-6) ...
    assert abs(albedo(math.radians(45), 0.1) - albedo(math.radians(45), 0.1, 800, 1600)) < 1e-5
    # ... no roughness and no view reflects more than the white dome's 1 (Fresnel 1, single scattering
    # loses what the microfacets shadow), less the rougher (at normal view) ...
    albedos = {alpha: [albedo(math.radians(t), alpha) for t in (0.0, 45.0, 75.0)] for alpha in (0.02, 0.2, 0.5, 1.0)}
    assert all(0 < a < 1 for values in albedos.values() for a in values)
    assert albedos[0.02][0] > albedos[0.2][0] > albedos[0.5][0] > albedos[1.0][0]
    # ... and a near-mirror at normal view reflects all but what its few shadowed facets lose.
    assert 1 - 1e-3 < albedos[0.02][0] < 1


def test_the_dome_of_blocks_is_the_quadrature_of_a_white_dome():
    sample = GlossySample.of(6)
    rows = dome_glossy(np.ones((128, 256, 3)), np.ones(3), Y, sample).reshape(len(sample.alphas), -1)
    expected = np.array([[albedo(theta, alpha) for theta in np.arccos(np.clip(sample.cos_v, -1, 1))]
                         for alpha in sample.alphas])
    # The blocks' own error, each texel one point at its centroid: measured 2.8e-4 (α = 0.2) and 6e-5
    # (α = 0.5) of the largest, at 128×256, 256×512 and 512×1024 (the same 32 768 blocks).
    tolerance = {0.2: 4e-4, 0.5: 1e-4}
    for alpha, got, want in zip(sample.alphas, rows, expected):
        assert np.abs(got - want).max() <= tolerance[alpha] * want.max(), alpha


def small_map(seed):
    rng = np.random.default_rng(seed)
    rgb = rng.gamma(0.7, 1.0, (32, 64, 3)) * np.array([0.7, 1.0, 1.3])
    rgb[5, 40] = [300.0, 250.0, 200.0]
    return rgb


@pytest.mark.parametrize("alphas, rtol", [((0.2, 0.5), 1e-5), ((0.1, 0.5), 1e-12)])
def test_the_dome_rows_are_the_evaluators(alphas, rtol):
    """float32 products at α ≥ 0.2 (within 6e-6 of float64 there: GGX's cancellation at its peak), else float64."""
    rgb, scale = small_map(2), np.array([1.5, 1.0, 0.5])
    sample = GlossySample.of(32, alphas)
    got = dome_glossy(rgb, scale, Y, sample, cells=512)
    expected = np.concatenate([
        evaluator.environment_glossy(rgb, sample.normals, sample.views, alpha, scale=scale, rotation=np.eye(3),
                                     luminance_weights=Y, cells=512) @ Y for alpha in alphas])
    np.testing.assert_allclose(got, expected, rtol=rtol, atol=rtol * expected.max())


@pytest.mark.parametrize("alphas, rtol", [((0.2, 0.5), 1e-5), ((0.1, 0.5), 1e-12)])
def test_the_dome_rows_in_colour_are_the_evaluators(alphas, rtol):
    # The weights' convex fit needs each channel's: the blocks at their luminance centroid carry their RGB energy.
    rgb, scale = small_map(3), np.array([1.5, 1.0, 0.5])
    sample = GlossySample.of(32, alphas)
    got = dome_glossy(rgb, scale, Y, sample, cells=512, colour=True)
    expected = np.concatenate([
        evaluator.environment_glossy(rgb, sample.normals, sample.views, alpha, scale=scale, rotation=np.eye(3),
                                     luminance_weights=Y, cells=512) for alpha in alphas])
    assert got.shape == expected.shape == (len(alphas) * len(sample), 3)
    np.testing.assert_allclose(got, expected, rtol=rtol, atol=rtol * expected.max())
    np.testing.assert_allclose(got @ Y, dome_glossy(rgb, scale, Y, sample, cells=512), rtol=rtol,
                               atol=rtol * expected.max())


def test_the_sample_is_the_fits_own():
    sample = GlossySample.of(64)
    assert sample.alphas == GLOSSY_BAR_ALPHA and len(sample) == 192
    normals = fit_normals(64)
    assert np.array_equal(sample.normals, np.tile(normals, (3, 1)))
    expected = np.repeat(np.cos(np.radians([[0.0], [45.0], [75.0]])), 64, axis=1)
    np.testing.assert_allclose(sample.cos_v.reshape(3, -1), expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(sample.views, axis=1), 1.0, rtol=0, atol=1e-15)
    # Tilted towards the first axis of each normal's tangent frame.
    tilt = sample.views[64:128] - math.cos(math.radians(45)) * normals
    np.testing.assert_allclose(tilt, math.sin(math.radians(45)) * tangent_frame(normals)[..., 0], atol=1e-15)
    # Never the evaluator's normals.
    evaluators, _ = evaluator.glossy_configurations(64)
    assert np.max(np.abs(normals @ evaluators[:64].T)) < 1 - 1e-6


def test_a_cone_of_no_angle_is_its_axis():
    rng = np.random.default_rng(7)
    sample = GlossySample.of(16)
    directions = random_units(rng, 5)
    rows = cone_rows(directions, np.zeros(5), sample)
    for a, alpha in enumerate(sample.alphas):
        point = ggx_from_cosines(sample.cos_v[None, :], directions @ sample.normals.T, directions @ sample.views.T,
                                 alpha)
        np.testing.assert_allclose(rows[:, a * len(sample):(a + 1) * len(sample)], point, rtol=1e-14, atol=1e-15)


def test_the_lights_rows_are_the_evaluators():
    rng = np.random.default_rng(8)
    sample = GlossySample.of(32)
    angles = np.array([0.0, 0.53, 5.0, 20.0, 60.0, 120.0])  # inputs:angle, degrees
    lights = [DistantLight(d, rng.uniform(0.2, 3.0, 3), float(angle), Region(0, 1, 0, 1), 1 / 6)
              for d, angle in zip(random_units(rng, 6), angles)]
    got = lights_glossy(np.array([light.direction for light in lights]), np.radians(angles) / 2,
                        np.array([light.illuminance @ Y for light in lights]), sample, points=18)
    expected = np.concatenate([evaluator.lights_glossy(lights, sample.normals, sample.views, alpha, samples=18) @ Y
                               for alpha in sample.alphas])
    assert np.count_nonzero(expected) > 0.5 * len(expected)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-14 * expected.max())


@pytest.mark.parametrize("half_angle", [0.0, 5.0, 40.0])
def test_the_slopes_are_the_rows_derivatives(half_angle):
    """
    d1, d2 are the derivatives of each row as its axis moves to
    ``unit(d + ε t)`` with the cone's points in that direction's own frame.
    Central differences at ε = 1e-6 agree to ~2e-8 of each row's largest
    (their truncation and rounding); the bound is 1e-6. A rigid turn of the
    points alone (no twist of the tangent frame about d) was off by up to
    40 % at 40° (the frame twists by (h·d)/|h × d|), 2e-4 at 5°.
    """
    rng = np.random.default_rng(9)
    sample = GlossySample.of(32)
    directions = random_units(rng, 6)
    directions[0] = unit(np.array([0.85, 0.3, 0.2]))  # near the frame's switch of helper axis: a strong twist
    directions[1] = unit(np.array([0.1, 0.95, 0.1]))  # the other helper (+Y)
    half_angles = np.full(6, math.radians(half_angle))
    rows, d1, d2 = cone_rows(directions, half_angles, sample, slope=True)
    np.testing.assert_array_equal(rows, cone_rows(directions, half_angles, sample))
    frames = tangent_frame(unit(directions))
    step = 1e-6
    for column, slope in ((0, d1), (1, d2)):
        tangent = frames[..., column]
        central = (cone_rows(unit(directions + step * tangent), half_angles, sample)
                   - cone_rows(unit(directions - step * tangent), half_angles, sample)) / (2 * step)
        scale = np.abs(central).max(axis=1, keepdims=True)
        assert np.all(scale > 0)
        assert np.all(np.abs(slope - central) <= 1e-6 * scale), np.max(np.abs(slope - central) / scale)

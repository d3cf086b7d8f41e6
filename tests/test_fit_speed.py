"""
What the faster region statistics and irradiance fit must keep (#15): the
same numbers as a brute-force sum, memoised results equal to fresh ones,
targets shared across N, the fit's analytic answers, determinism and
stability. Behaviour only: the timings are benchmarks/bench_fit.py's.
"""

import math

import numpy as np
import pytest

from usdlightcut import cut_environment
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.cut import energy_table
from usdlightcut.core.fit import GROUP_LIGHTS, refit_environment
from usdlightcut.core.simplex_fit import project_to_simplex
from usdlightcut.core.irradiance import (
    DomeTargets, block_size, cap_irradiance, fit_normals, grouped_moment_irradiance, moment_irradiance,
)
from usdlightcut.core.lights import RegionStatistics, lights_from_regions
from usdlightcut.core.projection.latlong import block_sums, row_solid_angles, texel_directions
from usdlightcut.core.rig import Region
from usdlightcut.core.sampling import refinable_sampler

from conftest import emitted, reference_integral

UNIT = dict(scale=np.ones(3), luminance_weights=BT709_LUMINANCE)

#: The N a budget search tries first, as refinements of one cut.
LADDER = (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48)


def random_map(height=48, width=160, seed=0):
    """Radiance over six decades, so that a region's sums are not all alike."""
    rng = np.random.default_rng(seed)
    return (10.0 ** rng.uniform(-3, 3, size=(height, width, 3))).astype(np.float32)


def brute_force_statistics(rgb, region, scale, weights):
    """E⊥, luminance energy, energy-weighted mean direction and within-texel spread, texel by texel."""
    r0, r1, c0, c1 = region
    height, width = rgb.shape[:2]
    dw = row_solid_angles(height, width)[r0:r1, None]
    radiance = rgb[r0:r1, c0:c1].astype(np.float64) * scale
    energy_rgb = radiance * dw[..., None]
    y = energy_rgb @ weights
    d = texel_directions(height, width)[r0:r1, c0:c1]
    energy = y.sum()
    return (energy_rgb.sum(axis=(0, 1)), energy, (y[..., None] * d).sum(axis=(0, 1)) / energy,
            float((y * dw).sum() / (4.0 * math.pi * energy)))


def random_regions(height, width, count, seed=1):
    rng = np.random.default_rng(seed)
    regions = [Region(0, height, 0, width), Region(3, 4, 0, width), Region(0, height, 17, 18), Region(5, 9, 16, 48)]
    while len(regions) < count:
        r0, r1 = sorted(rng.choice(height + 1, 2, replace=False))
        c0, c1 = sorted(rng.choice(width + 1, 2, replace=False))
        regions.append(Region(int(r0), int(r1), int(c0), int(c1)))
    return regions


def rig_irradiance(lights, normals):
    directions = np.array([light.direction for light in lights])
    half_angle = np.radians([light.angle for light in lights]) / 2.0
    return cap_irradiance(normals @ directions.T, half_angle) @ np.array([light.illuminance for light in lights])


def same_lights(a, b):
    return len(a) == len(b) and all(
        np.array_equal(x.direction, y.direction) and np.array_equal(x.illuminance, y.illuminance)
        and x.angle == y.angle and x.energy_fraction == y.energy_fraction and x.region == y.region
        for x, y in zip(a, b))


class TestRegionStatistics:
    # 10 blocks of 16 columns (every region from its texels); 130, and 5 columns
    # past the last (regions a quarter of the map wide and more from the table).
    @pytest.mark.parametrize("width", [160, 2085])
    def test_equal_a_per_texel_sum_in_float64(self, width):
        rgb = random_map(24, width)
        scale = np.array([1.5, 0.7, 2.25])
        statistics = RegionStatistics(rgb, scale=scale, luminance_weights=BT709_LUMINANCE)
        for region in random_regions(*rgb.shape[:2], 40):
            illuminance, energy, mean, within = statistics(region)
            want = brute_force_statistics(rgb, region, scale, BT709_LUMINANCE)
            np.testing.assert_allclose(illuminance, want[0], rtol=1e-12)
            assert energy == pytest.approx(want[1], rel=1e-12)
            np.testing.assert_allclose(mean, want[2], rtol=0, atol=1e-12 * np.linalg.norm(want[2]) + 1e-15)
            assert within == pytest.approx(want[3], rel=1e-12)

    def test_a_black_region_has_none(self):
        rgb = random_map()
        rgb[10:20, 30:90] = 0.0
        statistics = RegionStatistics(rgb, scale=np.ones(3), luminance_weights=BT709_LUMINANCE)
        assert statistics(Region(10, 20, 30, 90)) is None

    def test_memoised_lights_equal_fresh_ones_along_a_ladder(self):
        rgb = random_map(64, 2048)  # its first cuts are wide enough for the table
        sat = energy_table(rgb)
        memo, cut, again = {}, refinable_sampler(sat, "debevec2005"), refinable_sampler(sat, "debevec2005")
        for n in LADDER:
            kept = lights_from_regions(rgb, cut.regions(n), **UNIT, memo=memo)
            fresh = lights_from_regions(rgb, again.regions(n), **UNIT)
            assert same_lights(kept, fresh), n

    def test_one_memo_keeps_maps_and_scales_apart(self):
        a, b = random_map(seed=2), random_map(seed=3)
        memo, region = {}, [Region(0, 48, 0, 160)]
        for rgb, scale in ((a, np.ones(3)), (b, np.ones(3)), (a, np.full(3, 2.0))):
            kept = lights_from_regions(rgb, region, scale=scale, luminance_weights=BT709_LUMINANCE, memo=memo)
            fresh = lights_from_regions(rgb, region, scale=scale, luminance_weights=BT709_LUMINANCE)
            assert same_lights(kept, fresh)
        assert len(memo) == 3

    def test_a_kept_statistic_is_not_changed_through_a_light(self):
        rgb, memo = random_map(), {}
        (light,) = lights_from_regions(rgb, [Region(0, 48, 0, 160)], scale=np.ones(3),
                                       luminance_weights=BT709_LUMINANCE, memo=memo)
        light.illuminance[:] = 0.0
        (again,) = lights_from_regions(rgb, [Region(0, 48, 0, 160)], scale=np.ones(3),
                                       luminance_weights=BT709_LUMINANCE, memo=memo)
        assert np.all(again.illuminance > 0)


class TestTargets:
    def test_grouped_sum_equals_the_plain_one(self):
        rgb = random_map(64, 128)
        height, width = rgb.shape[:2]
        _, moments = block_sums(rgb, row_solid_angles(height, width), 2)
        normals = fit_normals(300)
        want = moment_irradiance(normals, moments)
        for group in (2, 4, 8):
            got = grouped_moment_irradiance(normals, moments, height // 2, width // 2, group)
            np.testing.assert_allclose(got, want, rtol=1e-11)

    def test_each_target_is_made_once_per_dome_and_size(self):
        rgb = random_map(256, 512)
        memo = {}
        dome = DomeTargets.shared(memo, rgb, np.ones(3), BT709_LUMINANCE)
        assert DomeTargets.shared(memo, rgb, np.ones(3), BT709_LUMINANCE) is dome
        assert DomeTargets.shared(memo, rgb, np.full(3, 2.0), BT709_LUMINANCE) is not dome
        small = dome.target(1024, 8192)
        assert dome.target(1024, 8192) is small
        # N = 128 and 256 ask for 32 768 and 65 536 blocks: on 512×256 texels both are 4×4 blocks.
        assert block_size(256, 512, 32768) == block_size(256, 512, 65536)
        assert dome.target(2048, 32768) is dome.target(2048, 65536)
        assert len(dome.blocks) == 2

    def test_refit_environment_shares_its_targets_across_n(self):
        rgb = random_map(128, 256)
        sat, targets = energy_table(rgb), {}
        cut = refinable_sampler(sat, "debevec2005")
        for n in LADDER:
            lights = lights_from_regions(rgb, cut.regions(n), scale=np.ones(3), luminance_weights=BT709_LUMINANCE)
            refit_environment(rgb, lights, scale=np.ones(3), luminance_weights=BT709_LUMINANCE, targets=targets)
        (dome,) = targets.values()
        assert len(dome.targets) == 1


class TestFit:
    # Moved together; moved by blocks. The bounds: what 64 and 128 lights can do
    # (relRMS 0.19 % and 0.11 %, at most 0.6 % and 0.3 %), against 0.8 % and 0.4 % for the plain cut.
    @pytest.mark.parametrize("n, rms, worst", [(GROUP_LIGHTS, 2.5e-3, 8e-3), (2 * GROUP_LIGHTS, 1.5e-3, 4e-3)])
    def test_a_constant_dome_gives_pi_l_on_every_normal(self, n, rms, worst):
        radiance = 2.0
        result = cut_environment(np.full((128, 256, 3), radiance, np.float32), n)
        # Normals of their own, not the fit's: the fit's normals turned by a quarter turn about two axes.
        normals = fit_normals(2000) @ np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        error = rig_irradiance(result.lights, normals) / (math.pi * radiance) - 1.0
        assert np.sqrt(np.mean(error**2)) < rms and np.abs(error).max() < worst
        np.testing.assert_allclose(np.sum([light.illuminance for light in result.lights], axis=0),
                                   4.0 * math.pi * radiance, rtol=1e-9)

    def test_the_same_input_gives_the_same_bytes(self):
        rgb = random_map(128, 256, seed=5)
        first = cut_environment(rgb, 2 * GROUP_LIGHTS).lights
        second = cut_environment(rgb.copy(), 2 * GROUP_LIGHTS).lights
        assert same_lights(first, second)

    @pytest.mark.parametrize("kind", ["hot pixel", "black", "one row"])
    def test_degenerate_maps_give_finite_lights(self, kind):
        rgb = np.zeros((128, 256, 3), np.float32)
        if kind == "hot pixel":
            rgb[40, 100] = (5e4, 4e4, 3e4)
        elif kind == "one row":
            rgb[77] = 3.0
        for n in (1, 16, 2 * GROUP_LIGHTS):
            result = cut_environment(rgb, n)
            assert all(np.all(np.isfinite(light.illuminance)) and np.all(np.isfinite(light.direction))
                       for light in result.lights)
            assert (len(result.lights) == 0) == (kind == "black")
            if result.lights:
                # Hard rule (N > 16): Σ E⊥ is the dome's energy; soft: what the cones emit (E⊥·2/(1 + cos θ)).
                carried = np.sum([light.illuminance for light in result.lights], axis=0) if n > 16 \
                    else emitted(result.lights)
                np.testing.assert_allclose(carried, reference_integral(rgb), rtol=1e-9)

    def test_the_cap_slope_is_the_derivative_of_its_value(self):
        rng = np.random.default_rng(6)
        half_angle = rng.uniform(0.002, 0.6, 400)
        cosine = rng.uniform(-1.0, 1.0, 400) * np.sin(half_angle)  # across the horizon: the closed form
        _, slope = cap_irradiance(cosine, half_angle, slope=True)
        step = 1e-6 * np.sin(half_angle)
        above, below = cap_irradiance(cosine + step, half_angle), cap_irradiance(cosine - step, half_angle)
        difference = (above - below) / (2 * step)
        np.testing.assert_allclose(slope, difference, atol=1e-6)

    def test_simplex_projection_of_each_column(self):
        rng = np.random.default_rng(4)
        values, totals = rng.normal(size=(50, 3)), np.array([2.0, 0.0, 0.5])
        projected = project_to_simplex(values, totals)
        assert np.all(projected >= 0) and np.allclose(projected.sum(axis=0), totals)
        for channel in (0, 2):  # the nearest point: no other point of the simplex is closer
            other = project_to_simplex(rng.normal(size=(50, 1)), totals[channel:channel + 1])[:, 0]
            nearest = np.linalg.norm(values[:, channel] - projected[:, channel])
            assert nearest <= np.linalg.norm(values[:, channel] - other)

"""The latlong mapping and its solid angles, against the conventions document."""

import math

import numpy as np
import pytest

from usdlightcut.core.projection import (
    block_sums,
    row_block_sums,
    direction_to_uv,
    row_solid_angles,
    texel_directions,
    uv_to_direction,
)

from conftest import reference_direction, reference_solid_angles


class TestUvToDirection:
    @pytest.mark.parametrize(
        "u, v, expected",
        [
            (0.5, 0.5, (0, 0, 1)),  # image centre → +Z
            (0.25, 0.5, (1, 0, 0)),  # u = 0.25 → +X
            (0.75, 0.5, (-1, 0, 0)),  # u = 0.75 → −X
            (0.0, 0.5, (0, 0, -1)),  # left seam → −Z
            (1.0, 0.5, (0, 0, -1)),  # right seam → −Z
            (0.3, 0.0, (0, 1, 0)),  # top row → +Y
            (0.3, 1.0, (0, -1, 0)),  # bottom row → −Y
        ],
    )
    def test_landmarks(self, u, v, expected):
        np.testing.assert_allclose(uv_to_direction(u, v), expected, atol=1e-12)

    def test_unit_length_and_broadcast(self):
        d = uv_to_direction(np.linspace(0, 1, 7)[:, None], np.linspace(0, 1, 5)[None, :])
        assert d.shape == (7, 5, 3)
        np.testing.assert_allclose(np.linalg.norm(d, axis=-1), 1.0, atol=1e-12)

    def test_texel_directions_match_reference_formula(self):
        d = texel_directions(6, 10)
        for j in range(6):
            for i in range(10):
                np.testing.assert_allclose(d[j, i], reference_direction(i, j, 6, 10), atol=1e-14)


class TestDirectionToUv:
    def test_round_trip_uv(self):
        rng = np.random.default_rng(1)
        u, v = rng.uniform(0, 1, 1000), rng.uniform(1e-6, 1 - 1e-6, 1000)
        u2, v2 = direction_to_uv(uv_to_direction(u, v))
        np.testing.assert_allclose(v2, v, atol=1e-12)
        # u wraps: compare on the circle.
        np.testing.assert_allclose(np.cos(2 * np.pi * (u2 - u)), 1.0, atol=1e-12)

    def test_round_trip_directions_unnormalised(self):
        d = np.random.default_rng(2).normal(size=(500, 3)) * 3.0
        back = uv_to_direction(*direction_to_uv(d))
        np.testing.assert_allclose(back, d / np.linalg.norm(d, axis=1, keepdims=True), atol=1e-12)

    def test_range(self):
        d = np.random.default_rng(3).normal(size=(2000, 3))
        u, v = direction_to_uv(d)
        assert np.all((u >= 0) & (u < 1)) and np.all((v >= 0) & (v <= 1))

    def test_nd_input(self):
        d = np.random.default_rng(4).normal(size=(4, 5, 3))
        u, v = direction_to_uv(d)
        assert u.shape == v.shape == (4, 5)


class TestRowSolidAngles:
    @pytest.mark.parametrize("height, width", [(1, 1), (2, 4), (7, 13), (512, 1024), (4096, 8192)])
    def test_whole_sphere_is_4pi(self, height, width):
        assert row_solid_angles(height, width).sum() * width == pytest.approx(4 * math.pi, rel=1e-13)

    def test_matches_exact_cosine_difference(self):
        np.testing.assert_allclose(row_solid_angles(64, 128), reference_solid_angles(64, 128), rtol=1e-12)

    def test_matches_numerical_integral(self):
        # ∫ sinθ dθ over the row by Simpson's rule, times Δφ.
        height, width = 9, 20
        expected = []
        for j in range(height):
            theta = np.linspace(math.pi * j / height, math.pi * (j + 1) / height, 201)
            f = np.sin(theta)
            h = theta[1] - theta[0]
            expected.append(h / 3 * (f[0] + f[-1] + 4 * f[1:-1:2].sum() + 2 * f[2:-1:2].sum()) * 2 * math.pi / width)
        np.testing.assert_allclose(row_solid_angles(height, width), expected, rtol=1e-9)

    def test_polar_rows_keep_relative_precision(self):
        # The naive cos difference loses digits at the pole of a 16K map.
        h = 8192
        exact = (2 * math.pi / 16384) * 2 * math.sin(0.5 * math.pi / h) ** 2  # 1 − cos(π/H)
        assert row_solid_angles(h, 16384)[0] == pytest.approx(exact, rel=1e-12)

    def test_not_the_midpoint_approximation(self):
        # Δω differs from sinθ_c·Δθ·Δφ: the code must use the exact one.
        h, w = 4, 8
        midpoint = np.sin(math.pi * (np.arange(h) + 0.5) / h) * (math.pi / h) * (2 * math.pi / w)
        assert not np.allclose(row_solid_angles(h, w), midpoint, rtol=1e-3)


class TestBlockSums:
    @pytest.mark.parametrize("batched", [False, True])
    @pytest.mark.parametrize("height, width, block", [(32, 64, 8), (37, 70, 8), (16, 32, 1), (40, 96, 16)])
    def test_each_block_holds_its_texels_energy_and_moment(self, height, width, block, batched):
        # Σ e and Σ e·d texel by texel in float64 (d from the conventions' reference), block by block; rows and
        # columns that do not fill a last block make a smaller one.
        rng = np.random.default_rng(height + width)
        rgb = (rng.random((height, width, 3)) ** 6 * 40).astype(np.float32)
        solid_angle = reference_solid_angles(height, width)
        energy, moment = block_sums(rgb, solid_angle, block, batched=batched)
        texel = rgb.astype(np.float64) * solid_angle[:, None, None]
        rows, columns = -(-height // block), -(-width // block)
        directions = np.array([[reference_direction(c, r, height, width) for c in range(width)] for r in range(height)])
        want_energy = np.zeros((rows, columns, 3))
        want_moment = np.zeros((rows, columns, 3, 3))
        for r in range(height):
            for c in range(width):
                want_energy[r // block, c // block] += texel[r, c]
                want_moment[r // block, c // block] += texel[r, c][:, None] * directions[r, c][None, :]
        np.testing.assert_allclose(energy, want_energy.reshape(-1, 3), rtol=1e-6)  # float32 products along a row
        np.testing.assert_allclose(moment, want_moment.reshape(-1, 3, 3), rtol=1e-6, atol=1e-6 * texel.max() * block)

    def test_the_batched_rows_are_the_same_sums(self):
        # The truths' batched rows and the fit's row-by-row ones: the same numbers but for rounding.
        rgb = (np.random.default_rng(9).random((96, 192, 3)) ** 8 * 1000).astype(np.float32)
        solid_angle = reference_solid_angles(96, 192)
        for plain, batched in zip(block_sums(rgb, solid_angle, 16), block_sums(rgb, solid_angle, 16, batched=True)):
            np.testing.assert_allclose(batched, plain, rtol=0, atol=1e-14 * np.abs(plain).max())


class TestRowBlockSums:
    @pytest.mark.parametrize("block", [1, 2, 3, 4, 7, 8, 9, 16, 17, 32, 64, 128, 129, 130, 256])
    def test_bit_for_bit_the_reduceat_of_the_rows(self, block):
        # The fit's targets are these sums: the committed rigs were made with reduceat's rounding.
        rng = np.random.default_rng(block)
        for height in (block, 3 * block, 3 * block + block // 2 + 1, 515):
            values = rng.normal(size=(height, 7, 3)) * 10.0 ** rng.uniform(-6, 6, size=(height, 1, 1))
            values[:, :2] = -0.0  # black texels' moments: the sign of zero too
            values[: height // 2, 2] = 0.0
            want = np.add.reduceat(values, np.arange(0, height, block), axis=0)
            assert row_block_sums(values, block).tobytes() == want.tobytes(), height

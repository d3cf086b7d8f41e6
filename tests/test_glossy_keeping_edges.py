"""
Issue 19's glossy-keeping fit where its rule runs out: no glossy rows' strength meets the bar at N ≤ 16 (the plain
cut that does is the rig), and a warm dome cache never hands a plain-fit rig's choice of N to a kept one.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import make_dome_stage, sun_sky_map, write_rgb_exr
from usdlightcut import convert
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.cut import cut_environment, energy_table
from usdlightcut.core.fit_targets import CHECK_SAMPLE_NORMALS, dome_glossy_sample
from usdlightcut.core.glossy_keeping import glossy_errors
from usdlightcut.core.glossy_rows import GLOSSY_BAR_ALPHA
from usdlightcut.core.sampling import sample_regions


def test_where_no_kappa_meets_the_bar_the_plain_cut_that_does_is_the_rig():
    # A noisy 32×64 map with one bright row: at N = 2 the median cut's two lights are the better plain cut at both
    # α (relRMS 0.693 and 0.287, the variance cut's 1.30 and 0.40), and no κ meets that on either cut's regions.
    # The kept rig had been the variance regions' fit of the smaller diffuse residual: 0.99 and 0.30.
    rng = np.random.default_rng(1)
    rgb = (rng.uniform(0.1, 1, (32, 64, 3)) * (1 + 100 * (np.arange(32)[:, None, None] == 5))).astype(np.float32)
    memo, table = {}, energy_table(rgb)
    kept = cut_environment(rgb, 2, fit_targets=memo, keep_glossy=GLOSSY_BAR_ALPHA)
    sample, dome, _ = dome_glossy_sample(memo, rgb, np.ones(3), BT709_LUMINANCE, GLOSSY_BAR_ALPHA,
                                         CHECK_SAMPLE_NORMALS)
    peers = [cut_environment(rgb, 2, method="debevec2005", table=table, regions=sample_regions(table, 2, sampler))
             for sampler in ("debevec2005", "variance2009")]
    errors = [glossy_errors(peer.lights, sample, dome, BT709_LUMINANCE) for peer in peers]
    assert np.all(errors[0] < errors[1])  # the median cut is the bar at both α: it meets it
    mine = glossy_errors(kept.lights, sample, dome, BT709_LUMINANCE)
    assert np.all(mine <= errors[0] + 1e-12), (mine, errors[0])
    assert kept.energy_captured == pytest.approx(1.0, abs=1e-9)
    assert all(light.region in kept.regions for light in kept.lights)


def test_a_kept_run_does_not_read_back_the_plain_runs_choice(tmp_path, monkeypatch):
    # A bare dome: the plain fit meets 2 % at one N, the kept rig (soft cones at every N) at another, so a
    # choice read back across the two would write the other rig's N and report its errors as this one's.
    write_rgb_exr(tmp_path / "sky.exr", sun_sky_map(128, 256)[0])
    stage = make_dome_stage(tmp_path, "./sky.exr")
    monkeypatch.setenv("USDLIGHTCUT_CACHE", str(tmp_path / "cache"))
    plain = convert(stage, output=str(tmp_path / "plain.usda"), cache=False)
    kept = convert(stage, output=str(tmp_path / "kept.usda"), cache=False, keep_glossy=True)
    assert plain.n != kept.n  # else the test could not fail
    convert(stage, output=str(tmp_path / "plain_warm.usda"))
    warm = convert(stage, output=str(tmp_path / "kept_warm.usda"), keep_glossy=True)
    assert warm.n == kept.n and warm.budget["errors"] == pytest.approx(kept.budget["errors"], rel=1e-12)
    assert (tmp_path / "kept_warm.usda").read_bytes() == (tmp_path / "kept.usda").read_bytes()

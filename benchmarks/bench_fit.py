"""
Cost of the irradiance fit against the median cut's, and of the region
statistics over a budget's ladder of N (#15).

    python benchmarks/bench_fit.py [--sizes 1024 4096] [--repeat 3] [--ladder-width 4096]

Measured in one run, on :func:`bench_cut.synthetic_map` (sun, sky, noisy
ground) at each size, in CPU seconds of this process (the fit runs on one
thread; CPU time is what a shared machine's other work disturbs least):

1.  For N = 16, 64, 128, 256: the median cut alone
    (``cut_environment(rgb, N, method="debevec2005")``: energy table, cut,
    region statistics) and the irradiance fit of its lights
    (:func:`usdlightcut.core.fit.refit_environment`), with the targets kept
    from an earlier fit of the same dome (``warm``: what every N of a
    search after the first costs) and made for it (``cold``: a single
    ``-n N``), and each one's ratio to the cut. Target (#15): the fit
    within 10× of the cut at N ≥ 128.
2.  The region statistics of the 11 N a search tries first (1 … 48, one
    refined cut): before, every region of every N summed from its texels
    (a plain re-computation); after, :class:`usdlightcut.core.lights.RegionStatistics`
    kept across the N (one pass over the map, then each new region's edges).

Every time is the median of ``--repeat`` runs (the ladder's and the cold
fit's, of one run each at the largest size).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np

from usdlightcut import cut_environment
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.cut import energy_table
from usdlightcut.core.fit import refit_environment
from usdlightcut.core.lights import lights_from_regions
from usdlightcut.core.region_statistics import RegionStatistics, _statistics, _texel_row_sums
from usdlightcut.core.rig import Region
from usdlightcut.core.sampling import refinable_sampler

from bench_cut import synthetic_map  # benchmarks/ is on the path of a script run from it

FIT_N = (16, 64, 128, 256)
LADDER = (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48)
UNIT = dict(scale=np.ones(3), luminance_weights=BT709_LUMINANCE)


def cpu(function, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.process_time()
        function()
        times.append(time.process_time() - start)
    return statistics.median(times)


def fit_rows(rgb: np.ndarray, repeat: int) -> list[tuple]:
    """``(N, cut, warm fit, cold fit)`` seconds."""
    rows = []
    kept: dict = {}
    for n in FIT_N:
        cut = cpu(lambda: cut_environment(rgb, n, method="debevec2005"), repeat)
        lights = cut_environment(rgb, n, method="debevec2005").lights
        cold = cpu(lambda: refit_environment(rgb, lights, **UNIT, targets={}), 1 if rgb.shape[1] > 2048 else repeat)
        refit_environment(rgb, lights, **UNIT, targets=kept)
        warm = cpu(lambda: refit_environment(rgb, lights, **UNIT, targets=kept), repeat)
        rows.append((n, cut, warm, cold))
    return rows


def plain_statistics(rgb: np.ndarray, regions: list[Region]) -> list:
    """Every region summed from its texels, as each N did before #15."""
    statistics_ = RegionStatistics(rgb, **UNIT)  # for its row factors only
    basis = statistics_.rows.azimuth_basis
    return [_statistics(_texel_row_sums(rgb, region, basis), region.row0, region.row1, statistics_.rows)
            for region in regions]


def ladder_seconds(rgb: np.ndarray) -> tuple[float, float]:
    """The 11-N ladder's region statistics: plain re-computation, then kept across the N."""
    sat = energy_table(rgb)
    cut = refinable_sampler(sat, "debevec2005")
    regions = {n: cut.regions(n) for n in LADDER}
    before = cpu(lambda: [plain_statistics(rgb, regions[n]) for n in LADDER], 1)

    def kept():
        memo: dict = {}
        for n in LADDER:
            lights_from_regions(rgb, regions[n], **UNIT, memo=memo)

    return before, cpu(kept, 1)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1024, 4096], help="map widths")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--ladder-width", type=int, default=4096)
    args = parser.parse_args(argv)
    worst = 0.0
    print(f"{'map':<11}{'N':>5}{'cut s':>9}{'fit s':>9}{'÷ cut':>8}{'cold s':>9}{'÷ cut':>8}")
    for width in args.sizes:
        rgb = synthetic_map(width)
        for n, cut, warm, cold in fit_rows(rgb, args.repeat):
            if n >= 128:
                worst = max(worst, warm / cut)
            size = f"{width}x{width // 2}"
            print(f"{size:<11}{n:>5}{cut:>9.3f}{warm:>9.3f}{warm / cut:>8.1f}{cold:>9.3f}{cold / cut:>8.1f}")
    verdict = "met" if worst <= 10 else "NOT met"
    print(f"worst fit/cut ratio at N >= 128 (targets kept) {worst:.1f} (target <= 10): {verdict}")
    rgb = synthetic_map(args.ladder_width)
    before, after = ladder_seconds(rgb)
    print(f"region statistics, N = {', '.join(map(str, LADDER))} on {rgb.shape[1]}x{rgb.shape[0]}: "
          f"plain {before:.3f} s, kept across N {after:.3f} s ({before / after:.1f}x less)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

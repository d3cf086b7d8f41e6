"""
Cost of the cut against the cost of decoding the texture, on a 4K×2K map.

    python benchmarks/bench_cut.py [--width 4096] [--repeat 3]

Writes a synthetic 4096×2048 float RGB EXR (sun, sky, noisy ground; ZIP
compressed, the common case) to a temporary folder, then measures in one run:

-   decode: :func:`usdlightcut.texture.load_texture` (OpenEXR decode + checks);
-   cut, for N = 16, 64, 256, 1024: luminance × solid angle + summed-area
    table, the splits, and the per-region statistics pass
    (:func:`usdlightcut.cut_environment`).

Prints each time and its ratio to the decode time (the median of
``--repeat`` runs each). Target: the median cut (``--method debevec2005``)
≤ 1× decode at every N. Then the default method, the cut plus the
irradiance fit (:mod:`usdlightcut.core.fit`), for what its accuracy costs.
Ratios, not seconds, are the result: this machine is shared and noisy.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time

import numpy as np
import OpenEXR

from usdlightcut import cut_environment
from usdlightcut.texture import load_texture


def synthetic_map(width: int) -> np.ndarray:
    height = width // 2
    rng = np.random.default_rng(0)
    v = (np.arange(height) + 0.5) / height
    sky = np.where(v < 0.5, 1.0 + 0.5 * np.cos(np.pi * v), 0.2)[:, None, None]
    rgb = np.broadcast_to(sky * np.array([0.4, 0.6, 1.0]), (height, width, 3)).copy()
    rgb[height // 2 :] *= rng.gamma(4.0, 0.25, size=(height - height // 2, width, 1))
    yy, xx = np.ogrid[:height, :width]
    sun = (yy - height * 0.3) ** 2 + (xx - width * 0.6) ** 2 < (width / 700) ** 2
    rgb[sun] = (5.0e4, 4.6e4, 4.0e4)
    return rgb.astype(np.float32)


def timed(function, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--width", type=int, default=4096)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "bench.exr")
        header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
        OpenEXR.File(header, {"RGB": synthetic_map(args.width)}).write(path)
        decode = timed(lambda: load_texture(path), args.repeat)
        rgb = load_texture(path).rgb
        print(f"map {rgb.shape[1]}x{rgb.shape[0]} float32 RGB, ZIP ({os.path.getsize(path) / 2**20:.1f} MiB)")
        print(f"{'step':<26}{'seconds':>10}{'÷ decode':>10}")
        print(f"{'decode':<26}{decode:>10.3f}{1.0:>10.2f}")
        worst = 0.0
        for n in (16, 64, 256, 1024):
            seconds = timed(lambda: cut_environment(rgb, n, method="debevec2005"), args.repeat)
            worst = max(worst, seconds / decode)
            print(f"{'median cut N=' + str(n):<26}{seconds:>10.3f}{seconds / decode:>10.2f}")
        print(f"worst median cut/decode ratio {worst:.2f} (target <= 1.00): {'met' if worst <= 1.0 else 'NOT met'}")
        # The default method adds the irradiance fit: what accuracy costs.
        for n in (16, 64, 256, 1024):
            seconds = timed(lambda: cut_environment(rgb, n), 1 if n > 256 else args.repeat)
            print(f"{'cut + irradiance fit N=' + str(n):<26}{seconds:>10.3f}{seconds / decode:>10.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

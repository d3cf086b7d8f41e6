"""
A 16K×8K environment end to end: time and peak memory.

    python benchmarks/bench_16k.py [--width 16384] [-n 64|auto]

Writes a 16384×8192 float RGB EXR (a sky gradient with a 0.5° sun of 1e6,
ZIP compressed) and a stage whose dome uses it into a temporary folder,
then runs ``usdlightcut STAGE -n N --json`` (``-n auto``: the error budget,
for a stage without geometry: diffuse and shadows) in a child process and reports
its wall time, its steps, and its peak resident memory (``ru_maxrss`` of
the child) against the decoded float32 image (W·H·3·4 bytes).
Target: peak ≤ 4× the decoded image.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np
import OpenEXR
from pxr import Sdf, Usd, UsdLux


def write_map(path: str, width: int) -> None:
    height = width // 2
    v = (np.arange(height, dtype=np.float32) + 0.5) / height
    sky = np.where(v < 0.5, 1.0 + 0.5 * np.cos(np.pi * v), 0.2).astype(np.float32)
    rgb = np.empty((height, width, 3), np.float32)
    rgb[...] = sky[:, None, None] * np.array([0.4, 0.6, 1.0], np.float32)
    yy, xx = np.ogrid[:height, :width]
    radius = 0.25 / 180.0 * height  # 0.5° across
    sun = (yy - 0.3 * height) ** 2 + (xx - 0.6 * width) ** 2 <= radius**2
    rgb[sun] = (1.0e6, 0.95e6, 0.9e6)
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    OpenEXR.File(header, {"RGB": rgb}).write(path)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--width", type=int, default=16384)
    parser.add_argument("-n", default="64", help="a number of lights or auto")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        texture = os.path.join(folder, "sky16k.exr")
        start = time.perf_counter()
        write_map(texture, args.width)
        print(f"wrote {args.width}x{args.width // 2} EXR ({os.path.getsize(texture) / 2**20:.0f} MiB) "
              f"in {time.perf_counter() - start:.1f} s")
        stage_path = os.path.join(folder, "stage.usda")
        stage = Usd.Stage.CreateNew(stage_path)
        UsdLux.DomeLight.Define(stage, "/Sky").CreateTextureFileAttr(Sdf.AssetPath("./sky16k.exr"))
        stage.Save()
        del stage
        start = time.perf_counter()
        process = subprocess.run(
            [sys.executable, "-m", "usdlightcut", stage_path, "-n", str(args.n), "--json", "-q"],
            capture_output=True, text=True,
        )
        wall = time.perf_counter() - start
        if process.returncode != 0:
            print(process.stderr, file=sys.stderr)
            return 1
        peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024  # KiB on Linux
        report = json.loads(process.stdout)
        decoded = args.width * (args.width // 2) * 3 * 4
        print(f"usdlightcut -n {args.n}: {wall:.1f} s wall")
        for step, seconds in report["timings"].items():
            print(f"  {step:<18}{seconds:8.2f} s")
        print(f"decoded float32 image {decoded / 2**30:.2f} GiB; peak RSS {peak / 2**30:.2f} GiB "
              f"= {peak / decoded:.2f}x (target <= 4x): {'met' if peak <= 4 * decoded else 'NOT met'}")
        print(f"energy captured {report['energyCaptured']:.9f}, {report['lights']} lights")
        if report.get("budget"):
            budget = report["budget"]
            print(f"budget: N={budget['n']} for {100 * budget['tolerance']:g}%, "
                  + ", ".join(f"{effect} {100 * error:.3g}%" for effect, error in budget["errors"].items())
                  + f"; tried {' '.join(str(step['n']) for step in budget['steps'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

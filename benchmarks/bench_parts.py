"""
Two parts of a run that used to cost far more than their work: ``diff`` and colour spaces.

    python benchmarks/bench_parts.py [--repeat 3] [--sizes 128 512 1024]

1.  ``usdlightcut diff`` of two N-light rigs, N = 128, 512, 1024: two rig
    layers written by :func:`usdlightcut.usd.layer.build_rig_layer` from
    synthetic lights (random directions and colours; the new rig is the old
    one turned 0.01°, 1 % brighter, with a few names traded), then, in this
    process, reading both layers (:func:`usdlightcut.pipeline.diff.read_rig`)
    apart from matching and comparing them
    (:func:`usdlightcut.pipeline.diff.diff_rigs`), and the whole
    ``usdlightcut diff OLD NEW`` command in a new process. Target: N = 1024
    under 1 s.
2.  Converting a 1024×512 EXR whose header carries ACEScg chromaticities
    against its twin with Rec.709 chromaticities (the same pixels), each a
    whole ``usdlightcut STAGE -n 64`` process, and, for scale, a process
    that only imports colour-science. Target: ACEScg ≤ 1.5× Rec.709.

Every time is the median of ``--repeat`` runs; this machine is shared and
noisy, so the ratios, measured in one run, are the result.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import OpenEXR
from pxr import Sdf, Usd, UsdGeom, UsdLux

from usdlightcut.core.rig import DistantLight, Region
from usdlightcut.pipeline.diff import diff_rigs, read_rig
from usdlightcut.usd.layer import build_rig_layer

from bench_cut import timed  # benchmarks/ is on the path of a script run from it

ACESCG = (0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767)
REC709 = (0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290)


def run(*command: str) -> None:
    subprocess.run([sys.executable, *command], check=True, capture_output=True)


# --- 1. diff ---

def write_rig(path: str, directions: np.ndarray, illuminances: np.ndarray, traded: int = 0) -> None:
    """A rig layer of these lights; the first ``traded`` pairs of neighbours in energy trade names."""
    # The layer names the lights by decreasing energy share: trading two shares trades two names.
    shares = illuminances.sum(axis=1) / illuminances.sum()
    ranked = np.argsort(-shares)
    for k in range(traded):
        a, b = ranked[2 * k], ranked[2 * k + 1]
        shares[a], shares[b] = shares[b], shares[a]
    lights = [DistantLight(d, e, 0.5, Region(i, i + 1, 0, 1), float(share))
              for i, (d, e, share) in enumerate(zip(directions, illuminances, shares))]
    build_rig_layer("/World/Sky", lights, metadata={"version": "bench"}).Export(path)


def rig_pair(folder: str, n: int) -> tuple[str, str]:
    rng = np.random.default_rng(n)
    directions = rng.normal(size=(n, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    illuminances = rng.gamma(1.0, size=(n, 3))
    angle = math.radians(0.01)
    turn = np.array([[math.cos(angle), -math.sin(angle), 0.0], [math.sin(angle), math.cos(angle), 0.0], [0, 0, 1]])
    old, new = os.path.join(folder, f"old_{n}.usda"), os.path.join(folder, f"new_{n}.usda")
    write_rig(old, directions, illuminances)
    write_rig(new, directions @ turn.T, 1.01 * illuminances, traded=4)
    return old, new


def bench_diff(folder: str, sizes, repeat: int) -> None:
    print(f"{'diff of two N-light rigs':<28}{'read both':>11}{'match':>9}{'command':>10}   (seconds)")
    for n in sizes:
        old, new = rig_pair(folder, n)
        read = timed(lambda: (read_rig(old), read_rig(new)), repeat)
        old_lights, new_lights = read_rig(old), read_rig(new)
        match = timed(lambda: diff_rigs(old_lights, new_lights), repeat)
        result = diff_rigs(old_lights, new_lights)
        assert len(result.pairs) == n and not result.only_old and not result.only_new
        command = timed(lambda: subprocess.run([sys.executable, "-m", "usdlightcut", "diff", old, new],
                                               capture_output=True), repeat)
        print(f"{'N = ' + str(n):<28}{read:>11.3f}{match:>9.3f}{command:>10.3f}")
    print(f"N = {sizes[-1]}: read + match {read + match:.3f} s (target < 1 s): "
          f"{'met' if read + match < 1.0 else 'NOT met'}")


# --- 2. colour spaces ---

def write_stage(folder: str, name: str, chromaticities) -> str:
    rng = np.random.default_rng(0)
    height, width = 512, 1024
    rgb = rng.gamma(0.5, size=(height, width, 3)).astype(np.float32)
    rgb[100:104, 600:604] = 5.0e3  # a sun
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage,
              "chromaticities": chromaticities}
    OpenEXR.File(header, {"RGB": rgb}).write(os.path.join(folder, f"{name}.exr"))
    path = os.path.join(folder, f"{name}.usda")
    stage = Usd.Stage.CreateNew(path)
    UsdGeom.Xform.Define(stage, "/World")
    UsdLux.DomeLight.Define(stage, "/World/Sky").CreateTextureFileAttr(Sdf.AssetPath(f"./{name}.exr"))
    stage.Save()
    return path


def bench_colour(folder: str, repeat: int) -> None:
    aces, rec709 = write_stage(folder, "acescg", ACESCG), write_stage(folder, "rec709", REC709)
    seconds = {
        name: timed(lambda: run("-m", "usdlightcut", path, "-n", "64", "--force"), repeat)
        for name, path in (("Rec.709", rec709), ("ACEScg", aces))
    }
    colour = timed(lambda: run("-c", "import warnings; warnings.simplefilter('ignore'); import colour"), repeat)
    print(f"{'1024x512 EXR, -n 64, process':<28}{'seconds':>11}")
    for name, value in seconds.items():
        print(f"{name + ' chromaticities':<28}{value:>11.3f}")
    print(f"{'(import colour alone)':<28}{colour:>11.3f}")
    ratio = seconds["ACEScg"] / seconds["Rec.709"]
    print(f"ACEScg / Rec.709 {ratio:.2f} (target <= 1.50): {'met' if ratio <= 1.5 else 'NOT met'}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--sizes", type=int, nargs="+", default=[128, 512, 1024])
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        bench_diff(folder, args.sizes, args.repeat)
        print()
        bench_colour(folder, args.repeat)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""
The render check on the three shared HDRIs: a diffuse sphere on a plane, dome-lit and rig-lit, in Mitsuba 3.

    python benchmarks/render_check.py [--n 64] [--resolution 64] [--spp 8192] [--out benchmarks/results]

Needs the ``render`` extra (``pip install ".[render]"``). For each of the
courtyard, studio and sunset samples (a unit sphere resting on a ground
plane, no materials): converts at ``-n`` with the default method into a
temporary copy, then :func:`usdlightcut.render.render_check` renders
the stage lit by the dome and lit by the rig and prints

-   the image relRMSE (all geometry pixels, and the ground alone), with the
    noise floor measured in the same run and the error without it;
-   our evaluator's shadow case at those same ground points (direct light,
    the sphere's exact shadow) and at its own 96 canonical points
    (``usdlightcut evaluate --effects shadow``), and their ratios to the
    render's ground error.

Writes ``render_check.md`` (the table) and ``render_check_courtyard.png``
(dome | rig | difference × 10, rendered again at ``--figure-resolution``,
``--figure-spp``) to ``--out``. Takes about 4 minutes at the defaults on the
shared 2-core machine.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLES = os.path.join(HERE, "..", "samples")


def main(argv=None) -> int:
    from usdlightcut import convert
    from usdlightcut.pipeline import evaluate_rig
    from usdlightcut.render import mitsuba_available, render_check

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--n", type=int, default=64)
    parser.add_argument("--resolution", type=int, default=64)
    parser.add_argument("--spp", type=int, default=8192)
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    parser.add_argument("--figure-resolution", type=int, default=192)
    parser.add_argument("--figure-spp", type=int, default=1024)
    arguments = parser.parse_args(argv)
    problem = mitsuba_available()
    if problem:
        print(problem, file=sys.stderr)
        return 2
    rows = [
        f"N = {arguments.n}, {arguments.resolution}×{arguments.resolution} px, {arguments.spp} samples per pixel "
        "per image (two renders of half, their difference the noise); relRMSE of luminance over the pixels.",
        "",
        "| sample | image relRMSE (noise floor) | without noise | ground alone, without noise | "
        "evaluator at the ground pixels | ratio | evaluator's canonical shadow case | ratio | seconds |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    with tempfile.TemporaryDirectory() as folder:
        for name in ("courtyard", "studio", "sunset"):
            shutil.copytree(os.path.join(SAMPLES, name), os.path.join(folder, name))
            stage = os.path.join(folder, name, "stage.usda")
            rig = convert(stage, n=arguments.n, output=os.path.join(folder, name, "rig.usda")).output_path
            report = render_check(stage, rig, resolution=arguments.resolution, spp=arguments.spp)
            if name == "courtyard":
                render_check(stage, rig, resolution=arguments.figure_resolution, spp=arguments.figure_spp,
                             images=os.path.join(arguments.out, f"render_check_{name}.png"))
            canonical = evaluate_rig(stage, rig, effects=("shadow",))["shadow"]["relRMS"]
            ground = report["ground"]["relRMSEWithoutNoise"]
            at_pixels = report["evaluatorAtGroundPixels"]
            seconds = report["seconds"]["dome render"] + report["seconds"]["rig render"]
            rows.append(
                f"| {name} | {100 * report['relRMSE']:.2f} % ({100 * report['noiseFloor']:.2f} %) | "
                f"{100 * report['relRMSEWithoutNoise']:.2f} % | {100 * ground:.2f} % | {100 * at_pixels:.2f} % | "
                f"{at_pixels / ground:.2f} | {100 * canonical:.2f} % | {canonical / ground:.2f} | {seconds:.0f} |"
            )
            print(rows[-1], flush=True)
    table = "\n".join(rows)
    print()
    print(table)
    os.makedirs(arguments.out, exist_ok=True)
    with open(os.path.join(arguments.out, "render_check.md"), "w", encoding="utf-8") as stream:
        stream.write(table + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""
Does the default method keep glossy? Issue 19's acceptance, map by map.

    python benchmarks/glossy_fit.py [--samples courtyard,studio,...] [--n 16,32,64,128,256]
        [--held-out] [--save RUN.json] [--baseline RUN.json] [--out TABLE.md] [--truths DIR]

For each map (the three shared HDRIs and the synthetic samples, latlong in
the dome frame: scale 1, no rotation, BT.709 luminance; ``--held-out``: the
maps of :data:`HELD_OUT` instead) and each N, four rigs: ``debevec2005``
(median cut), ``variance2009`` (Viriyothai & Debevec's variance cut), the
default method where no glossy is kept (``plain fit``: a diffuse scene's,
today's rig before issue 19) and the default as a scene whose lights carry
glossy gets it (``default``: glossy kept at the bar's α, as ``--keep-glossy``
does for a bare dome), each measured by one
:class:`usdlightcut.evaluation.DomeReference` of the map (diffuse; glossy at
GGX α = 0.2 and 0.5 with the evaluator's ``samplingError``). Acceptance
(issue 19), per map × N:

-   glossy: the default's relRMS at α = 0.2 and at 0.5 is at most
    min(debevec2005, variance2009) + the default's stated sampling error;
-   diffuse: the default's relRMS at most 1.1 × the plain fit's (with
    ``--baseline``, a ``--save`` of the code before the change: its
    default's).

``--truths DIR`` keeps each map's truth (``DomeReference.saved``) there for
the next run (the truths do not depend on the rigs; the diffuse one is
certified to :data:`usdlightcut.evaluation.reference.FINEST_ACCURACY`). Prints one table per
map and the verdict; ``--out`` also writes them as Markdown.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from usdlightcut import cut_environment
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.cut import energy_table
from usdlightcut.core.glossy_rows import GLOSSY_BAR_ALPHA
from usdlightcut.core.sampling import sample_regions
from usdlightcut.evaluation import DomeReference
from usdlightcut.evaluation.reference import FINEST_ACCURACY
from usdlightcut.texture import load_texture

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_cut import synthetic_map  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
MAPS = {
    "courtyard": "/work/shared/hdri/courtyard.exr",
    "studio": "/work/shared/hdri/studio.exr",
    "sunset": "/work/shared/hdri/sunset.exr",
    "sun_sky": str(ROOT / "samples/sun_sky/sun_sky.exr"),
    "softbox_studio": str(ROOT / "samples/softbox_studio/softbox_studio.exr"),
}
#: Maps the rule was not designed on (``--held-out``): the shared HDRIs turned about the pole by a fraction of a
#: turn off every grid (all their regions differ), and bench_cut's synthetic sun, sky and noisy ground.
HELD_OUT = {"courtyard-turn0.37": ("courtyard", 0.37), "studio-turn0.23": ("studio", 0.23),
            "sunset-turn0.61": ("sunset", 0.61), "synthetic": (None, 0.0)}
NS = (16, 32, 64, 128, 256)
ALPHAS = (0.2, 0.5)
#: "plain fit": the default method where no glossy is kept (a diffuse scene), today's rig before issue 19.
METHODS = ("debevec2005", "variance2009", "plain fit", "default")
#: The default's diffuse relRMS may grow by this factor over the baseline's.
DIFFUSE_SLACK = 1.10
FRAME = dict(scale=np.ones(3), rotation=np.eye(3), luminance_weights=BT709_LUMINANCE, up=np.array([0.0, 1.0, 0.0]))


def rig(rgb: np.ndarray, n: int, method: str, kept: dict) -> list:
    """
    The lights of ``method`` at ``n`` (the fit's targets kept across N, as a budget's search keeps them);
    the default as a conversion of a bare dome makes it: glossy kept at the bar's roughnesses.
    """
    if method == "default":
        return cut_environment(rgb, n, fit_targets=kept, keep_glossy=GLOSSY_BAR_ALPHA).lights
    if method == "plain fit":
        return cut_environment(rgb, n, fit_targets=kept).lights
    if method == "variance2009":
        table = energy_table(rgb)
        return cut_environment(rgb, n, method="debevec2005", table=table,
                               regions=sample_regions(table, n, "variance2009")).lights
    return cut_environment(rgb, n, method=method).lights


def reference(name: str, rgb: np.ndarray, truths: Path | None) -> DomeReference:
    # The diffuse truth certified to FINEST_ACCURACY at once (2 s a map), so that a kept truth needs no refining.
    options = dict(FRAME, effects=("diffuse", "glossy"), glossy_alpha=ALPHAS, accuracy=FINEST_ACCURACY)
    path = truths / f"{name}-{rgb.shape[1]}x{rgb.shape[0]}.npz" if truths else None
    if path is not None and path.exists():
        with np.load(path) as saved:
            return DomeReference(rgb, **options, saved=dict(saved))
    result = DomeReference(rgb, **options)
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        np.savez(path, **result.saved())
    return result


def load_map(name: str) -> np.ndarray:
    """A map of :data:`MAPS` or :data:`HELD_OUT`, latlong in the dome frame."""
    if name in MAPS:
        return load_texture(MAPS[name]).rgb
    source, turn = HELD_OUT[name]
    if source is None:
        return synthetic_map(1024)
    rgb = load_texture(MAPS[source]).rgb
    return np.ascontiguousarray(np.roll(rgb, int(turn * rgb.shape[1]) + 1, axis=1))


def measure(name: str, ns, truths: Path | None) -> dict:
    """``{(method, n): {"diffuse", "glossy 0.2", "se 0.2", …, "seconds"}}`` of one map."""
    rgb = load_map(name)
    truth = reference(name, rgb, truths)
    rows, kept = {}, {}
    for n in ns:
        for method in METHODS:
            start = time.process_time()
            lights = rig(rgb, n, method, kept)
            seconds = time.process_time() - start
            report = truth.evaluate(lights)
            row = {"diffuse": report["diffuse"]["relRMS"], "seconds": seconds}
            for alpha in ALPHAS:
                glossy = report["glossy"][f"{alpha:g}"]
                row[f"glossy {alpha:g}"], row[f"se {alpha:g}"] = glossy["relRMS"], glossy["samplingError"]
            rows[f"{method} {n}"] = row
    return rows


def verdicts(rows: dict, n: int, baseline: dict | None) -> tuple[list[bool], str]:
    """The acceptance's checks of the default at ``n`` (glossy per α, then diffuse), and the failures' text."""
    mine = rows[f"default {n}"]
    checks, failures = [], []
    for alpha in ALPHAS:
        key = f"glossy {alpha:g}"
        best = min(rows[f"debevec2005 {n}"][key], rows[f"variance2009 {n}"][key])
        ok = mine[key] <= best + mine[f"se {alpha:g}"]
        checks.append(ok)
        if not ok:
            failures.append(f"α={alpha:g} {100 * mine[key]:.2f} > {100 * best:.2f}+{100 * mine[f'se {alpha:g}']:.2f}")
    before = (baseline[f"default {n}"] if baseline is not None else rows[f"plain fit {n}"])["diffuse"]
    checks.append(mine["diffuse"] <= DIFFUSE_SLACK * before)
    if not checks[-1]:
        failures.append(f"diffuse {100 * mine['diffuse']:.3f} > 1.1×{100 * before:.3f}")
    return checks, "; ".join(failures)


def table(name: str, rows: dict, ns, baseline: dict | None) -> tuple[list[str], int, int]:
    """Markdown lines of one map, the cases met and the cases."""
    head = "| N | " + " | ".join(f"{m} diffuse | {m} α=0.2 | {m} α=0.5" for m in METHODS)
    head += " | diffuse before | met |" if baseline else " | met |"
    lines = [f"## {name}", "", "relRMS % (glossy ± its sampling error)", "", head,
             "|" + "---|" * (2 + 3 * len(METHODS) + (1 if baseline else 0))]
    met = 0
    for n in ns:
        cells = []
        for method in METHODS:
            row = rows[f"{method} {n}"]
            cells += [f"{100 * row['diffuse']:.3f}"] + [
                f"{100 * row[f'glossy {a:g}']:.2f} ± {100 * row[f'se {a:g}']:.2f}" for a in ALPHAS]
        if baseline:
            cells.append(f"{100 * baseline[f'default {n}']['diffuse']:.3f}")
        checks, failures = verdicts(rows, n, baseline)
        met += all(checks)
        cells.append("yes" if all(checks) else f"**no**: {failures}")
        lines.append(f"| {n} | " + " | ".join(cells) + " |")
    return lines, met, len(ns)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--samples", default=",".join(MAPS))
    parser.add_argument("--n", default=",".join(map(str, NS)))
    parser.add_argument("--save", type=Path)
    parser.add_argument("--baseline", type=Path)
    parser.add_argument("--out", type=Path)
    parser.add_argument("--truths", type=Path)
    parser.add_argument("--held-out", action="store_true", help="the maps of HELD_OUT instead of --samples")
    args = parser.parse_args(argv)
    names, ns = (list(HELD_OUT) if args.held_out else args.samples.split(",")), [int(n) for n in args.n.split(",")]
    baseline = json.loads(args.baseline.read_text()) if args.baseline else {}
    results, lines, met, cases = {}, [], 0, 0
    for name in names:
        results[name] = measure(name, ns, args.truths)
        part, m, c = table(name, results[name], ns, baseline.get(name) if args.baseline else None)
        met, cases = met + m, cases + c
        lines += part + [""]
        print("\n".join(part), "\n", flush=True)
    seconds = {m: sum(rows[f"{m} {n}"]["seconds"] for rows in results.values() for n in ns) for m in METHODS}
    lines.append(f"Acceptance met in {met} of {cases} map × N cases. CPU seconds of the conversions: "
                 + ", ".join(f"{m} {s:.1f}" for m, s in seconds.items()) + ".")
    print(lines[-1])
    if args.save:
        args.save.write_text(json.dumps(results, indent=1, sort_keys=True))
    if args.out:
        args.out.write_text("# Glossy fit: issue 19's acceptance\n\n" + "\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""
Does the shadow effect's 96-point sample show the glossy sample's spread? (Issue 19.)

    python benchmarks/shadow_sampling.py [--samples courtyard,studio,...] [--n 4,16,64,256]
        [--out benchmarks/results/shadow_sampling.md]

The evaluator's shadow relRMS (:class:`usdlightcut.evaluation.shadow.ShadowTruth`)
is measured at 96 ground points — :data:`SHADOW_DISTANCES` (8 rings, 0.1 to
3 radii from the contact point) × :data:`SHADOW_AZIMUTHS` (12) around a unit
sphere resting on the ground — each point weighted equally
(:func:`usdlightcut.evaluation.metric.irradiance_error` takes a plain mean).
So the number estimates the relRMS over the annulus [0.1, 3] in which every
ring's bin (edges halfway between the rings, the annulus' own at the ends)
has the same weight, uniform in distance and azimuth within it: the
*matched* referee, the one a sampling error is measured against. The ground's
own measure, area ρ dρ dφ, gives the outer rings (nearly open sky) most of
the weight: the *area* referee, a different quantity, reported beside it.

For each map (the three shared HDRIs and the two synthetic samples, the dome
frame: scale 1, no rotation, BT.709, up +Y) and rig (the default method and
``debevec2005`` at each N; the lights alone, replace mode, as the evaluator
measures a rig), the relRMS of the lights' shadowed ground irradiance
against the dome's:

-   ``96``: at the shipped points, the dome at :data:`SHADOW_CELLS` blocks
    (every texel of these maps), and ``evaluator``: the shipped
    :class:`DomeReference`'s number (its certified truth), as a check;
-   ``matched``, ``area``: a dense referee, 16 distances per bin
    (midpoints of 16 equal sub-bins) × 192 azimuths = 24 576 points,
    weighted as above, the dome at :data:`DENSE_CELLS` blocks (checked
    against every texel on a 768-point subset of the grid); its own
    spread: that of its four interleaved quarters (8 × 96 each, the last
    row of the subsets' table);
-   ``rings``: the 8 shipped rings at 96 azimuths (the azimuths' share);
-   ``alt``: :data:`ALTERNATES` other 96-point sets (the azimuths turned by
    a random fraction of their step, each ring's distance drawn uniformly in
    its bin), the spread of the 96-point estimate itself;
-   ``SE``: the 96-point relRMS's standard error by the delta method
    (:func:`usdlightcut.evaluation.glossy.sampling_error`), each point one
    draw (``pt``) or each azimuth's 8 points one draw (``az``), and how
    often the matched referee is within 2 SE;
-   the ratio's spread against the matched referee of stratified subsets of
    the dense grid (m distances per bin × A azimuths, every offset): how
    many points bring the 96-point number within ±10 %.

The rigs' irradiance: :func:`lights_shadow`'s cones; both sides summed as
point sources with exact ray–sphere visibility, vectorised here
(:func:`shadowed`, checked against :func:`environment_shadow` and
:func:`lights_shadow` at the 96 points, and against the closed form
π(1 − 1/D³) under a constant dome).
"""

from __future__ import annotations

import argparse
import datetime
import math
import sys
import time
from pathlib import Path

import numpy as np

from usdlightcut import cut_environment
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.geometry import tangent_frame
from usdlightcut.evaluation import DomeReference
from usdlightcut.evaluation.directions import dome_points, light_points
from usdlightcut.evaluation.glossy import sampling_error
from usdlightcut.evaluation.metric import irradiance_error
from usdlightcut.evaluation.shadow import (SHADOW_AZIMUTHS, SHADOW_CELLS, SHADOW_DISTANCES, environment_shadow,
                                           ground_points, lights_shadow)
from usdlightcut.texture import load_texture

ROOT = Path(__file__).resolve().parents[1]
MAPS = {
    "courtyard": "/work/shared/hdri/courtyard.exr",
    "studio": "/work/shared/hdri/studio.exr",
    "sunset": "/work/shared/hdri/sunset.exr",
    "sun_sky": str(ROOT / "samples/sun_sky/sun_sky.exr"),
    "softbox_studio": str(ROOT / "samples/softbox_studio/softbox_studio.exr"),
}
NS = (4, 16, 64, 256)
METHODS = ("default", "debevec2005")
UP = np.array([0.0, 1.0, 0.0])
FRAME = dict(scale=np.ones(3), rotation=np.eye(3), luminance_weights=BT709_LUMINANCE)
#: The bins the shipped rings stand for: halfway between rings, the annulus [0.1, 3] at the ends.
EDGES = np.concatenate([[SHADOW_DISTANCES[0]], 0.5 * (np.array(SHADOW_DISTANCES[1:]) + SHADOW_DISTANCES[:-1]),
                        [SHADOW_DISTANCES[-1]]])
SUB_BINS = 16  #: dense distances per bin
DENSE_AZIMUTHS = 192
#: Blocks of the dome for the dense referee: every texel of the 512×256 samples, 2×2 texels of the 1024×512 HDRIs.
DENSE_CELLS = 1 << 17
ALTERNATES = 8
SEED = 19
#: Stratified subsets of the dense grid: (distances per bin, azimuths).
SUBSETS = ((1, 12), (1, 24), (2, 24), (2, 48), (4, 48), (4, 96), (8, 96))
TOLERANCE = 0.10


def points_at(distances, azimuths) -> np.ndarray:
    """Ground points at ``distances`` (radii) × ``azimuths`` (radians), distance-major, as :func:`ground_points`."""
    rho, phi = np.meshgrid(np.asarray(distances, np.float64), np.asarray(azimuths, np.float64), indexing="ij")
    local = np.stack([rho * np.cos(phi), rho * np.sin(phi), np.zeros_like(rho)], -1).reshape(-1, 3)
    return local @ tangent_frame(UP).T


def shipped_azimuths(phase: float = 0.5, count: int = SHADOW_AZIMUTHS) -> np.ndarray:
    return 2.0 * math.pi * (np.arange(count) + phase) / count


def dense_distances() -> np.ndarray:
    """Midpoints of :data:`SUB_BINS` equal sub-bins of every bin, bin-major ``(8·SUB_BINS,)``."""
    fractions = (np.arange(SUB_BINS) + 0.5) / SUB_BINS
    return (EDGES[:-1, None] + np.diff(EDGES)[:, None] * fractions[None, :]).ravel()


def dense_weights() -> dict[str, np.ndarray]:
    """Per dense ring: ``matched`` (each bin the same weight) and ``area`` (ρ dρ), each summing to 1."""
    widths = np.repeat(np.diff(EDGES) / SUB_BINS, SUB_BINS)
    area = dense_distances() * widths
    return {"matched": np.full(len(widths), 1.0 / len(widths)), "area": area / area.sum()}


def shadowed(points, centre, directions, energies, chunk: int = 32) -> np.ndarray:
    """
    ``Σ_j E_j max(0, up·l_j) V(p, l_j)`` per point (RGB), V = 0 where the
    ray meets the unit sphere: ``_shadowed_irradiance`` of
    :mod:`usdlightcut.evaluation.shadow` as matrix products over chunks of
    points (the same test, 3× faster at 500 000 sources).
    """
    cosine = directions @ UP
    lit = cosine > 0.0
    directions, energies = directions[lit], energies[lit] * cosine[lit, None]
    result = np.empty((len(points), 3))
    for start in range(0, len(points), chunk):
        to_centre = centre - points[start : start + chunk]
        along = directions @ to_centre.T
        visible = (along <= 0.0) | ((to_centre * to_centre).sum(axis=1)[None, :] - along * along >= 1.0)
        result[start : start + chunk] = visible.T.astype(np.float64) @ energies
    return result


def rel_rms(truth: np.ndarray, approximation: np.ndarray, weights: np.ndarray | None = None) -> float:
    """relRMS in luminance with per-point ``weights`` (None: equal, as :func:`irradiance_error`)."""
    reference, error = truth @ BT709_LUMINANCE, (approximation - truth) @ BT709_LUMINANCE
    weights = np.full(len(reference), 1.0) if weights is None else weights
    return float(math.sqrt((weights @ error**2) / (weights @ reference**2)))


def self_checks() -> list[str]:
    """The vectorised sums against the shipped functions and a closed form; lines for the report."""
    points, centre = ground_points(UP)
    assert np.array_equal(points, points_at(SHADOW_DISTANCES, shipped_azimuths())), "ground points differ"
    lines = []
    # A constant dome of radiance 1: the ground gets π(1 − 1/D³), D the distance to the sphere's centre.
    rgb = np.ones((256, 512, 3), np.float32)
    dense = points_at(dense_distances(), shipped_azimuths(0.5, 4))
    closed = math.pi * (1.0 - (np.linalg.norm(centre - dense, axis=1)) ** -3.0)
    got = shadowed(dense, centre, *dome_points(rgb, **FRAME, cells=SHADOW_CELLS))[:, 0]
    lines.append(f"constant dome (512×256 texels), 256 dense points: largest |E − π(1 − 1/D³)| / π = "
                 f"{np.abs(got - closed).max() / math.pi:.1e}")
    rgb = load_texture(MAPS["sun_sky"]).rgb
    mine = shadowed(points, centre, *dome_points(rgb, **FRAME, cells=SHADOW_CELLS))
    theirs = environment_shadow(rgb, points, UP, centre, **FRAME)
    lights = cut_environment(rgb, 16).lights
    lit_mine, lit_theirs = shadowed(points, centre, *light_points(lights)), lights_shadow(lights, points, UP, centre)
    lines.append(f"sun_sky, 96 points: vectorised vs environment_shadow {np.abs(mine - theirs).max() / theirs.max():.1e}, "
                 f"vs lights_shadow (N = 16) {np.abs(lit_mine - lit_theirs).max() / lit_theirs.max():.1e} (relative)")
    assert np.allclose(mine, theirs, rtol=1e-12, atol=1e-12 * theirs.max())
    assert np.allclose(lit_mine, lit_theirs, rtol=1e-12, atol=1e-12 * lit_theirs.max())
    equal = rel_rms(theirs, lit_theirs), irradiance_error(theirs, lit_theirs)["relRMS"]
    assert math.isclose(*equal, rel_tol=1e-12), equal
    return lines


def alternate_sets() -> list[np.ndarray]:
    """:data:`ALTERNATES` 96-point sets: azimuths turned by a random fraction of a step, each ring jittered in its bin."""
    rng = np.random.default_rng(SEED)
    sets = []
    for _ in range(ALTERNATES):
        phase, jitter = rng.random(), rng.random(len(SHADOW_DISTANCES))
        sets.append(points_at(EDGES[:-1] + np.diff(EDGES) * jitter, shipped_azimuths(phase)))
    return sets


def dome_truths(rgb: np.ndarray) -> dict:
    """The dome's shadowed ground irradiance on every point set of a map, and the block-count check's subset."""
    points, centre = ground_points(UP)
    dense_azimuths = shipped_azimuths(0.5, DENSE_AZIMUTHS)
    sets = {"96": points, "rings": points_at(SHADOW_DISTANCES, dense_azimuths),
            "dense": points_at(dense_distances(), dense_azimuths),
            # Every other dense distance and 16th azimuth: the dense grid's own points, at every texel.
            "subset": points_at(dense_distances()[::2], dense_azimuths[7::16]),
            **{f"alt{k}": s for k, s in enumerate(alternate_sets())}}
    fine = dome_points(rgb, **FRAME, cells=SHADOW_CELLS)
    coarse = dome_points(rgb, **FRAME, cells=DENSE_CELLS)
    truth = {name: shadowed(points, centre, *(coarse if name in ("rings", "dense") else fine))
             for name, points in sets.items()}
    return {"centre": centre, "points": sets, "truth": truth}


def ring_error(truth: np.ndarray, approximation: np.ndarray) -> float:
    """Delta-method SE of the 96-point relRMS with each ring (12 points) one draw."""
    reference, approximated = truth @ BT709_LUMINANCE, approximation @ BT709_LUMINANCE
    error = ((approximated - reference) ** 2).reshape(len(SHADOW_DISTANCES), -1).sum(axis=1)
    squared = (reference**2).reshape(len(SHADOW_DISTANCES), -1).sum(axis=1)
    ratio = error.mean() / squared.mean()
    spread = np.std(error - ratio * squared, ddof=1) / math.sqrt(len(error)) / squared.mean()
    return float(spread / (2.0 * math.sqrt(ratio)))


def subset_ratios(truth: np.ndarray, approximation: np.ndarray, referee: float) -> dict:
    """For each of :data:`SUBSETS`: relRMS / ``referee`` of every offset's stratified subset of the dense grid."""
    reference = (truth @ BT709_LUMINANCE).reshape(len(SHADOW_DISTANCES), SUB_BINS, DENSE_AZIMUTHS)
    error = (approximation @ BT709_LUMINANCE).reshape(reference.shape) - reference
    ratios = {}
    for per_bin, azimuths in SUBSETS:
        step, turn = SUB_BINS // per_bin, DENSE_AZIMUTHS // azimuths
        values = [math.sqrt(np.sum(error[:, o::step, q::turn] ** 2) / np.sum(reference[:, o::step, q::turn] ** 2))
                  for o in range(step) for q in range(turn)]
        ratios[(per_bin, azimuths)] = np.array(values) / referee
    return ratios


def measure_rig(truths: dict, lights: list) -> dict:
    """Every number of one rig (see the module's docstring)."""
    centre, points, truth = truths["centre"], truths["points"], truths["truth"]
    sources = light_points(lights)
    lit = {name: shadowed(points[name], centre, *sources) for name in points}
    weights = dense_weights()
    row = {"96": rel_rms(truth["96"], lit["96"]), "rings": rel_rms(truth["rings"], lit["rings"])}
    for name, ring_weights in weights.items():
        row[name] = rel_rms(truth["dense"], lit["dense"], np.repeat(ring_weights, DENSE_AZIMUTHS))
    row["subset fine"] = rel_rms(truth["subset"], lit["subset"])  # equal weights: 8 distances in every bin
    row["subset coarse"] = rel_rms(*(values.reshape(-1, 2, DENSE_AZIMUTHS // 16, 16, 3)[:, 0, :, 7].reshape(-1, 3)
                                     for values in (truth["dense"], lit["dense"])))
    row["alt"] = np.array([rel_rms(truth[f"alt{k}"], lit[f"alt{k}"]) for k in range(ALTERNATES)])
    row["se pt"] = sampling_error(truth["96"], lit["96"], BT709_LUMINANCE, len(truth["96"]))
    row["se az"] = sampling_error(truth["96"], lit["96"], BT709_LUMINANCE, SHADOW_AZIMUTHS)
    row["se ring"] = ring_error(truth["96"], lit["96"])
    row["subsets"] = subset_ratios(truth["dense"], lit["dense"], row["matched"])
    return row


def rig_lights(rgb: np.ndarray, n: int, method: str) -> list:
    return cut_environment(rgb, n).lights if method == "default" else cut_environment(rgb, n, method=method).lights


def measure_map(name: str, ns) -> dict:
    """``{(method, n): row}`` of one map; each row also holds the shipped evaluator's relRMS."""
    rgb = load_texture(MAPS[name]).rgb
    truths = dome_truths(rgb)
    evaluator = DomeReference(rgb, **FRAME, up=UP, effects=("shadow",))
    rows = {}
    for method in METHODS:
        for n in ns:
            lights = rig_lights(rgb, n, method)
            row = measure_rig(truths, lights)
            row["evaluator"] = evaluator.evaluate(lights)["shadow"]["relRMS"]
            rows[(method, n)] = row
    return rows


def percent(value: float) -> str:
    return f"{100 * value:.3g}"


def table(results: dict) -> list[str]:
    """The per-rig Markdown table."""
    lines = ["| map | method | N | 96 (%) | evaluator | matched (%) | ratio | area (%) | 96/area | rings 8×96 |"
             " alt/matched min–max | SE pt | SE az | SE ring | in 2 SE (pt/az/ring) | 2¹⁷/2¹⁹ subset |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---|---:|"]
    for name, rows in results.items():
        for (method, n), row in rows.items():
            alt = row["alt"] / row["matched"]
            gap = abs(row["96"] - row["matched"])
            inside = "/".join("y" if gap <= 2 * row[f"se {kind}"] else "n" for kind in ("pt", "az", "ring"))
            lines.append(
                f"| {name} | {method} | {n} | {percent(row['96'])} | {percent(row['evaluator'])} | "
                f"{percent(row['matched'])} | {row['96'] / row['matched']:.3f} | {percent(row['area'])} | "
                f"{row['96'] / row['area']:.2f} | {percent(row['rings'])} | {alt.min():.2f}–{alt.max():.2f} | "
                f"{percent(row['se pt'])} | {percent(row['se az'])} | {percent(row['se ring'])} | {inside} | "
                f"{row['subset coarse'] / row['subset fine']:.4f} |")
    return lines


def summary(results: dict) -> list[str]:
    """The overall ranges, the SEs' coverage and the subsets' spread."""
    rows = [row for per_map in results.values() for row in per_map.values()]
    ratio = np.array([row["96"] / row["matched"] for row in rows])
    area = np.array([row["96"] / row["area"] for row in rows])
    rings = np.array([row["rings"] / row["matched"] for row in rows])
    alt = np.concatenate([row["alt"] / row["matched"] for row in rows])
    evaluator = np.array([row["evaluator"] / row["96"] for row in rows])
    blocks = np.array([row["subset coarse"] / row["subset fine"] for row in rows])
    lines = [f"- {len(rows)} rigs. 96 points / matched referee: {ratio.min():.3f}–{ratio.max():.3f} "
             f"(median {np.median(ratio):.3f}); within ±10 %: {np.mean(np.abs(ratio - 1) <= TOLERANCE):.0%} of rigs, "
             f"within ±5 %: {np.mean(np.abs(ratio - 1) <= 0.05):.0%}.",
             f"- The {ALTERNATES} alternative 96-point sets / matched: {alt.min():.3f}–{alt.max():.3f} "
             f"(5–95 %: {np.percentile(alt, 5):.3f}–{np.percentile(alt, 95):.3f}); within ±10 %: "
             f"{np.mean(np.abs(alt - 1) <= TOLERANCE):.0%} of {len(alt)}.",
             f"- 8 shipped rings × 96 azimuths / matched: {rings.min():.3f}–{rings.max():.3f}.",
             f"- 96 points / area referee: {area.min():.2f}–{area.max():.2f} (a different quantity, not noise).",
             f"- Shipped evaluator (certified truth) / 96 points at every texel: {evaluator.min():.4f}–{evaluator.max():.4f}.",
             f"- Dense truth at 2¹⁷ blocks / every texel (768-point subset, matched weights): "
             f"{blocks.min():.4f}–{blocks.max():.4f}."]
    for kind in ("pt", "az", "ring"):
        within = np.array([abs(row["96"] - row["matched"]) <= 2 * row[f"se {kind}"] for row in rows])
        z = np.array([abs(row["96"] - row["matched"]) / row[f"se {kind}"] for row in rows])
        lines.append(f"- SE ({kind}): matched referee within 2 SE in {within.sum()} of {len(rows)} rigs; "
                     f"|96 − matched| / SE median {np.median(z):.2f}, largest {z.max():.1f}; "
                     f"SE / relRMS {np.min([row[f'se {kind}'] / row['96'] for row in rows]):.3f}–"
                     f"{np.max([row[f'se {kind}'] / row['96'] for row in rows]):.3f}.")
    lines += ["", "Stratified subsets of the dense grid (every offset, all rigs): relRMS / matched referee.", "",
              "| distances per bin × azimuths | points | sets | 5–95 % | min–max | within ±10 % | worst rig's share within ±10 % |",
              "|---|---:|---:|---|---|---:|---:|"]
    for per_bin, azimuths in SUBSETS:
        per_rig = [row["subsets"][(per_bin, azimuths)] for row in rows]
        values = np.concatenate(per_rig)
        worst = min(np.mean(np.abs(r - 1) <= TOLERANCE) for r in per_rig)
        lines.append(f"| {per_bin} × {azimuths} | {8 * per_bin * azimuths} | {len(values)} | "
                     f"{np.percentile(values, 5):.3f}–{np.percentile(values, 95):.3f} | "
                     f"{values.min():.3f}–{values.max():.3f} | {np.mean(np.abs(values - 1) <= TOLERANCE):.0%} | "
                     f"{worst:.0%} |")
    return lines


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--samples", default=",".join(MAPS))
    parser.add_argument("--n", default=",".join(map(str, NS)))
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks/results/shadow_sampling.md")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    checks = self_checks()
    print("\n".join(checks), flush=True)
    results = {}
    for name in args.samples.split(","):
        results[name] = measure_map(name, [int(n) for n in args.n.split(",")])
        print(f"{name}: {time.perf_counter() - start:.0f} s", flush=True)
    body = table(results) + [""] + summary(results)
    print("\n".join(body))
    command = "python benchmarks/shadow_sampling.py" + ("" if argv is None and len(sys.argv) == 1
                                                         else " " + " ".join(sys.argv[1:] if argv is None else argv))
    header = [f"# The shadow effect's sampling error", "", f"`{command}`, {datetime.date.today().isoformat()}, "
              f"{time.perf_counter() - start:.0f} s.", ""] + [f"- Check: {line}" for line in checks] + [""]
    args.out.write_text("\n".join(header + body) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

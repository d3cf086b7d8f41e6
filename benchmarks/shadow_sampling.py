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
*matched* referee, the one its sampling error is measured against. The
ground's own measure, area ρ dρ dφ, gives the outer rings (nearly open sky)
most of the weight: the *area* referee, another quantity, shown beside it.

For each map (the three shared HDRIs and the two synthetic samples, in the
dome frame: scale 1, no rotation, BT.709, up +Y) and rig (the default method
and ``debevec2005`` at each N; the lights alone, replace mode, as the
evaluator measures a rig), the relRMS of the lights' shadowed ground
irradiance against the dome's:

-   ``96``: at the shipped points, with :func:`environment_shadow` at
    :data:`SHADOW_CELLS` blocks (every texel of these maps) and
    :func:`lights_shadow`; ``evaluator``: the shipped
    :class:`DomeReference`'s number (its certified truth), as a check;
-   ``matched``, ``area``: the dense referee, :data:`SUB_BINS` distances per
    bin (midpoints of equal sub-bins) × :data:`DENSE_AZIMUTHS` azimuths,
    every texel, weighted as above;
-   ``rings``: the 8 shipped rings at the dense azimuths (the azimuths'
    share of the difference);
-   ``alt``: :data:`ALTERNATES` other 96-point sets (the azimuths turned by a
    random fraction of their step, each ring's distance drawn uniformly in
    its bin): the spread of the 96-point estimate itself;
-   ``SE``: the 96-point relRMS's standard error by the delta method
    (:func:`usdlightcut.evaluation.glossy.sampling_error`), each point one
    draw (``pt``), each azimuth's 8 points one draw (``az``) or each ring's
    12 (``ring``), and whether the matched referee is within 2 SE;
-   stratified subsets of the dense grid (m distances per bin × A azimuths,
    :data:`OFFSETS` offsets each): the ratio's spread as the points grow —
    how many bring the number within ±10 % of the referee.

Every point set but the shipped one is summed a ring at a time
(:func:`ring_irradiance`): turning a ground point about the up axis, a
source is hidden by the sphere over one interval of azimuths, in closed
form, so a whole ring at every texel costs about one point's brute force.
It is checked against :func:`environment_shadow` and :func:`lights_shadow`
at the 96 points of every map and rig, and against π(1 − 1/D³) under a
constant dome.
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

sys.path.insert(0, str(Path(__file__).resolve().parent))
from glossy_fit import MAPS, ROOT  # noqa: E402  (the same five maps)
NS = (4, 16, 64, 256)
METHODS = ("default", "debevec2005")
UP = np.array([0.0, 1.0, 0.0])
FRAME = dict(scale=np.ones(3), rotation=np.eye(3), luminance_weights=BT709_LUMINANCE)
RINGS = len(SHADOW_DISTANCES)
#: The bins the shipped rings stand for: halfway between rings, the annulus [0.1, 3] at the ends.
EDGES = np.concatenate([[SHADOW_DISTANCES[0]], 0.5 * (np.array(SHADOW_DISTANCES[1:]) + SHADOW_DISTANCES[:-1]),
                        [SHADOW_DISTANCES[-1]]])
SUB_BINS = 64  #: dense distances per bin
DENSE_AZIMUTHS = 768  #: a multiple of every subset's azimuths
ALTERNATES = 32
SEED = 19
#: Stratified subsets of the dense grid, (distances per bin, azimuths); the last two are its halves and quarters.
SUBSETS = ((1, 12), (1, 24), (2, 24), (2, 48), (4, 48), (4, 96), (8, 96), (8, 192), (16, 192), (32, 384), (64, 384))
OFFSETS = 64  #: offsets (distance, azimuth) drawn per subset size, at most all there are
TOLERANCE = 0.10


def azimuths(count: int, phase: float = 0.5) -> np.ndarray:
    """``count`` azimuths ``2π(k + phase)/count``: :func:`ground_points`' at phase 0.5."""
    return 2.0 * math.pi * (np.arange(count) + phase) / count


def dense_distances() -> np.ndarray:
    """Midpoints of :data:`SUB_BINS` equal sub-bins of every bin, bin-major."""
    fractions = (np.arange(SUB_BINS) + 0.5) / SUB_BINS
    return (EDGES[:-1, None] + np.diff(EDGES)[:, None] * fractions[None, :]).ravel()


def dense_weights() -> dict[str, np.ndarray]:
    """Per dense ring: ``matched`` (each bin the same weight) and ``area`` (ρ dρ), each summing to 1."""
    area = dense_distances() * np.repeat(np.diff(EDGES) / SUB_BINS, SUB_BINS)
    count = RINGS * SUB_BINS
    return {"matched": np.full(count, 1.0 / count), "area": area / area.sum()}


def sources(directions: np.ndarray, energies: np.ndarray) -> tuple:
    """
    Point sources above the ground as ``(l_z, l_h, ψ, w)``: height and
    horizontal length of the direction, its azimuth in
    :func:`tangent_frame` of the up axis (the frame of :func:`ground_points`)
    and its luminance times ``up·l``.
    """
    frame = tangent_frame(UP)
    height = directions @ UP
    lit = height > 0.0
    directions, height = directions[lit], height[lit]
    horizontal = np.sqrt(np.maximum(0.0, 1.0 - height * height))
    azimuth = np.arctan2(directions @ frame[:, 1], directions @ frame[:, 0])
    return height, horizontal, azimuth, (energies[lit] @ BT709_LUMINANCE) * height


def ring_irradiance(rho: float, lit: tuple, count: int, phase: float = 0.5) -> np.ndarray:
    """
    The ground's shadowed luminance irradiance at distance ``rho`` and
    :func:`azimuths` ``(count, phase)``. The point ``p = ρ(cos φ x + sin φ y)``
    sees the unit sphere of centre ``up`` as a cone of axis ``a = (up − p)/D``,
    ``cos σ = ρ/D`` (``D² = 1 + ρ²``): the ray ``l`` meets it iff ``a·l > cos σ``,
    that is ``cos(φ − ψ + π) > (ρ − l_z)/(ρ l_h)`` — an interval of φ about
    ``ψ − π`` — the same test as :func:`environment_shadow`'s
    (``along > 0`` and a miss distance below 1). Each source's interval is
    added to a difference array over the ring's points.
    """
    height, horizontal, azimuth, weight = lit
    with np.errstate(divide="ignore", invalid="ignore"):
        threshold = (rho - height) / (rho * horizontal)
    # The zenith (l_h = 0) is hidden from the points under the sphere's top, ρ < 1.
    threshold = np.where(horizontal > 0, threshold, np.where(height > rho, -np.inf, np.inf))
    some = threshold < 1.0
    half = np.arccos(np.clip(threshold[some], -1.0, 1.0))
    middle, weight_some = azimuth[some] - math.pi, weight[some]
    step = 2.0 * math.pi / count
    first = np.ceil((middle - half) / step - phase).astype(np.int64)
    span = np.floor((middle + half) / step - phase).astype(np.int64) - first + 1
    whole = span >= count
    first = np.mod(first[~whole], count)
    ends = np.bincount(first, weight_some[~whole], 2 * count + 1) - \
        np.bincount(first + span[~whole], weight_some[~whole], 2 * count + 1)
    running = np.cumsum(ends)[: 2 * count]
    return weight.sum() - (running[:count] + running[count:] + weight_some[whole].sum())


def grid(distances, lit: tuple, count: int, phase: float = 0.5) -> np.ndarray:
    """:func:`ring_irradiance` at every distance: ``(len(distances), count)``."""
    return np.stack([ring_irradiance(rho, lit, count, phase) for rho in distances])


def alternates() -> list[tuple[np.ndarray, float]]:
    """:data:`ALTERNATES` 96-point sets ``(distances, phase)``: each ring drawn in its bin, the azimuths turned."""
    rng = np.random.default_rng(SEED)
    return [(EDGES[:-1] + np.diff(EDGES) * rng.random(RINGS), float(rng.random())) for _ in range(ALTERNATES)]


def point_sets(lit: tuple) -> dict:
    """Luminance irradiance of ``lit`` on every set but the shipped one."""
    return {"rings": grid(SHADOW_DISTANCES, lit, DENSE_AZIMUTHS),
            "dense": grid(dense_distances(), lit, DENSE_AZIMUTHS),
            "alt": [grid(rho, lit, SHADOW_AZIMUTHS, phase) for rho, phase in alternates()]}


def rel_rms(truth: np.ndarray, approximation: np.ndarray, weights: np.ndarray | None = None) -> float:
    """relRMS of luminances with per-point ``weights`` (None: equal, as :func:`irradiance_error`)."""
    truth, error = np.ravel(truth), np.ravel(approximation) - np.ravel(truth)
    weights = np.ones(len(truth)) if weights is None else np.ravel(weights)
    return float(math.sqrt((weights @ error**2) / (weights @ truth**2)))


def ring_error(truth: np.ndarray, approximation: np.ndarray) -> float:
    """Delta-method SE of the 96-point relRMS (luminances) with each ring (12 points) one draw."""
    error = ((approximation - truth) ** 2).reshape(RINGS, -1).sum(axis=1)
    squared = (truth**2).reshape(RINGS, -1).sum(axis=1)
    ratio = error.mean() / squared.mean()
    spread = np.std(error - ratio * squared, ddof=1) / math.sqrt(RINGS) / squared.mean()
    return float(spread / (2.0 * math.sqrt(ratio)))


def subset_ratios(truth: np.ndarray, approximation: np.ndarray, referee: float) -> dict:
    """For each of :data:`SUBSETS`: relRMS / ``referee`` of :data:`OFFSETS` stratified subsets of the dense grid."""
    truth = truth.reshape(RINGS, SUB_BINS, DENSE_AZIMUTHS)
    error = approximation.reshape(truth.shape) - truth
    rng = np.random.default_rng(SEED)
    ratios = {}
    for per_bin, count in SUBSETS:
        step, turn = SUB_BINS // per_bin, DENSE_AZIMUTHS // count
        every = [(o, q) for o in range(step) for q in range(turn)]
        chosen = [every[i] for i in sorted(rng.choice(len(every), min(OFFSETS, len(every)), replace=False))]
        values = [math.sqrt(np.sum(error[:, o::step, q::turn] ** 2) / np.sum(truth[:, o::step, q::turn] ** 2))
                  for o, q in chosen]
        ratios[(per_bin, count)] = np.array(values) / referee
    return ratios


def dome_truths(rgb: np.ndarray) -> dict:
    """The dome's truth on every point set, and the ring sums' check against :func:`environment_shadow`."""
    points, centre = ground_points(UP)
    shipped = environment_shadow(rgb, points, UP, centre, **FRAME)
    lit = sources(*dome_points(rgb, **FRAME, cells=SHADOW_CELLS))
    truths = {"96 rgb": shipped, "96": shipped @ BT709_LUMINANCE, **point_sets(lit)}
    rings = grid(SHADOW_DISTANCES, lit, SHADOW_AZIMUTHS).ravel()
    truths["check"] = float(np.abs(rings - truths["96"]).max() / truths["96"].max())
    return truths


def measure_rig(truths: dict, lights: list) -> dict:
    """Every number of one rig (see the module's docstring)."""
    points, centre = ground_points(UP)
    shipped = lights_shadow(lights, points, UP, centre)
    lit = sources(*light_points(lights))
    mine = point_sets(lit)
    rings = grid(SHADOW_DISTANCES, lit, SHADOW_AZIMUTHS).ravel()
    lum = shipped @ BT709_LUMINANCE
    weights = dense_weights()
    row = {"96": irradiance_error(truths["96 rgb"], shipped)["relRMS"],
           "rings": rel_rms(truths["rings"], mine["rings"]), "check": float(np.abs(rings - lum).max() / lum.max())}
    for name, ring_weights in weights.items():
        row[name] = rel_rms(truths["dense"], mine["dense"], np.repeat(ring_weights[:, None], DENSE_AZIMUTHS, axis=1))
    row["alt"] = np.array([rel_rms(t, a) for t, a in zip(truths["alt"], mine["alt"])])
    row["se pt"] = sampling_error(truths["96 rgb"], shipped, BT709_LUMINANCE, len(points))
    row["se az"] = sampling_error(truths["96 rgb"], shipped, BT709_LUMINANCE, SHADOW_AZIMUTHS)
    row["se ring"] = ring_error(truths["96"], lum)
    row["subsets"] = subset_ratios(truths["dense"], mine["dense"], row["matched"])
    return row


def measure_map(name: str, ns) -> tuple[dict, float]:
    """``{(method, n): row}`` of one map (each row with the shipped evaluator's relRMS) and the dome's check."""
    rgb = load_texture(MAPS[name]).rgb
    truths = dome_truths(rgb)
    evaluator = DomeReference(rgb, **FRAME, up=UP, effects=("shadow",))
    rows = {}
    for method in METHODS:
        for n in ns:
            lights = cut_environment(rgb, n, **({} if method == "default" else {"method": method})).lights
            row = measure_rig(truths, lights)
            row["evaluator"] = evaluator.evaluate(lights)["shadow"]["relRMS"]
            rows[(method, n)] = row
    return rows, truths["check"]


def constant_dome_check() -> float:
    """Largest ``|E − π(1 − 1/D³)|/π`` on the dense rings (8 azimuths each) under a constant 512×256 dome."""
    lit = sources(*dome_points(np.ones((256, 512, 3), np.float32), **FRAME, cells=SHADOW_CELLS))
    rho = dense_distances()
    closed = math.pi * (1.0 - (1.0 + rho**2) ** -1.5)
    return float(np.abs(grid(rho, lit, 8) - closed[:, None]).max() / math.pi)


def percent(value: float) -> str:
    return f"{100 * value:.3g}"


def table(results: dict) -> list[str]:
    """The per-rig Markdown table."""
    lines = ["| map | method | N | 96 (%) | evaluator (%) | matched (%) | 96/matched | alt/matched min–max | "
             "rings/matched | area (%) | 96/area | SE pt (%) | SE az (%) | SE ring (%) | in 2 SE (pt/az/ring) |",
             "|---|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|"]
    for name, (rows, _) in results.items():
        for (method, n), row in rows.items():
            alt, gap = row["alt"] / row["matched"], abs(row["96"] - row["matched"])
            inside = "/".join("y" if gap <= 2 * row[f"se {kind}"] else "**n**" for kind in ("pt", "az", "ring"))
            lines.append(
                f"| {name} | {method} | {n} | {percent(row['96'])} | {percent(row['evaluator'])} | "
                f"{percent(row['matched'])} | {row['96'] / row['matched']:.3f} | {alt.min():.2f}–{alt.max():.2f} | "
                f"{row['rings'] / row['matched']:.3f} | {percent(row['area'])} | {row['96'] / row['area']:.2f} | "
                f"{percent(row['se pt'])} | {percent(row['se az'])} | {percent(row['se ring'])} | {inside} |")
    return lines


def checks(results: dict, constant: float) -> list[str]:
    """The sums' own checks."""
    rows = [row for rows, _ in results.values() for row in rows.values()]
    evaluator = np.array([row["evaluator"] / row["96"] for row in rows])
    return [f"- Ring sums vs the shipped functions at the 96 points (largest difference over the largest value): "
            f"dome {max(check for _, check in results.values()):.1e}, lights {max(row['check'] for row in rows):.1e}; "
            f"under a constant dome (512×256) vs π(1 − 1/D³): {constant:.1e} of π.",
            f"- Shipped evaluator (certified truth, refined to a tenth of the error) / 96 points at every texel: "
            f"{evaluator.min():.4f}–{evaluator.max():.4f}."]


def summary(results: dict) -> list[str]:
    """The overall ranges and the SEs' coverage."""
    rows = [row for rows, _ in results.values() for row in rows.values()]
    ratio = np.array([row["96"] / row["matched"] for row in rows])
    alt = np.concatenate([row["alt"] / row["matched"] for row in rows])
    spread = np.array([np.std(row["alt"] / row["matched"], ddof=1) for row in rows])
    rings = np.array([row["rings"] / row["matched"] for row in rows])
    area = np.array([row["96"] / row["area"] for row in rows])
    lines = [f"- {len(rows)} rigs. 96 points / matched referee: {ratio.min():.3f}–{ratio.max():.3f} (median "
             f"{np.median(ratio):.3f}); within ±10 %: {np.sum(np.abs(ratio - 1) <= TOLERANCE)} of {len(rows)} rigs, "
             f"within ±5 %: {np.sum(np.abs(ratio - 1) <= 0.05)}.",
             f"- The {ALTERNATES} alternative 96-point sets of each rig / matched: {alt.min():.3f}–{alt.max():.3f} "
             f"(5–95 %: {np.percentile(alt, 5):.3f}–{np.percentile(alt, 95):.3f}); within ±10 %: "
             f"{np.mean(np.abs(alt - 1) <= TOLERANCE):.0%} of {len(alt)}; their SD per rig "
             f"{spread.min():.3f}–{spread.max():.3f} (median {np.median(spread):.3f}).",
             f"- The 8 shipped rings at {DENSE_AZIMUTHS} azimuths / matched: {rings.min():.3f}–{rings.max():.3f}.",
             f"- 96 points / area referee: {area.min():.2f}–{area.max():.2f} (another quantity, not noise)."]
    for name, (per_map, _) in results.items():
        mine = np.array([row["96"] / row["matched"] for row in per_map.values()])
        others = np.concatenate([row["alt"] / row["matched"] for row in per_map.values()])
        lines.append(f"- {name}: 96/matched {mine.min():.3f}–{mine.max():.3f}; alternative sets 5–95 % "
                     f"{np.percentile(others, 5):.3f}–{np.percentile(others, 95):.3f}, min–max "
                     f"{others.min():.3f}–{others.max():.3f}.")
    for kind in ("pt", "az", "ring"):
        calibration = np.array([row[f"se {kind}"] / np.std(row["alt"], ddof=1) for row in rows])
        z = np.array([abs(row["96"] - row["matched"]) / row[f"se {kind}"] for row in rows])
        share = np.array([row[f"se {kind}"] / row["96"] for row in rows])
        lines.append(f"- SE ({kind}): the matched referee within 2 SE of the 96-point number in {np.sum(z <= 2)} of "
                     f"{len(rows)} rigs (|96 − matched|/SE median {np.median(z):.2f}, largest {z.max():.1f}); "
                     f"SE/relRMS {share.min():.3f}–{share.max():.3f} (median {np.median(share):.3f}); SE / the SD of "
                     f"the alternative sets' relRMS {calibration.min():.2f}–{calibration.max():.2f} "
                     f"(median {np.median(calibration):.2f}).")
        alt_z = np.concatenate([np.abs(row["alt"] - row["matched"]) for row in rows]) / \
            np.repeat([row[f"se {kind}"] for row in rows], ALTERNATES)
        lines.append(f"  Against the alternative sets' spread: |alt − matched|/SE(shipped) ≤ 2 in "
                     f"{np.mean(alt_z <= 2):.0%} of {len(alt_z)}.")
    return lines


def subsets_table(results: dict) -> list[str]:
    """The subsets' spread against the matched referee, by size."""
    rows = [row for rows, _ in results.values() for row in rows.values()]
    lines = [f"Stratified subsets of the dense grid ({OFFSETS} offsets per size where there are as many; every rig): "
             "relRMS / matched referee.", "",
             "| distances per bin × azimuths | points | sets | 5–95 % | min–max | within ±10 % | "
             "worst rig: within ±10 % | worst rig: 5–95 % |", "|---|---:|---:|---|---|---:|---:|---|"]
    for per_bin, count in SUBSETS:
        per_rig = [row["subsets"][(per_bin, count)] for row in rows]
        values = np.concatenate(per_rig)
        shares = [np.mean(np.abs(r - 1) <= TOLERANCE) for r in per_rig]
        worst = per_rig[int(np.argmin(shares))]
        lines.append(f"| {per_bin} × {count} | {RINGS * per_bin * count} | {len(values)} | "
                     f"{np.percentile(values, 5):.3f}–{np.percentile(values, 95):.3f} | "
                     f"{values.min():.3f}–{values.max():.3f} | {np.mean(np.abs(values - 1) <= TOLERANCE):.0%} | "
                     f"{min(shares):.0%} | {np.percentile(worst, 5):.3f}–{np.percentile(worst, 95):.3f} |")
    lines += ["", "Share of each map's subsets (all its rigs) within ±10 % of the matched referee, by size:", "",
              "| map | " + " | ".join(str(RINGS * m * a) for m, a in SUBSETS) + " |",
              "|---|" + "---:|" * len(SUBSETS)]
    for name, (per_map, _) in results.items():
        shares = [np.mean(np.abs(np.concatenate([row["subsets"][size] for row in per_map.values()]) - 1) <= TOLERANCE)
                  for size in SUBSETS]
        lines.append(f"| {name} | " + " | ".join(f"{share:.0%}" for share in shares) + " |")
    return lines


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--samples", default=",".join(MAPS))
    parser.add_argument("--n", default=",".join(map(str, NS)))
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks/results/shadow_sampling.md")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    constant = constant_dome_check()
    results = {}
    for name in args.samples.split(","):
        results[name] = measure_map(name, [int(n) for n in args.n.split(",")])
        print(f"{name}: {time.perf_counter() - start:.0f} s", file=sys.stderr, flush=True)
    body = (checks(results, constant) + ["", *table(results), "", *summary(results), "", *subsets_table(results)])
    print("\n".join(body))
    given = sys.argv[1:] if argv is None else list(argv)
    command = " ".join(["python benchmarks/shadow_sampling.py", *given])
    header = ["# The shadow effect's sampling error (issue 19)", "",
              f"`{command}` — {datetime.date.today().isoformat()}, {time.perf_counter() - start:.0f} s "
              f"({', '.join(args.samples.split(','))}; N = {args.n}; {RINGS * SUB_BINS} × {DENSE_AZIMUTHS} "
              f"dense points, every texel).", "",
              "The shipped 96 points weight each ring equally: `matched` is the dense referee with that weighting "
              "(each ring's bin of the annulus [0.1, 3] one eighth, uniform within), `area` the ground's own "
              "(ρ dρ dφ); `alt`: other 96-point sets (azimuths turned, rings jittered in their bins); SE: the "
              "delta method on the 96 points, each point (`pt`), azimuth (`az`) or ring one draw. Lights alone "
              "(replace mode); rigs from `cut_environment`. See the script's docstring.", ""]
    args.out.write_text("\n".join(header + body) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

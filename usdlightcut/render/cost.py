"""
The render check's cost mode: what a rig costs the user, and what it buys
=========================================================================

:func:`render_cost` renders the stage lit by its dome at many samples (the
reference), then the dome itself and each rig at few, and compares every
image with the reference twice: **at equal samples per pixel** and **at
equal wall time** (each rig given the samples its renderer can afford in
the time the dome takes at that count).

-   **Bias and noise apart.** Each image is the mean of two renders of half
    the samples with different seeds; half their difference estimates its
    noise (:func:`usdlightcut.render.check.render_halves`), the reference's
    too. Against the reference, ``relRMSE² = bias² + noise² +
    referenceNoise²`` (luminance, over the pixels that see geometry, all
    relative to the reference's RMS): ``error = √(relRMSE² −
    referenceNoise²)`` is the image's own error, ``bias = √(relRMSE² −
    noise² − referenceNoise²)`` what more samples would not take away (0
    for the dome, up to the statistics of the estimate). ``biasFloor``
    is the smallest bias the run resolves: bias² at two standard errors
    of its estimate (the mean over the pixels of ``(y − y_ref)² − σ² −
    σ_ref²``); a bias below it is indistinguishable from none.
-   **Equal time.** Each scene's time per sample is measured on
    calibration renders of half the compared samples, as each image's two
    renders are (:data:`CALIBRATION_ROUNDS` rounds in alternating order,
    the fastest kept); a rig's samples at equal time are the dome's count
    times the dome's time per sample over the rig's, rounded to a count the
    ``multijitter`` sampler takes (:func:`multijitter_count`). Time is the
    process's CPU time (Mitsuba's threads are ours): on a dedicated machine
    it is the wall time times the threads, and unlike the wall time it
    does not change when other processes share the cores (on the shared
    2-core machine the wall time of one render varied by 2× under load,
    its CPU time by a few %). The report states the measured times, the
    counts used, and how long the renders at those counts took, CPU and
    wall. In ``llvm_ad_rgb`` (the all-lights integrator) a render first
    compiles kernels for its scene and sample count: that is done by one
    untimed render before each timed one, as a renderer compiles once.
-   **Two integrators** (:mod:`usdlightcut.render.cost_scenes`): every
    candidate under Mitsuba's stock ``path`` (``candidates``), and under
    the all-lights integrator (``allLights``: every DistantLight at every
    vertex, :mod:`usdlightcut.render.all_lights`), each compared at equal
    time with its own integrator's dome; the reference is the stock dome.
-   **What a rig is**, read from the composition
    (:attr:`usdlightcut.pipeline.ComposedRig.dome_mode`): ``replace``
    (distant lights alone), ``hybrid`` (the dome keeps only its specular:
    lights alone on these diffuse surfaces), ``residual`` (key lights and
    the dome on another texture, the rig layer's, at its emission), ``add``.
    A kept dome is sampled against the lights by its power
    (:func:`usdlightcut.render.check.rig_scene`).
-   **The report**: ``reference`` (``spp``, ``seconds``, ``noise``),
    ``spp`` and ``budgetCpuSeconds``, ``budgetSeconds`` (the dome's CPU
    and wall time at it), ``pixels``, and
    ``candidates``: for the dome and each rig its ``kind``, ``label``, ``integrator``,
    ``lights``, ``emitters``, ``domeTexture`` (the kept dome's),
    ``energyRatio``, ``cpuSecondsPerSpp`` (and its ``calibration``),
    ``equalSpp`` and ``equalTime`` (each ``spp``, ``cpuSeconds``, ``seconds``,
    ``relRMSE``, ``error``, ``bias``, ``biasFloor``, ``noise``,
    ``meanRatio``, ``meanRatioNoise``); ``allLights`` (``integrator``,
    ``variant``, ``budgetCpuSeconds``, ``budgetSeconds``, ``candidates``:
    the same rows under the all-lights integrator; None where its variant
    does not render) and ``notes`` (one line each: why not).
-   **Energy.** ``meanRatio`` (each image's mean over the reference's, with
    its noise ``meanRatioNoise``) and ``energyRatio`` (the light the rig's
    lights and kept dome carry over the dome's,
    :func:`usdlightcut.render.check.energy_ratio`): a residual rig's keys
    and residual must add up to the dome.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from time import perf_counter, process_time

import numpy as np

from usdlightcut.core.colour import BT709_LUMINANCE, encode_srgb
from usdlightcut.errors import BadInputError
from usdlightcut.pipeline import compose_rig
from usdlightcut.render.all_lights import ALL_LIGHTS, STOCK_PATH, using_variant
from usdlightcut.render.check import MAX_SPP, checked_request, render_halves
from usdlightcut.render.cost_scenes import INTEGRATORS, KIND_LABELS, VARIANTS, Candidate, cost_scenes
from usdlightcut.writers.files import save_bytes
from usdlightcut.writers.preview import preview_png, require_pillow

__all__ = ["render_cost", "multijitter_count", "CALIBRATION_ROUNDS", "KIND_LABELS", "INTEGRATORS"]

#: Calibration renders of each scene; the fastest of them is its time.
CALIBRATION_ROUNDS = 2

def multijitter_count(samples: float) -> int:
    """
    The sample count nearest ``samples`` that Mitsuba's ``multijitter``
    sampler renders as asked (a multiple of ⌊√n⌋; it rounds any other up).

    Examples
    --------
    >>> [multijitter_count(n) for n in (1, 10, 16, 32, 47.6, 1000)]
    [1, 9, 16, 30, 48, 992]
    """
    wanted = max(1, int(round(samples)))
    root = math.isqrt(wanted)
    takes = [n for n in range(max(1, wanted - root - 1), wanted + root + 2) if n % math.isqrt(n) == 0]
    return min(takes, key=lambda n: (abs(n - wanted), n))


def _checked_request(rigs, resolution: int, spp: int, reference_spp: int, images, force: bool,
                     integrators: tuple[str, ...]) -> None:
    """The rigs, then what :func:`usdlightcut.render.check.checked_request` checks, the reference's samples, the integrators."""
    if not set(integrators) <= set(INTEGRATORS):
        raise BadInputError(f"the cost mode's integrators are {', '.join(INTEGRATORS)}, got {', '.join(integrators)}")
    if not rigs:
        raise BadInputError("the cost mode compares rigs with the dome: name at least one rig layer")
    checked_request(resolution, (spp, reference_spp), images, force)
    if reference_spp < 4 * spp:
        raise BadInputError(f"the reference needs at least 4 times the samples compared ({4 * spp}), "
                            f"got --reference-spp {reference_spp}")


def render_cost(
    stage_path: str,
    rigs: list[str],
    *,
    dome: str | None = None,
    resolution: int = 64,
    spp: int = 64,
    reference_spp: int = 4096,
    calibration_spp: int | None = None,
    profile: str = "usd",
    images: str | None = None,
    force: bool = False,
    seed: int = 1,
    integrators: tuple[str, ...] = INTEGRATORS,
) -> dict:
    """
    The dome alone and each of ``rigs`` (rig layers composed over
    ``stage_path``), rendered at ``spp`` and at the dome's wall time for
    ``spp`` (CPU time), against the dome at ``reference_spp``.

    Parameters
    ----------
    resolution
        Image width and height in pixels.
    spp, reference_spp
        Samples per pixel of each compared image and of the reference (each
        two renders of half).
    calibration_spp
        Samples of each calibration render (default: as many as each of the
        two renders of an image at ``spp``, so that the per-render overhead
        is weighed as in them).
    profile
        Read the rigs and the dome as that renderer does.
    images
        Also write reference | dome | each rig at equal time to this PNG (a row per integrator).
    seed
        The first of the renders' seeds (each render its own).
    integrators
        ``path`` (Mitsuba's stock one, always: the reference is its dome),
        ``all-lights`` (:mod:`usdlightcut.render.all_lights`; left out,
        ``notes`` saying why, where its variant does not render).

    Returns
    -------
    dict
        The report (the module docstring's *report*): the reference, the
        budget, per candidate its scores at equal spp and equal time;
        ``allLights`` the same for that integrator (or None).

    Raises
    ------
    BadInputError
        No rigs, an unreadable one, Mitsuba missing, sizes out of range.
    """
    _checked_request(rigs, resolution, spp, reference_spp, images, force, integrators)
    start = perf_counter()
    composed = [compose_rig(stage_path, path, dome=dome, profile=profile) for path in rigs]
    half, reference_half = multijitter_count(spp / 2.0), multijitter_count(reference_spp / 2.0)
    scenes = cost_scenes(stage_path, composed, resolution, half, tuple(integrators))
    translate = perf_counter() - start
    reference, reference_seconds, score, compared = _measured(scenes, half, reference_half, calibration_spp, seed)
    report = {
        "stage": stage_path,
        "profile": composed[0].profile.name,
        "resolution": resolution,
        "pixels": int(scenes.mask.sum()),
        "reference": {"spp": 2 * reference_half, "seconds": round(reference_seconds, 3),
                      "noise": score.reference_noise, "integrator": STOCK_PATH},
        "spp": 2 * half,
        **_integrator_report(STOCK_PATH, compared[STOCK_PATH][0]),
        "allLights": _integrator_report(ALL_LIGHTS, compared[ALL_LIGHTS][0]) if ALL_LIGHTS in compared else None,
        "notes": scenes.notes, "skipped": scenes.skipped,
        "seconds": {"translate": round(translate, 3), "total": round(perf_counter() - start, 3)},
    }
    if images:
        _write_figure(images, [[reference, *images_of] for _, images_of in compared.values()], scenes.mask)
        report["images"] = images
    return report


def _measured(scenes, half: int, reference_half: int, calibration_spp: int | None, seed: int):
    """
    Every scene calibrated, the reference rendered (the stock dome's,
    whichever integrators are compared), each integrator's candidates
    compared with it: ``(reference, its seconds, the scorer, {integrator:
    (rows, images)})``.
    """
    for candidates in scenes.candidates.values():
        _calibrate(candidates, calibration_spp or half)
    seeds = iter(range(2 * seed, 2 * seed + (1 << 20), 2))  # each render pair its own two seeds
    with using_variant(VARIANTS[STOCK_PATH]):
        reference, reference_noise, reference_seconds = render_halves(
            scenes.candidates[STOCK_PATH][0].scene, _pair(next(seeds)), reference_half)
    score = _Scorer(reference, reference_noise, scenes.mask)
    compared = {name: _compared(candidates, half, seeds, score) for name, candidates in scenes.candidates.items()}
    return reference, reference_seconds, score, compared


def _integrator_report(name: str, rows: list[dict]) -> dict:
    """An integrator's part of the report: its variant, its dome's time at the compared samples, its rows."""
    return {"integrator": name, "variant": VARIANTS[name], "budgetSeconds": rows[0]["equalSpp"]["seconds"],
            "budgetCpuSeconds": rows[0]["equalSpp"]["cpuSeconds"], "candidates": rows}


def _pair(seed: int) -> tuple[int, int]:
    return seed, seed + 1


def _compared(candidates: list[Candidate], half: int, seeds, score: _Scorer) -> tuple[list[dict], list]:
    """
    Each candidate at ``half`` samples per render and at the dome's time
    for them (the dome, first, is its own equal-time row): the report's
    rows, and each one's image at equal time.
    """
    rows, images = [], []
    dome = candidates[0]
    for candidate in candidates:
        equal_spp, image = _render_at(candidate, half, next(seeds), score)
        equal_time = dict(equal_spp)
        if candidate is not dome:
            equal_time, image = _render_at(candidate, _equal_time_half(candidate, dome, half), next(seeds), score)
        images.append(image)
        rows.append(_row(candidate, equal_spp, equal_time))
    return rows, images


def _calibrate(candidates: list[Candidate], samples: int) -> None:
    """
    Each scene's CPU seconds per sample per pixel: the fastest of its
    calibration renders, in alternating order. In a JIT variant each scene
    is first rendered once untimed: that render compiles its kernels, which
    later renders (any seed or count) reuse, as a renderer compiles once.
    """
    samples = multijitter_count(samples)
    times = {id(candidate): [] for candidate in candidates}
    with using_variant(candidates[0].variant) as mi:
        for candidate in candidates if candidates[0].variant != VARIANTS[STOCK_PATH] else ():
            np.asarray(mi.render(candidate.scene, seed=1 << 25, spp=samples))
        for round_ in range(CALIBRATION_ROUNDS):
            for candidate in candidates if round_ % 2 == 0 else candidates[::-1]:
                start = process_time()
                # Read back: a JIT variant's render only records its kernel, run when the image is read.
                np.asarray(mi.render(candidate.scene, seed=1 << 24 | round_, spp=samples))
                times[id(candidate)].append(process_time() - start)
    for candidate in candidates:
        candidate.calibration = (samples, tuple(times[id(candidate)]))
        candidate.per_sample = min(times[id(candidate)]) / samples


def _equal_time_half(candidate: Candidate, dome: Candidate, half: int) -> int:
    """Samples of each half-render of ``candidate`` in the dome's time for ``half``."""
    ratio = dome.per_sample / candidate.per_sample if candidate.per_sample > 0 else 1.0
    return min(multijitter_count(half * ratio), MAX_SPP // 2)


@dataclass
class _Scorer:
    """An image against the reference: its error, bias and noise apart."""

    reference: np.ndarray
    reference_spread: np.ndarray  #: the reference's noise: half the difference of its two renders
    mask: np.ndarray

    def __post_init__(self):
        self.y_reference = self.reference[self.mask] @ BT709_LUMINANCE
        self.norm = float(np.sqrt(np.mean(self.y_reference**2)))
        if not self.norm > 0:
            raise BadInputError("the dome lights none of the geometry the camera sees: nothing to compare")
        self.n_reference = self.reference_spread[self.mask] @ BT709_LUMINANCE
        self.reference_noise = float(np.sqrt(np.mean(self.n_reference**2))) / self.norm

    def scored(self, image: np.ndarray, noise: np.ndarray) -> dict:
        y, n = image[self.mask] @ BT709_LUMINANCE, noise[self.mask] @ BT709_LUMINANCE
        relative = float(np.sqrt(np.mean((y - self.y_reference) ** 2))) / self.norm
        own = float(np.sqrt(np.mean(n**2))) / self.norm
        error_squared = relative**2 - self.reference_noise**2
        # bias² is the mean over the pixels of (y − y_ref)² − σ² − σ_ref²: its standard error, from theirs.
        terms = ((y - self.y_reference) ** 2 - n**2 - self.n_reference**2) / self.norm**2
        resolved = math.sqrt(2.0 * float(np.std(terms, ddof=1)) / math.sqrt(terms.size)) if terms.size > 1 else 0.0
        ratio = float(y.mean() / self.y_reference.mean())
        # The noise of a mean over independent pixels: √(Σ σ²)/P, each σ² estimated by its half difference².
        spread = math.hypot(float(np.sqrt(np.sum(n**2))) / n.size / abs(float(y.mean())),
                            float(np.sqrt(np.sum(self.n_reference**2))) / n.size / abs(float(self.y_reference.mean())))
        return {"relRMSE": relative, "error": math.sqrt(max(error_squared, 0.0)), "noise": own,
                "bias": math.sqrt(max(error_squared - own**2, 0.0)), "biasFloor": resolved, "meanRatio": ratio,
                "meanRatioNoise": abs(ratio) * spread}


def _render_at(candidate: Candidate, half: int, seed: int, score: _Scorer) -> tuple[dict, np.ndarray]:
    """``candidate`` rendered twice at ``half`` samples with seeds ``seed``, ``seed + 1``: its scores, its image."""
    with using_variant(candidate.variant) as mi:
        if candidate.variant != VARIANTS[STOCK_PATH]:  # untimed: compiles the kernels of this sample count
            np.asarray(mi.render(candidate.scene, seed=1 << 26, spp=half))
        cpu = process_time()
        image, noise, seconds = render_halves(candidate.scene, (seed, seed + 1), half)
        cpu = process_time() - cpu
    used = int(candidate.scene.sensors()[0].sampler().sample_count())  # what Mitsuba rendered
    return {"spp": 2 * used, "seconds": round(seconds, 3), "cpuSeconds": round(cpu, 3),
            **score.scored(image, noise)}, image


def _row(candidate: Candidate, equal_spp: dict, equal_time: dict) -> dict:
    samples, times = candidate.calibration
    return {
        "kind": candidate.kind,
        "label": candidate.label,
        "integrator": candidate.integrator,
        "rig": candidate.rig,
        "lights": candidate.lights,
        "emitters": candidate.emitters,
        "domeTexture": candidate.kept["domeTexture"],
        "energyRatio": candidate.kept["energyRatio"],
        "cpuSecondsPerSpp": candidate.per_sample,
        "calibration": {"spp": samples, "cpuSeconds": [round(t, 4) for t in times]},
        "equalSpp": equal_spp,
        "equalTime": equal_time,
    }


def _write_figure(path: str, rows: list[list[np.ndarray]], mask: np.ndarray) -> None:
    """
    Reference | dome | each rig at equal time, side by side at the
    reference's exposure, one row per integrator, as an 8-bit PNG.
    """
    image_module = require_pillow()[0]
    exposure = 0.5 / max(float(np.mean(rows[0][0][mask] @ BT709_LUMINANCE)), 1e-12)
    gap = np.ones((rows[0][0].shape[0], 2, 3))
    lines = []
    for images in rows:
        panels = [part for image in images for part in (encode_srgb(image * exposure), gap)][:-1]
        lines += [np.concatenate(panels, axis=1), np.ones((2, sum(p.shape[1] for p in panels), 3))]
    picture = np.concatenate(lines[:-1], axis=0)
    save_bytes(preview_png(image_module.fromarray((picture * 255.0 + 0.5).astype(np.uint8), "RGB")), path)

"""
The smallest N that meets the tolerance
=======================================

-   :func:`smallest_n`: the first N of a ladder whose rig meets the
    tolerance on the planned effects.
-   :func:`effect_errors`: one number per effect from an evaluator report.
-   :func:`choose_n`: ``-n auto`` for a conversion: the dome's truth once,
    one refined cut, the ladder walked.

This module knows nothing of USD.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from time import perf_counter
from typing import Callable

import numpy as np

from usdlightcut.budget.plan import Plan
from usdlightcut.core.sampling import SummedAreaTable, refinable_sampler
from usdlightcut.evaluation import GLOSSY_ROUGHNESS, DomeReference
from usdlightcut.progress import Progress

__all__ = ["AUTO_LADDER", "DEFAULT_MAX_N", "MAX_AUTO_N", "Step", "effect_errors", "smallest_n", "choose_n"]

#: The N tried by ``-n auto``, in order: powers of two and the halves between.
AUTO_LADDER = (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512, 768, 1024,
               1536, 2048, 3072, 4096)

#: ``--max-n``: the default, and the most it may be (each N tried is fitted).
DEFAULT_MAX_N = 1024
MAX_AUTO_N = 4096

#: The budget's diffuse and glossy truths have a quarter of the evaluator's
#: blocks: 4× faster, about 2× its aggregation error (1e-4 to 8e-4 on the
#: samples, against tolerances of 0.5 % and up), which the search adds to
#: every error. The shadow truth is cheap and its error first order: all
#: of its blocks (single texels up to 1024×512).
BUDGET_BLOCKS = {"diffuse": 0.25, "glossy": 0.25, "shadow": 1.0}


def effect_errors(report: dict, plan: Plan) -> dict[str, float]:
    """
    relRMS per simulated effect of an evaluator report
    (:meth:`usdlightcut.evaluation.DomeReference.evaluate`): ``diffuse``,
    ``glossy r=<roughness>`` for each roughness, ``shadow``.
    """
    errors = {}
    if "diffuse" in plan.effects:
        errors["diffuse"] = report["diffuse"]["relRMS"]
    if "glossy" in plan.effects:
        for roughness, alpha in zip(plan.glossy_roughness, plan.glossy_alpha):
            errors[f"glossy r={roughness:g}"] = report["glossy"][f"{alpha:g}"]["relRMS"]
    if "shadow" in plan.effects:
        errors["shadow"] = report["shadow"]["relRMS"]
    return errors


@dataclass
class Step:
    """
    One N tried: its errors per effect, the largest error plus the
    evaluator's own (``bound``, what the tolerance is compared with), and
    the seconds it took (cut, fit, evaluation).
    """

    n: int
    errors: dict[str, float]
    bound: float
    seconds: float
    result: object = field(default=None, repr=False)


def smallest_n(
    measure: Callable[[int], tuple[dict[str, float], object]],
    tolerance: float,
    ladder: tuple[int, ...] = AUTO_LADDER,
    *,
    margins: dict[str, float] | None = None,
    on_step: Callable[[Step], None] | None = None,
) -> tuple[Step, list[Step], bool]:
    """
    Walk ``ladder`` upwards; ``measure(n)`` gives the rig's errors per
    effect and the rig itself. Stops at the first N whose every error, plus
    the evaluator's own error on that effect (``margins``, by the effect's
    first word: ``diffuse``, ``glossy``, ``shadow``), is at most
    ``tolerance``: the rig meets it whatever the truth's aggregation left.

    Returns
    -------
    tuple
        ``(chosen, steps, met)``: the chosen step (when none meets the
        tolerance, ``met`` False, the one of the smallest bound), and every
        step tried.

    Examples
    --------
    >>> errors = {1: 0.3, 2: 0.08, 3: 0.09, 4: 0.01, 6: 0.004}
    >>> chosen, steps, met = smallest_n(lambda n: ({"diffuse": errors[n]}, None), 0.05, (1, 2, 3, 4, 6))
    >>> chosen.n, [step.n for step in steps], met
    (4, [1, 2, 3, 4], True)
    >>> smallest_n(lambda n: ({"diffuse": errors[n]}, None), 0.001, (1, 2, 3, 4, 6))[0].n
    6
    >>> smallest_n(lambda n: ({"diffuse": errors[n]}, None), 0.05, (1, 2, 3, 4, 6), margins={"diffuse": 0.045})[0].n
    6
    """
    margins = margins or {}
    steps: list[Step] = []
    for n in ladder:
        start = perf_counter()
        errors, result = measure(n)
        bound = max((error + margins.get(effect.split(" ")[0], 0.0) for effect, error in errors.items()), default=0.0)
        step = Step(n, errors, bound, perf_counter() - start, result)
        steps.append(step)
        if on_step:
            on_step(step)
        if step.bound <= tolerance:
            return step, steps, True
    best = min(steps, key=lambda step: (step.bound, step.n))
    return best, steps, False


def choose_n(
    rgb: np.ndarray,
    cut_at: Callable,
    plan: Plan,
    *,
    table: SummedAreaTable,
    sampler: str,
    scale: np.ndarray,
    rotation: np.ndarray,
    luminance_weights: np.ndarray,
    up: np.ndarray,
    tolerance: float,
    max_n: int,
    progress: Progress | None = None,
) -> tuple[object, dict, dict[str, float]]:
    """
    ``-n auto``: the first N of :data:`AUTO_LADDER` (up to ``max_n``) whose
    rig meets ``tolerance`` on the effects of ``plan``, refining one cut of
    ``sampler`` over ``table`` and against one computation of the dome's
    truth. ``cut_at(n, regions=…, fit_targets=…)`` makes the rig of N
    regions (:func:`usdlightcut.core.cut.cut_environment` with the
    conversion's options).

    Returns
    -------
    tuple
        ``(cut, budget, timings)``: the chosen rig's
        :class:`usdlightcut.core.cut.CutResult`, the budget's report
        (tolerance, steps tried, the chosen rig's errors, the evaluator's
        own error) and the seconds of each part.
    """
    progress = progress or Progress(enabled=False)
    timings = {}
    reference = None
    if plan.effects:
        start = perf_counter()
        with progress.step(f"the dome's truth for {', '.join(plan.effects)}"):
            reference = DomeReference(
                rgb, scale=scale, rotation=rotation, luminance_weights=luminance_weights, up=up,
                effects=plan.effects, glossy_alpha=plan.glossy_alpha or GLOSSY_ROUGHNESS, blocks=BUDGET_BLOCKS,
            )
        timings["dome truth"] = perf_counter() - start
    # The truth's block size is an angle (a fixed count of blocks), the same
    # on a 1K map as on a 16K one: so is its error, added to every effect's.
    margins = {} if reference is None else {
        effect: value["quarterBlocksChange"] for effect, value in reference.aggregation.items()}
    ladder = tuple(count for count in AUTO_LADDER if count < max_n) + (int(max_n),)
    refined = refinable_sampler(table, sampler)
    evaluation = [0.0]
    targets: dict = {}

    def measure(count: int):
        cut = cut_at(count, regions=refined.regions(count), fit_targets=targets)
        if reference is None:  # nothing the lights carry is seen: any N is exact
            return {}, cut
        start = perf_counter()
        errors = effect_errors(reference.evaluate(cut.lights), plan)
        evaluation[0] += perf_counter() - start
        return errors, cut

    with progress.step(f"choosing N for {100 * tolerance:g}%"):
        # Conservative: what the truth itself may be off by counts against the rig.
        chosen, steps, met = smallest_n(measure, tolerance, ladder, margins=margins)
    searched = sum(step.seconds for step in steps)
    timings["cut and fit (every N tried)"] = searched - evaluation[0]
    timings["evaluation (every N tried)"] = evaluation[0]
    budget = {
        "tolerance": tolerance,
        "maxN": int(max_n),
        "met": met,
        "n": chosen.n,
        "errors": dict(chosen.errors),
        "steps": [{"n": step.n, "errors": dict(step.errors), "seconds": round(step.seconds, 6)} for step in steps],
        "evaluatorError": margins,
    }
    return chosen.result, budget, timings

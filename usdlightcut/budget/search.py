"""
The smallest N that meets the tolerance
=======================================

-   :func:`smallest_n`, :func:`bracketed_n` (from
    :mod:`usdlightcut.budget.ladder`): the first N of a ladder whose rig
    meets the tolerance, walking it or bracketing it (what ``-n auto`` uses).
-   :func:`effect_errors`: one number per effect from an evaluator report.
-   :func:`choose_n`: ``-n auto`` for a conversion: the dome's truth once
    (certified to a tenth of the tolerance), refined cuts, the ladder
    bracketed.

This module knows nothing of USD.
"""

from __future__ import annotations

import json
from time import perf_counter
from typing import Callable

import numpy as np
from threadpoolctl import threadpool_limits

from usdlightcut.budget.ladder import AUTO_LADDER, Step, bracketed_n, error_bound, first_rung, smallest_n
from usdlightcut.budget.plan import Plan
from usdlightcut.core.background import Background
from usdlightcut.core.sampling import SummedAreaTable, refinable_sampler
from usdlightcut.evaluation import GLOSSY_ROUGHNESS, DomeReference
from usdlightcut.progress import Progress

__all__ = ["AUTO_LADDER", "DEFAULT_MAX_N", "MAX_AUTO_N", "Step", "effect_errors", "smallest_n", "choose_n",
           "budget_truth", "truth_error", "error_bound", "effect_sampling_errors"]

#: ``--max-n``: the default, and the most it may be (each N tried is fitted).
DEFAULT_MAX_N = 1024
MAX_AUTO_N = 4096

#: The budget's glossy truth has a quarter of the evaluator's blocks: 4×
#: faster, about 2× its aggregation error (estimated; 1e-4 to 8e-4 on the
#: samples, against tolerances of 0.5 % and up), which the search adds to
#: every error. The diffuse and shadow truths are certified instead, to
#: :data:`TRUTH_SHARE` of the tolerance.
BUDGET_BLOCKS = {"glossy": 0.25}

#: The share of the tolerance the certified truths may be off by: a tenth,
#: so that what the truth leaves cannot move the decision much.
TRUTH_SHARE = 0.1


def truth_error(aggregation: dict) -> float:
    """
    What a truth may be off by, relative: its certified ``bound`` where it
    has one, else its estimate (``quarterBlocksChange``).
    """
    return aggregation["bound"] if aggregation.get("certified") else aggregation["quarterBlocksChange"]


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


def effect_sampling_errors(report: dict, plan: Plan) -> dict[str, float]:
    """
    The sampling error of each relRMS of :func:`effect_errors` that the
    evaluator estimates from a sample of configurations (``glossy r=…``:
    normals × views, its ``samplingError``); none for the others.
    """
    if "glossy" not in plan.effects:
        return {}
    return {f"glossy r={roughness:g}": report["glossy"][f"{alpha:g}"].get("samplingError", 0.0)
            for roughness, alpha in zip(plan.glossy_roughness, plan.glossy_alpha)}


def _rounded(values) -> list[float]:
    """Numbers of a cache key: 12 significant digits, so that recomputing them gives the same key."""
    return [float(f"{float(v):.12g}") + 0.0 for v in np.asarray(values, np.float64).ravel()]


def budget_truth(rgb, plan: Plan, tolerance: float, cache, key: dict | None, progress: Progress, energy,
                 **dome) -> tuple[DomeReference | None, str]:
    """
    The dome's truth for the effects of ``plan``, from ``cache`` when it holds it; and "hit", "miss" or "off".
    ``energy``: the dome's ``∫ Y dω``, or a function giving it when first needed
    (:class:`~usdlightcut.evaluation.DomeReference`'s ``energy``).
    """
    if not plan.effects:
        return None, "off"
    options = dict(effects=plan.effects, glossy_alpha=plan.glossy_alpha or GLOSSY_ROUGHNESS, blocks=BUDGET_BLOCKS,
                   accuracy=TRUTH_SHARE * tolerance, tighten=None)
    entry = None if key is None or cache is None else {
        **key, "effects": list(plan.effects), "alpha": _rounded(options["glossy_alpha"]), "blocks": BUDGET_BLOCKS,
        "accuracy": _rounded([options["accuracy"]]), "up": _rounded(dome["up"]), "size": list(rgb.shape),
        **{name: _rounded(dome[name]) for name in ("scale", "rotation", "luminance_weights")},
    }
    restored = DomeReference.restored(rgb, cache.get("truth", entry) if entry is not None else None, **dome,
                                      **options)
    if restored is not None:
        return restored, "hit"
    with progress.step(f"the dome's truth for {', '.join(plan.effects)}"):
        reference = DomeReference(rgb, **dome, **options, energy=energy)
    if entry is not None:
        cache.put("truth", entry, reference.saved())
    return reference, "off" if entry is None else "miss"


# One BLAS thread for the whole search (the truth's thread and the rigs'): see core.cut.cut_environment.
@threadpool_limits.wrap(limits=1, user_api="blas")
def choose_n(
    rgb,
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
    cache=None,
    key: dict | None = None,
    keep: dict | None = None,
) -> tuple[object, dict, dict[str, float]]:
    """
    ``-n auto``: the smallest N of :data:`AUTO_LADDER` (up to ``max_n``)
    whose rig meets ``tolerance`` on the effects of ``plan`` (bracketed:
    :func:`bracketed_n`), cutting by ``sampler`` over ``table``, against
    one computation of the dome's truth. ``cut_at(n, regions=…,
    fit_targets=…)`` makes the rig of N regions
    (:func:`usdlightcut.core.cut.cut_environment` with the conversion's
    options). ``rgb``: the ``(H, W, 3)`` map, or what holds it as
    ``.rgb`` with its ``.shape`` ``(H, W)`` (a
    :class:`~usdlightcut.texture.DeferredTexture`), read only when the
    choice is not in the cache.

    With a ``cache`` (:class:`usdlightcut.cache.ArrayCache`) and the
    ``key`` of everything the rig is made from besides this call's own
    arguments (the texture's bytes, the dome, the cut's options, the code),
    the truth and the choice are kept for the next run: a run that finds
    the choice cuts only the chosen N; one that finds the truth only
    searches. ``keep``: a dict that gets the truth the search used
    (``"reference"``), for another rig measured against the same.
    The truth is computed beside the first rig (:func:`_truth_beside_first_rig`):
    ``timings["dome truth"]`` is what the conversion waited, ``truthSeconds`` what it took.

    Returns
    -------
    tuple
        ``(cut, budget, timings)``: the chosen rig's
        :class:`usdlightcut.core.cut.CutResult`, the budget's report
        (tolerance, steps tried, the chosen rig's errors, the evaluator's
        own error, what the cache gave) and the seconds of each part.
    """
    progress = progress or Progress(enabled=False)
    timings: dict[str, float] = {}
    dome = dict(scale=scale, rotation=rotation, luminance_weights=luminance_weights, up=up)
    choice_key = None if key is None or cache is None else _choice_key(key, plan, tolerance, max_n, sampler, rgb, dome)
    found = cache.get("choice", choice_key) if choice_key is not None else None
    if found is not None:
        start = perf_counter()
        budget = json.loads(bytes(found["budget"]).decode())
        result = cut_at(budget["n"])
        timings["cut and fit (the cached choice)"] = perf_counter() - start
        return result, {**budget, "cache": "choice"}, timings
    rgb = rgb if isinstance(rgb, np.ndarray) else rgb.rgb  # the truth reads the texels
    ladder = tuple(count for count in AUTO_LADDER if count < max_n) + (int(max_n),)
    search = _Search(cut_at, table, sampler)
    (reference, truth_cache), truth_seconds, waited = _truth_beside_first_rig(
        search, ladder[first_rung(ladder)], rgb, plan, tolerance, cache, key, progress, dome)
    if reference is not None:
        # The time the conversion waited for it (steps add up to the wall time); its own, in the report.
        timings["dome truth"] = waited
    if keep is not None:
        keep["reference"] = reference
    margins = {} if reference is None else {effect: truth_error(value) for effect, value in reference.aggregation.items()}
    result, budget = _searched(search, plan, reference, margins, ladder=ladder, tolerance=tolerance, max_n=max_n,
                               progress=progress, timings=timings)
    if reference is not None:
        budget["truthSeconds"] = round(truth_seconds, 6)
    if choice_key is not None:
        cache.put("choice", choice_key, {"budget": np.frombuffer(json.dumps(budget, sort_keys=True).encode(), np.uint8)})
    return result, {**budget, "cache": {"hit": "truth", "miss": "none", "off": "none"}[truth_cache]}, timings


def _choice_key(key: dict, plan: Plan, tolerance: float, max_n: int, sampler: str, rgb, dome: dict) -> dict:
    """What the budget's choice is kept in the dome cache by (``rgb``: the map, or what holds it, as :func:`choose_n`)."""
    size = list(rgb.shape) if isinstance(rgb, np.ndarray) else [*rgb.shape, 3]
    return {**key, "plan": plan.signature(), "tolerance": _rounded([tolerance]), "maxN": int(max_n),
            "sampler": sampler, "size": size, "effects": list(plan.effects),
            "alpha": _rounded(plan.glossy_alpha or ()), **{name: _rounded(value) for name, value in dome.items()}}


def _truth_beside_first_rig(search, first: int, rgb, plan: Plan, tolerance: float, cache, key, progress: Progress,
                            dome: dict) -> tuple[tuple, float, float]:
    """
    :func:`budget_truth` and the rig of the first N tried (which needs no
    truth) at once: on a second core the rig costs no time. Both are what
    they are alone (each its own sums, in its own order). Returns the truth
    and its cache state, the seconds it took and those the rig waited for it.
    """
    # The truths need not wait for the energy table (the first rig makes it): only measuring a rig reads its total.
    def energy() -> float:
        return search.table.total

    with progress.step(f"the dome's truth for {', '.join(plan.effects) or 'nothing seen'}, and {first} lights"):
        pending = Background(budget_truth, rgb, plan, tolerance, cache, key, Progress(enabled=False),
                              energy=energy, **dome)
        search.cut(first, ahead=True)
        start = perf_counter()
        truth, seconds = pending.result()
    return truth, seconds, perf_counter() - start



class _Search:
    """
    The rigs of the N a search tries: one cut refined upwards (a new one when
    the bracket closes from above: a cut refines only upwards, and a new one
    is cheap), the fit's targets shared, each rig made once.
    """

    def __init__(self, cut_at: Callable, table: SummedAreaTable, sampler: str):
        self.cut_at, self.table, self.sampler = cut_at, table, sampler
        self.refined, self.most = refinable_sampler(table, sampler), 0
        self.targets: dict = {}
        self.made: dict[int, object] = {}
        self.seconds = 0.0  # making the rigs
        self.ahead: dict[int, float] = {}  # the seconds of rigs made before the search asked for them

    def cut(self, count: int, *, ahead: bool = False):
        if count not in self.made:
            start = perf_counter()
            if count < self.most:
                self.refined = refinable_sampler(self.table, self.sampler)
            self.most = count
            self.made[count] = self.cut_at(count, regions=self.refined.regions(count), fit_targets=self.targets)
            self.seconds += perf_counter() - start
            if ahead:
                self.ahead[count] = perf_counter() - start
        return self.made[count]


def _searched(search: _Search, plan: Plan, reference, margins: dict, *, ladder: tuple[int, ...], tolerance: float,
              max_n: int, progress: Progress, timings: dict) -> tuple[object, dict]:
    """The bracketed search of :func:`choose_n` against ``reference``, and the budget's report."""
    evaluation = [0.0]

    def measure(count: int):
        cut = search.cut(count)
        if reference is None:  # nothing the lights carry is seen: any N is exact
            return {}, cut
        start = perf_counter()
        report = reference.evaluate(cut.lights)
        evaluation[0] += perf_counter() - start
        return effect_errors(report, plan), cut, effect_sampling_errors(report, plan)

    with progress.step(f"choosing N for {100 * tolerance:g}%"):
        # Conservative: what the truth itself may be off by counts against the rig.
        chosen, steps, met = bracketed_n(measure, tolerance, ladder, margins=margins)
    timings["cut and fit (every N tried)"] = search.seconds
    timings["evaluation (every N tried)"] = evaluation[0]
    budget = {
        "tolerance": tolerance,
        "maxN": int(max_n),
        "met": met,
        "n": chosen.n,
        "errors": dict(chosen.errors),
        "bound": chosen.bound,
        "steps": [{"n": step.n, "errors": dict(step.errors),
                   "seconds": round(step.seconds + search.ahead.get(step.n, 0.0), 6)} for step in steps],
        "evaluatorError": margins,
    }
    if chosen.sampling:
        budget["samplingErrors"] = dict(chosen.sampling)
    return chosen.result, budget

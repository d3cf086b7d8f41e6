"""
The first N of a ladder whose rig meets a tolerance
===================================================

-   :data:`AUTO_LADDER`: the N ``-n auto`` may choose.
-   :class:`Step`: one N tried, its errors and their bound
    (:func:`error_bound`).
-   :func:`smallest_n`: the first N that meets the tolerance, walking the
    ladder.
-   :func:`bracketed_n`: the same N, bracketed with fewer rigs by a power
    law of how the error falls with N (what ``-n auto`` uses).

What a rig of N is, and how its errors are measured, is the caller's
``measure(n)``; this module knows nothing of the evaluator or of USD.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from time import perf_counter
from typing import Callable

__all__ = ["AUTO_LADDER", "FIRST_N", "SLOPE_RANGE", "LONGEST_JUMP", "Step", "error_bound", "smallest_n",
           "first_rung", "bracketed_n"]

#: The N tried by ``-n auto``, in order: powers of two and the halves between.
AUTO_LADDER = (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512, 768, 1024,
               1536, 2048, 3072, 4096)


@dataclass
class Step:
    """
    One N tried: its errors per effect, the largest error plus the
    evaluator's own (``bound``, what the tolerance is compared with), and
    the seconds it took (cut, fit, evaluation); ``sampling``: the errors'
    own sampling errors, where the measurement states one (glossy).
    """

    n: int
    errors: dict[str, float]
    bound: float
    seconds: float
    result: object = field(default=None, repr=False)
    sampling: dict[str, float] = field(default_factory=dict)


def error_bound(errors: dict[str, float], margins: dict[str, float], sampling: dict[str, float] | None = None) -> float:
    """
    The largest error plus what the truth may be off by (``margins``, by the
    effect's first word), since a truth off by β (relative) moves a relRMS r
    by at most β·(1 + r); plus, where the error is an estimate from a sample
    of configurations (glossy: normals × views), its own sampling error
    (``sampling``, by effect), so that no N is taken inside the noise.

    >>> error_bound({"diffuse": 0.01, "glossy r=0.5": 0.02}, {"glossy": 0.001})
    0.02102
    >>> round(error_bound({"diffuse": 0.01, "glossy r=0.5": 0.02}, {"glossy": 0.001}, {"glossy r=0.5": 0.003}), 6)
    0.02402
    """
    sampling = sampling or {}
    return max((error + margins.get(effect.split(" ")[0], 0.0) * (1.0 + error) + sampling.get(effect, 0.0)
                for effect, error in errors.items()), default=0.0)


def _measured_step(measure: Callable, n: int, margins: dict[str, float]) -> Step:
    """
    The :class:`Step` of ``measure(n)`` (``(errors, result)``, or ``(errors,
    result, sampling errors)``), bounded by :func:`error_bound`.
    """
    start = perf_counter()
    errors, result, *rest = measure(n)
    sampling = rest[0] if rest else {}
    return Step(n, errors, error_bound(errors, margins, sampling), perf_counter() - start, result, sampling)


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
        step = _measured_step(measure, n, margins)
        steps.append(step)
        if on_step:
            on_step(step)
        if step.bound <= tolerance:
            return step, steps, True
    best = min(steps, key=lambda step: (step.bound, step.n))
    return best, steps, False


#: The first N the search tries (a rig of a few lights is cheap to fit).
FIRST_N = 4

#: How steeply the error may be taken to fall with N (``bound ∝ N^(−p)``)
#: when the search predicts where it meets the tolerance: the least-squares
#: slope of the N tried so far, held within these. Measured on the samples
#: (the curves of ``tests/test_budget.py``), by least squares from N = 4 to
#: the N chosen: 0.47 (turntable) and 0.5 (studio), whose errors fall
#: unevenly, to 1.03 (product shot). A steeper slope aims a jump at a
#: smaller N: at least 0.7, so that a slow or uneven fall lands a jump short
#: of the crossing rather than past it; at most 1, so that a steep step
#: between two close N does not make the search crawl.
SLOPE_RANGE = (0.7, 1.0)

#: A jump at most multiplies the largest N tried by this.
LONGEST_JUMP = 8


def _slope(steps: list[Step]) -> float:
    """
    The least-squares slope p of ``log bound = c − p log N`` over ``steps``
    (finite, positive bounds), within :data:`SLOPE_RANGE`; its upper end
    when there is no line.
    """
    points = [(math.log(step.n), math.log(step.bound)) for step in steps if 0 < step.bound < math.inf]
    if len({x for x, _ in points}) < 2:
        return SLOPE_RANGE[1]
    mean_x = sum(x for x, _ in points) / len(points)
    mean_y = sum(y for _, y in points) / len(points)
    slope = -sum((x - mean_x) * (y - mean_y) for x, y in points) / sum((x - mean_x) ** 2 for x, _ in points)
    return min(max(slope, SLOPE_RANGE[0]), SLOPE_RANGE[1])


def _jump(steps: list[Step], ladder: tuple[int, ...], top: int, tolerance: float) -> int:
    """
    The ladder index to try next, above ``top`` (the largest tried, which
    missed): the largest rung at or below where the power law through the
    steps so far, from the last one, meets ``tolerance``; the next rung when
    that is not above ``top``.
    """
    last = steps[-1]
    if not 0 < last.bound < math.inf:
        return top + 1
    target = min(last.n * (last.bound / tolerance) ** (1.0 / _slope(steps)), LONGEST_JUMP * last.n)
    return max((index for index in range(top + 1, len(ladder)) if ladder[index] <= target), default=top + 1)


def first_rung(ladder: tuple[int, ...], first: int = FIRST_N) -> int:
    """
    The index of the rung :func:`bracketed_n` tries first: ``first``, or the
    next above it, or the top one.

    >>> first_rung((1, 2, 3, 4, 6)), first_rung((1, 2, 3))
    (3, 2)
    """
    return next((i for i, n in enumerate(ladder) if n >= first), len(ladder) - 1)


def bracketed_n(
    measure: Callable[[int], tuple[dict[str, float], object]],
    tolerance: float,
    ladder: tuple[int, ...] = AUTO_LADDER,
    *,
    margins: dict[str, float] | None = None,
    first: int = FIRST_N,
) -> tuple[Step, list[Step], bool]:
    """
    The smallest N of ``ladder`` that meets ``tolerance`` as the walk of
    :func:`smallest_n` finds it, bracketed with fewer rigs: ``first``
    (down the ladder while it meets the tolerance), then the rung above it,
    then jumps: to the largest rung at or below where a power law fitted to
    the N tried so far (``bound ∝ N^(−p)``, p by least squares within
    :data:`SLOPE_RANGE`) meets the tolerance, until one meets it; then down
    the rungs skipped below it while they meet it too.

    So the chosen N meets the tolerance, the rung below it was tried and
    misses it, and so did every N tried below it. A rig's error does not
    fall strictly with N (on courtyard the shadow meets 2 % at N = 96 and
    misses it at 128 and 256): a jump that passed over the first N that
    meets it and landed on one that misses would go on up, so the slope is
    held at least 0.7 (:data:`SLOPE_RANGE`), which aims a jump short of the
    crossing where the errors fall slowly; the two first rungs are tried in
    turn because small rigs are cheap and their errors the most irregular
    (studio meets 5 % at N = 6 and misses it at 8, 12 and 16).

    Returns
    -------
    tuple
        ``(chosen, steps, met)``, the steps in the order tried; when no N
        meets the tolerance, the step of the smallest bound.

    Examples
    --------
    >>> errors = {1: 0.5, 2: 0.35, 3: 0.3, 4: 0.25, 6: 0.17, 8: 0.12, 12: 0.08, 16: 0.06, 24: 0.04, 32: 0.03,
    ...           48: 0.02, 64: 0.015}
    >>> chosen, steps, met = bracketed_n(lambda n: ({"diffuse": errors[n]}, None), 0.025, tuple(errors))
    >>> chosen.n, [step.n for step in steps], met
    (48, [4, 6, 32, 48], True)
    >>> smallest_n(lambda n: ({"diffuse": errors[n]}, None), 0.025, tuple(errors))[0].n
    48
    >>> [step.n for step in bracketed_n(lambda n: ({"diffuse": errors[n]}, None), 0.05, tuple(errors))[1]]
    [4, 6, 16, 24]
    >>> [step.n for step in bracketed_n(lambda n: ({"diffuse": errors[n]}, None), 0.3, tuple(errors))[1]]
    [4, 3, 2]
    """
    margins = margins or {}
    steps: list[Step] = []

    def at(index: int) -> Step:
        steps.append(_measured_step(measure, ladder[index], margins))
        return steps[-1]

    index = first_rung(ladder, first)
    if at(index).bound <= tolerance:
        while index > 0 and at(index - 1).bound <= tolerance:  # down while the rung below meets it too
            index -= 1
        return next(step for step in steps if step.n == ladder[index]), steps, True
    top, following = index, index + 1  # the largest rung tried (it missed), the next to try
    while following < len(ladder):
        if at(following).bound <= tolerance:
            return _walk_down(steps, at, ladder, following, tolerance)
        top = following
        following = _jump(steps, ladder, top, tolerance)
    return min(steps, key=lambda step: (step.bound, step.n)), steps, False


def _walk_down(steps: list[Step], at, ladder, index: int, tolerance: float) -> tuple[Step, list[Step], bool]:
    """From a rung that meets the tolerance, down the rungs skipped below it while they meet it too."""
    tried = {step.n for step in steps}
    while index > 0 and ladder[index - 1] not in tried and at(index - 1).bound <= tolerance:
        index -= 1
    return next(step for step in steps if step.n == ladder[index]), steps, True

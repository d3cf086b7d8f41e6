"""
Work beside the main thread: :class:`Background`
===============================================

Two independent passes over a map (the budget's truth and the first rig; the
fit's targets and the cut) can run at once: numpy releases the interpreter
in its loops, so on a second core one of them costs no time. Each computes
what it computes alone, in its own order: the results, and the layers, are
the same bytes whatever the cores (``tests/test_determinism.py``).

This module knows nothing of USD.
"""

from __future__ import annotations

import threading
from time import perf_counter
from typing import Callable

__all__ = ["Background", "each_beside"]


class Background:
    """
    ``function(*arguments, **keywords)`` run in a thread of its own, and
    :meth:`result` ``(its value, its seconds)``, or its exception raised
    here. A daemon: a conversion that fails or is interrupted meanwhile
    exits without waiting for it — which numpy's work survives, but not
    USD's: a process that exits while USD parses in another thread aborts,
    so such work is waited for on every path
    (:func:`usdlightcut.pipeline.diff.read_rigs`).

    >>> value, seconds = Background(sum, [1, 2, 3]).result()
    >>> value, seconds >= 0
    (6, True)
    >>> Background(int, "x").result()
    Traceback (most recent call last):
    ...
    ValueError: invalid literal for int() with base 10: 'x'
    """

    def __init__(self, function: Callable, *arguments, **keywords):
        self._outcome: tuple = ()
        self._thread = threading.Thread(target=self._run, args=(function, arguments, keywords), daemon=True,
                                        name=f"usdlightcut-{getattr(function, '__name__', 'work')}")
        self._thread.start()

    def _run(self, function: Callable, arguments: tuple, keywords: dict) -> None:
        start = perf_counter()
        try:
            self._outcome = (function(*arguments, **keywords), perf_counter() - start)
        except BaseException as error:  # raised again in the caller's thread
            self._outcome = (error,)

    def result(self) -> tuple[object, float]:
        self._thread.join()
        if len(self._outcome) == 1:
            raise self._outcome[0]
        return self._outcome


def each_beside(function: Callable, items) -> list:
    """
    ``[function(item) for item in items]``, the first in this thread and
    the others each in a :class:`Background` beside it, in order; the first
    exception raised here (this thread's, then the others' in order).

    >>> each_beside(lambda n: n * n, [1, 2, 3])
    [1, 4, 9]
    """
    items = list(items)
    if len(items) < 2:
        return [function(item) for item in items]
    others = [Background(function, item) for item in items[1:]]
    first = function(items[0])
    return [first] + [other.result()[0] for other in others]

"""
Refining a truth's cells until its certified bound is met
=========================================================

-   :class:`CellTruth`: what a truth summed over
    :class:`~usdlightcut.evaluation.cells.Cells` says of each cell at each
    of its points: its term, and its share of the bound.
-   :class:`Refinement`: the truth summed over the cells, whose most blamed
    cells are split into quarters until the bound meets an accuracy.
-   :class:`CertifiedTruth`: what the certified truths of the evaluator
    share (the grid, the refinement, tightening, saving).

Why the bound certifies: :mod:`usdlightcut.evaluation.cells`.

This module knows nothing of USD.
"""

from __future__ import annotations

import copy
import math
from typing import Protocol

import numpy as np

from usdlightcut.core.background import Background
from usdlightcut.core.irradiance import block_size
from usdlightcut.evaluation.blocks import BlockSums
from usdlightcut.evaluation.cells import GRID_CELLS, Cells, grid_cells, quarters

__all__ = ["SPLIT_SHARE", "CellTruth", "Refinement", "CertifiedTruth"]

#: Each round of :class:`Refinement` splits the most blamed cells that carry
#: this share of the blame (measured on the samples: splitting more per
#: round makes more cells than the bound needs and costs more in all).
SPLIT_SHARE = 0.5

#: A round with at least this many pairs of quarters computes their terms in two halves, one in a thread
#: beside (a second core; a smaller round is not worth a thread). The rounds a report refines through, past
#: the budget's bound, have 300 000 to 730 000 on the product shot with a 4K sky; the budget's, fewer.
HALVED_PAIRS = 1 << 18


class CellTruth(Protocol):
    """
    A truth summed over cells, with a certified bound: what :class:`Refinement`
    needs of it. Its ``points`` are where it is evaluated (normals, ground
    points); a cell's *contribution* at a point is its term of the truth
    (RGB), and its *share* of the bound there is at most how far that term
    is from the sum of the same term over the cell's texels.
    """

    points: int

    def contributions(self, cells: Cells, point: np.ndarray, cell: np.ndarray) -> np.ndarray:
        """RGB terms ``(len(point), 3)`` of ``cells[cell]`` at ``point``."""

    def shares(self, cells: Cells, point: np.ndarray, cell: np.ndarray) -> np.ndarray:
        """Bound shares ``(len(point),)`` of ``cells[cell]`` at ``point``; 0 where the term is exact."""

    def all_contributions(self, cells: Cells) -> np.ndarray:
        """Every cell's terms summed at every point, ``(points, 3)``."""

    def all_shares(self, cells: Cells) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(point, cell, share)`` of every pair whose share is not 0."""


class Refinement:
    """
    A ``truth`` summed over ``cells`` (see :class:`CellTruth`), refined by
    :meth:`to` until its certified bound is at most an accuracy relative to
    the truth (luminance RMS over its points); a later, finer :meth:`to`
    goes on from there.

    Each round splits into quarters the most blamed cells (a cell's blame:
    its shares summed over the points) that together carry a share of the
    blame (:data:`SPLIT_SHARE`). A cell's term where its share is 0 is
    exact, so equals its quarters'; only its other points are summed again
    from the quarters (a round costs what the blamed pairs cost). A
    one-texel cell has no extent, hence no share: refining ends, at the
    latest, at the texels.

    Examples
    --------
    A truth whose share is the cell's luminance at point 0 when the cell has
    more than four texels: met once no cell has more.

    >>> class Texels:
    ...     points = 1
    ...     def contributions(self, cells, point, cell):
    ...         return cells.energy[cell]
    ...     def shares(self, cells, point, cell):
    ...         return np.where(cells.texels[cell] > 4, cells.luminance[cell], 0.0)
    ...     def all_contributions(self, cells):
    ...         return cells.energy.sum(axis=0, keepdims=True)
    ...     def all_shares(self, cells):
    ...         cell = np.nonzero(cells.texels > 4)[0]
    ...         return np.zeros(len(cell), int), cell, cells.luminance[cell]
    >>> rgb, weights = np.ones((8, 16, 3)), np.full(3, 1 / 3)
    >>> refinement = Refinement(rgb, np.ones(3), weights, grid_cells(rgb, np.ones(3), weights, 8), Texels())
    >>> total, bound = refinement.to(0.0)
    >>> bool(np.isclose(total[0, 0], 4 * np.pi)), bound, int(refinement.cells.texels.max())
    (True, 0.0, 4)
    """

    def __init__(self, rgb: np.ndarray, scale: np.ndarray, weights: np.ndarray, cells: Cells, truth: CellTruth,
                 sums: BlockSums | None = None):
        self.rgb, self.truth, self.cells, self.sums = rgb, truth, cells, sums
        self.scale = np.asarray(scale, np.float64)
        self.weights = np.asarray(weights, np.float64)
        self.total = truth.all_contributions(cells)
        self.point, self.cell, self.share = truth.all_shares(cells)
        # Each blamed pair's term, kept: a round takes a split cell's terms out of the total without
        # computing them again (the same numbers: a pair's term does not depend on the others').
        self.term = truth.contributions(cells, self.point, self.cell)
        #: ``(total, bound, cells)`` after each round, the grid's first: a truth that starts again from the
        #: grid (:meth:`CertifiedTruth.adopted`) reads the rounds already made instead of making them anew.
        self.history = [self._state()]

    def _state(self) -> tuple[np.ndarray, float, int]:
        return self.total.copy(), self.bound(), len(self.cells)

    def bound(self) -> float:
        """The certified bound of :attr:`total`, relative to the truth's luminance RMS."""
        error = _rms(np.bincount(self.point, self.share, self.truth.points))
        rms = _rms(self.total @ self.weights)
        return error / (rms - error) if rms > error else (0.0 if error == 0 else math.inf)

    def to(self, accuracy: float, *, max_rounds: int = 60) -> tuple[np.ndarray, float]:
        """Refine until the bound is at most ``accuracy``: ``(truth, bound)``, RGB ``(points, 3)``."""
        total, bound, _ = self.history[self.reached(accuracy, after=len(self.history) - 1, max_rounds=max_rounds)]
        return total.copy(), bound

    def reached(self, accuracy: float, *, after: int = 0, max_rounds: int = 60) -> int:
        """
        The first round from ``after`` on (an index of :attr:`history`)
        whose bound is at most ``accuracy``, refining further when none
        made so far is; the last one if refining ends first. The rounds are
        the same whatever accuracies were asked before: the cells split in a
        round depend only on the cells before it.
        """
        for index in range(after, len(self.history)):
            if self.history[index][1] <= accuracy:
                return index
        for _ in range(max_rounds):
            if not len(self.share):
                break
            self._round()
            self.history.append(self._state())
            if self.history[-1][1] <= accuracy:
                break
        return len(self.history) - 1

    def _round(self) -> None:
        """Split the most blamed cells into quarters, and sum their blamed points again from them."""
        truth, cells, point, cell, share, term = self.truth, self.cells, self.point, self.cell, self.share, self.term
        blame = np.bincount(cell, share, len(cells))
        order = np.argsort(-blame, kind="stable")
        carried = np.cumsum(blame[order])
        split = np.zeros(len(cells), bool)
        split[order[: int(np.searchsorted(carried, SPLIT_SHARE * carried[-1])) + 1]] = True
        parts, parent = quarters(self.rgb, self.scale, self.weights, cells.take(split), self.sums)
        again = split[cell]
        # Indices once, each array gathered by them (np.take: faster than a mask on rows of 2-D arrays).
        redone, kept = np.flatnonzero(again), np.flatnonzero(~again)
        self.total -= _summed(np.take(term, redone, axis=0), point[redone], truth.points)
        q_point, q_cell = _handed_down(split, parent, point[redone], cell[redone])
        q_term, q_share = _quarter_terms(truth, parts, q_point, q_cell)
        self.total += _summed(q_term, q_point, truth.points)
        renumber, blamed = np.cumsum(~split) - 1, np.flatnonzero(q_share > 0)
        self.point = np.concatenate([point[kept], q_point[blamed]])
        self.cell = np.concatenate([renumber[cell[kept]], q_cell[blamed] + int((~split).sum())])
        self.share = np.concatenate([share[kept], q_share[blamed]])
        self.term = np.concatenate([np.take(term, kept, axis=0), np.take(q_term, blamed, axis=0)])
        self.cells = cells.take(~split).joined(parts)


def _terms_and_shares(truth: CellTruth, cells: Cells, point: np.ndarray, cell: np.ndarray):
    return truth.contributions(cells, point, cell), truth.shares(cells, point, cell)


def _quarter_terms(truth: CellTruth, parts: Cells, point: np.ndarray, cell: np.ndarray):
    """
    The terms and shares of the pairs ``(point, cell)`` of ``parts``: of a
    round's many pairs in two halves, one beside the other (each pair's
    term is its own, so the numbers are those of one pass).
    """
    if len(point) < HALVED_PAIRS:
        return _terms_and_shares(truth, parts, point, cell)
    half = len(point) // 2
    second = Background(_terms_and_shares, truth, parts, point[half:], cell[half:])
    first = _terms_and_shares(truth, parts, point[:half], cell[:half])
    second = second.result()[0]
    return np.concatenate([first[0], second[0]]), np.concatenate([first[1], second[1]])


def _handed_down(split: np.ndarray, parent: np.ndarray, point: np.ndarray, cell: np.ndarray):
    """
    The pairs ``(point, cell)`` of split cells, each handed to every quarter
    of its cell: ``(point, quarter)``, quarters numbered as ``parent`` (the
    index, among the split cells, of each quarter's cell) is.
    """
    split_count = int(split.sum())
    index_of = np.full(len(split), -1)
    index_of[np.nonzero(split)[0]] = np.arange(split_count)
    by_parent = np.argsort(parent, kind="stable")
    first = np.searchsorted(parent[by_parent], np.arange(split_count))
    owner = index_of[cell]
    repeats = np.bincount(parent, minlength=split_count)[owner]
    offset = np.arange(int(repeats.sum())) - np.repeat(np.cumsum(repeats) - repeats, repeats)
    return np.repeat(point, repeats), by_parent[np.repeat(first[owner], repeats) + offset]


def _summed(terms: np.ndarray, point: np.ndarray, points: int) -> np.ndarray:
    """Per point, the sum of ``terms`` ``(len(point), 3)``."""
    return np.stack([np.bincount(point, terms[:, channel], points) for channel in range(terms.shape[1])], axis=1)


def _rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(values**2))) if values.size else 0.0


class CertifiedTruth:
    """
    What the certified truths of :mod:`usdlightcut.evaluation` share: a
    :class:`Refinement` from the :data:`GRID_CELLS` grid of the dome's map,
    refined to the dome's accuracy and, by :meth:`tighten`, further; the
    result in ``irradiance`` and the ``aggregation`` (the bound reached,
    ``certified``, the cells, the grid's block side); :meth:`saved` for a
    cache. A truth taken back from a cache cannot be tightened.
    """

    cells = GRID_CELLS
    certified = True

    def _certify(self, dome, truth: CellTruth, saved: dict | None) -> None:
        if saved is not None:
            self.irradiance, self.aggregation, self._refinement = saved["irradiance"], saved["aggregation"], None
            return
        height, width = dome.rgb.shape[:2]
        self._block = block_size(height, width, GRID_CELLS)
        grid = grid_cells(dome.rgb, dome.scale, dome.luminance_weights, self._block, dome.sums)
        self._refinement = Refinement(dome.rgb, dome.scale, dome.luminance_weights, grid, truth, dome.sums)
        self._at_round = 0  # the round of the refinement this truth stands at
        self.tighten(dome.accuracy)

    @property
    def adoptable(self) -> bool:
        """Whether :meth:`adopted` can start again from the grid (not a truth from a cache)."""
        return getattr(self, "_refinement", None) is not None

    def adopted(self, accuracy: float) -> "CertifiedTruth":
        """
        The truth a new one of the same dome and grid refined to
        ``accuracy`` would be, the same numbers, from this one's refinement
        (shared: its rounds made once; this truth stays as it is). The two
        must not be tightened at once from two threads.
        """
        twin = copy.copy(self)
        twin._at_round = 0
        twin.tighten(accuracy)
        return twin

    def tighten(self, accuracy: float) -> bool:
        """Refine until the bound is at most ``accuracy``; False if it cannot (a truth from a cache)."""
        if self._refinement is None:
            return False
        self._at_round = self._refinement.reached(accuracy, after=self._at_round)
        total, bound, cells = self._refinement.history[self._at_round]
        self.irradiance = total.copy()
        self.aggregation = {"bound": bound, "certified": True, "cells": cells, "texelsPerBlock": self._block}
        return True

    def saved(self) -> dict:
        """What the truth's constructor takes back as ``saved`` instead of computing it again."""
        return {"irradiance": self.irradiance, "aggregation": self.aggregation}

"""
The rigs of a dome, kept across runs: :func:`cached_cuts`
=========================================================

A re-run of a conversion, ``check``, ``publish`` or another shot lit by the
same HDRI with the same options asks for the same cut at the same N: the
same lights, to the last bit (every sum in a fixed order, one BLAS thread).
So each :class:`usdlightcut.core.cut.CutResult` a conversion makes is kept
in the dome cache (:mod:`usdlightcut.cache`, kind ``"cut"``) under the
conversion's key (the texture's bytes, the dome's inputs, the options that
shape the cut and the fit, the code), the map's size, the dome's scale,
rotation and luminance weights, and N; the next run that asks for it reads
it back in a millisecond instead of cutting and fitting again (a 4096×2048
map's energy table, statistics and fit cost ~1 s). The layer written from it
is the one a cold run writes, byte for byte
(``tests/test_dome_cache.py``); an entry the cache finds damaged is a miss.

This replaces keeping the energy table (64 MiB at 4096×2048, written on
every cold run in ~0.2 s to save ~0.1 s of a warm one): a run that needs the
table (another N, a budget search) makes it again, when it first needs it
(:class:`DeferredTable`); a run whose cuts all come from the cache never does.
"""

from __future__ import annotations

import threading
from time import perf_counter
from typing import Callable

import numpy as np

from usdlightcut.cache import ArrayCache
from usdlightcut.core.cut import CutResult
from usdlightcut.core.sampling import SummedAreaTable
from usdlightcut.core.rig import DistantLight, Region

__all__ = ["cached_cuts", "cut_arrays", "cut_from_arrays", "DeferredTable", "FROM_CACHE"]

#: The timing a cut read back from the cache reports.
FROM_CACHE = "cut and fit (from the dome cache)"


def cut_arrays(result: CutResult) -> dict[str, np.ndarray]:
    """A cut as the named arrays :class:`usdlightcut.cache.ArrayCache` stores (exact: float64 and int64)."""
    lights = result.lights
    return {
        "direction": np.array([light.direction for light in lights], np.float64).reshape(-1, 3),
        "illuminance": np.array([light.illuminance for light in lights], np.float64).reshape(-1, 3),
        "angle": np.array([light.angle for light in lights], np.float64),
        "lightRegion": np.array([tuple(light.region) for light in lights], np.int64).reshape(-1, 4),
        "energyFraction": np.array([light.energy_fraction for light in lights], np.float64),
        "regions": np.array([tuple(region) for region in result.regions], np.int64).reshape(-1, 4),
        "totalEnergy": np.array([result.total_energy], np.float64),
        "luminanceWeights": np.asarray(result.luminance_weights, np.float64),
    }


def cut_from_arrays(arrays: dict[str, np.ndarray], timings: dict[str, float]) -> CutResult:
    """
    The :class:`CutResult` of :func:`cut_arrays`, with ``timings``.

    >>> light = DistantLight(np.array([0.0, 1.0, 0.0]), np.array([1.0, 2.0, 3.0]), 0.5, Region(0, 2, 0, 4), 1.0)
    >>> result = CutResult([light], [Region(0, 2, 0, 4)], total_energy=2.0)
    >>> back = cut_from_arrays(cut_arrays(result), {})
    >>> back.lights[0].illuminance.tolist(), back.lights[0].region, back.total_energy
    ([1.0, 2.0, 3.0], Region(row0=0, row1=2, col0=0, col1=4), 2.0)
    """
    lights = [DistantLight(direction=direction.copy(), illuminance=illuminance.copy(), angle=float(angle),
                           region=Region(*map(int, region)), energy_fraction=float(fraction))
              for direction, illuminance, angle, region, fraction in zip(
                  arrays["direction"], arrays["illuminance"], arrays["angle"], arrays["lightRegion"],
                  arrays["energyFraction"], strict=True)]
    return CutResult(lights=lights, regions=[Region(*map(int, region)) for region in arrays["regions"]],
                     total_energy=float(arrays["totalEnergy"][0]), timings=timings,
                     luminance_weights=np.array(arrays["luminanceWeights"], np.float64))


def _exact(values) -> str:
    """A key's numbers to the last bit (hex of their float64 bytes): a cut is exact, so its key is too."""
    return np.ascontiguousarray(np.asarray(values, np.float64) + 0.0).tobytes().hex()


def cached_cuts(cut_at: Callable, cache: ArrayCache | None, key: dict | None, *, scale, rotation,
                luminance_weights, size) -> Callable:
    """
    ``cut_at`` (``cut_at(n, **hints)``: the conversion's one cut of this
    dome at any N, :func:`usdlightcut.core.cut.cut_environment`), its results
    kept in and read from ``cache`` under ``key``. The hints a budget search
    passes (regions already cut, shared fit targets) change how fast a cut is
    made, never what it is, so every call is looked up and kept by N alone.
    Without a cache (or key), ``cut_at`` itself.
    """
    if cache is None or key is None or not cache.enabled:
        return cut_at
    dome = {"size": [int(v) for v in size], "scale": _exact(scale),
            "rotation": _exact(np.eye(3) if rotation is None else rotation),
            "luminanceWeights": _exact(luminance_weights)}

    def cut(n: int, **hints) -> CutResult:
        entry = {**key, **dome, "n": int(n)}
        start = perf_counter()
        found = cache.get("cut", entry)
        if found is not None:
            try:
                return cut_from_arrays(found, {FROM_CACHE: perf_counter() - start})
            except (KeyError, ValueError, TypeError, IndexError):
                pass  # an entry of another layout: made again, and replaced
        result = cut_at(n, **hints)
        cache.put("cut", entry, cut_arrays(result))
        return result

    return cut


class DeferredTable(SummedAreaTable):
    """
    A :class:`SummedAreaTable` made by ``make()`` when first read, then
    ``checked(table)`` (e.g. that the dome emits light): a conversion whose
    cuts all come from the cache never pays for it.

    >>> table = DeferredTable(lambda: SummedAreaTable.from_energy(np.ones((2, 2))))
    >>> table.made, table.total, table.made
    (False, 4.0, True)
    """

    def __init__(self, make: Callable[[], SummedAreaTable],
                 checked: Callable[[SummedAreaTable], None] = lambda _: None):
        self._make, self._checked, self._table = make, checked, None
        # The budget's truth (a thread of its own) may read the total while a cut makes the table: made once.
        self._making = threading.Lock()

    @property
    def made(self) -> bool:
        """Whether the table has been made."""
        return self._table is not None

    @property
    def table(self) -> np.ndarray:
        if self._table is None:
            with self._making:
                if self._table is None:
                    made = self._make()
                    self._checked(made)
                    self._table = made.table
        return self._table

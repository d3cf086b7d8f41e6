"""
Semantic diff of two rig layers
===============================

``usdlightcut diff OLD NEW``: do two rigs mean the same lighting?

-   :func:`read_rig`: the DistantLights of a rig layer (composed alone, the
    selected variant if it has levels of detail), directions in the frame
    the rig is authored in (the dome's parent); :func:`read_rigs` of several,
    each opened beside the others' reading.
-   :func:`diff_rigs`: lights matched either by name (then the rest by
    nearest direction,
    :func:`~usdlightcut.pipeline.diff_matching.greedy_nearest_pairs`: one
    matrix of dot products in numpy) or all by nearest direction, whichever
    leaves the smaller energy-weighted angular residual once the best
    rotation between the rigs is taken out — names are energy ranks, so two
    lights that trade places are still the same lights, and a rotated dome
    still pairs light by light; per light the change of direction
    (degrees), of E⊥, of colour and of ``inputs:angle``; the total energy
    change; the RMS difference of the two rigs' diffuse irradiance over a
    sphere of normals (both relative to the larger rig); and the rotation
    that best takes the old directions onto the new (energy-weighted
    Kabsch), so a rotated dome reads as one angle and axis.

Exit codes of the command (:mod:`usdlightcut.errors`): 0 within tolerance,
1 beyond it (``EXIT_DIFFERENT``), 2 bad input (including a layer that is not
a usdlightcut rig), 4 internal error (``EXIT_DIFF_INTERNAL``).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
from pxr import Tf, Usd

from usdlightcut.core.background import Background
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.rig import DistantLight, Region
from usdlightcut.errors import BadInputError
from usdlightcut.evaluation import lights_irradiance, sphere_normals
from usdlightcut.pipeline.diff_matching import angles_deg, greedy_nearest_pairs
from usdlightcut.usd.rig_reader import read_distant_lights

__all__ = ["RigLight", "RigDiff", "read_rig", "read_rigs", "diff_rigs", "best_rotation", "greedy_nearest_pairs", "DEFAULT_RTOL",
           "DEFAULT_ATOL_DEG"]

DEFAULT_RTOL = 1e-6
DEFAULT_ATOL_DEG = 1e-4


@dataclass(frozen=True)
class RigLight:
    """One authored DistantLight: name, unit direction toward it, E⊥ (RGB), angle."""

    name: str
    direction: np.ndarray
    illuminance: np.ndarray
    angle: float

    @functools.cached_property
    def luminance(self) -> float:
        return float(self.illuminance @ BT709_LUMINANCE)


def read_rig(path: str) -> list[RigLight]:
    """
    The lights of the rig layer at ``path``, composed alone (its selected
    variant where it has levels of detail), as a renderer reads them
    (:func:`usdlightcut.usd.rig_reader.read_distant_lights`: normalize,
    colour temperature, visibility and activation honoured); directions in
    the frame the rig is authored in.

    Raises
    ------
    BadInputError
        The layer cannot be opened or is not a usdlightcut rig.
    """
    return _lights_of(_opened_rig(path))


def read_rigs(*paths: str) -> list[list[RigLight]]:
    """
    :func:`read_rig` of each of ``paths``, the layers after the first opened
    beside the first's reading (USD's parser lets go of the GIL; the lights
    are then read one rig after the other). Its errors are those of reading
    them in order: the first bad layer's.
    """
    later = [Background(_opened_rig, path) for path in paths[1:]]
    try:
        rigs = [read_rig(paths[0])] if paths else []
        return rigs + [_lights_of(pending.result()[0]) for pending in later]
    finally:
        # Every one waited for, whichever fails: a process that exits while USD parses in another thread aborts.
        for pending in later:
            try:
                pending.result()
            except BaseException:  # the first bad layer's error is the one said
                pass


def _opened_rig(path: str) -> Usd.Stage:
    try:
        stage = Usd.Stage.Open(path)
    except Tf.ErrorException:
        stage = None
    if stage is None:
        raise BadInputError(f"cannot open rig layer {path!r}")
    if "usdlightcut" not in dict(stage.GetRootLayer().customLayerData):
        raise BadInputError(f"{path!r} is not a usdlightcut rig layer")
    return stage


def _lights_of(stage: Usd.Stage) -> list[RigLight]:
    return [RigLight(read.name, read.light.direction, read.light.illuminance, read.light.angle)
            for read in read_distant_lights(stage)]


def best_rotation(old: np.ndarray, new: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """
    The rotation R minimising Σ w ‖R·old − new‖² (Kabsch / Wahba).

    Examples
    --------
    >>> c, s = math.cos(0.3), math.sin(0.3)
    >>> r = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    >>> a = np.eye(3)
    >>> bool(np.allclose(best_rotation(a, a @ r.T, np.ones(3)), r))
    True
    """
    covariance = (np.asarray(weights)[:, None] * np.asarray(new)).T @ np.asarray(old)
    u, _, vt = np.linalg.svd(covariance)
    d = np.sign(np.linalg.det(u @ vt)) or 1.0
    return u @ np.diag([1.0, 1.0, d]) @ vt


def _rotation_angle_axis(rotation: np.ndarray) -> tuple[float, np.ndarray]:
    # ‖R − Rᵀ‖ gives 2 sin θ and tr R − 1 gives 2 cos θ: atan2 of the two keeps
    # small angles exact, where acos of the trace alone loses half the digits.
    axis = np.array(
        [rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0], rotation[1, 0] - rotation[0, 1]]
    )
    norm = float(np.linalg.norm(axis))
    angle = math.degrees(math.atan2(norm, float(np.trace(rotation)) - 1.0))
    return angle, (axis / norm if norm > 1e-12 else np.array([0.0, 0.0, 0.0]))


@dataclass
class RigDiff:
    """What changed between two rigs; :attr:`within_tolerance` decides the exit code."""

    pairs: list[dict] = field(default_factory=list)
    only_old: list[str] = field(default_factory=list)
    only_new: list[str] = field(default_factory=list)
    energy_change: float = 0.0
    irradiance_difference: float = 0.0
    rotation_angle: float = 0.0
    rotation_axis: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    rtol: float = DEFAULT_RTOL
    atol_deg: float = DEFAULT_ATOL_DEG

    @property
    def within_tolerance(self) -> bool:
        return (
            not self.only_old
            and not self.only_new
            and all(
                self._within(p) for p in self.pairs
            )
            and abs(self.energy_change) <= self.rtol
            and self.irradiance_difference <= self.rtol
        )

    def _within(self, pair: dict) -> bool:
        return (
            pair["directionChange"] <= self.atol_deg
            and pair["angleChange"] <= self.atol_deg
            and pair["illuminanceChange"] <= self.rtol
            and pair["colorChange"] <= self.rtol
        )

    def report(self) -> dict:
        return {
            "withinTolerance": self.within_tolerance,
            "rtol": self.rtol,
            "atolDeg": self.atol_deg,
            "energyChange": self.energy_change,
            "irradianceDifference": self.irradiance_difference,
            "rotation": {"angleDeg": self.rotation_angle, "axis": self.rotation_axis},
            "onlyOld": self.only_old,
            "onlyNew": self.only_new,
            "lights": self.pairs,
        }

    def summary(self) -> str:
        changed = [p for p in self.pairs if not self._within(p)]
        lines = [
            ("same lighting" if self.within_tolerance else "different lighting")
            + f": {len(self.pairs)} lights matched, {len(changed)} changed beyond tolerance"
            + (f", {len(self.only_old)} removed" if self.only_old else "")
            + (f", {len(self.only_new)} added" if self.only_new else ""),
            f"total energy change {self.energy_change:+.3e}; diffuse irradiance difference (relRMS) "
            f"{self.irradiance_difference:.3e}",
        ]
        if self.rotation_angle > self.atol_deg:
            axis = ", ".join(f"{c:.4f}" for c in self.rotation_axis)
            lines.append(f"best-fit rotation {self.rotation_angle:.4f} deg about ({axis})")
        for p in changed[:20]:
            lines.append(
                f"  {p['old']} -> {p['new']}: direction {p['directionChange']:.4f} deg, "
                f"E {p['illuminanceChange']:.3e} (relative), colour {p['colorChange']:.3e}, "
                f"angle {p['angleChange']:.4f} deg"
            )
        if len(changed) > 20:
            lines.append(f"  … and {len(changed) - 20} more")
        return "\n".join(lines)


def _as_lights(lights: list[RigLight]) -> list[DistantLight]:
    return [DistantLight(l.direction, l.illuminance, l.angle, Region(0, 1, 0, 1), 0.0) for l in lights]


def _directions(lights) -> np.ndarray:
    return np.array([light.direction for light in lights], np.float64).reshape(len(lights), 3)


def _illuminances(lights) -> np.ndarray:
    return np.array([light.illuminance for light in lights], np.float64).reshape(len(lights), 3)


def _luminances(lights) -> np.ndarray:
    return np.array([light.luminance for light in lights], np.float64)


def _match_by_direction(old, new, matched=()) -> tuple[list, list[str], list[str]]:
    """Greedy nearest-direction pairs among the lights not yet matched."""
    taken_old = {id(a) for a, _ in matched}
    taken_new = {id(b) for _, b in matched}
    rest_old = [l for l in old if id(l) not in taken_old]
    rest_new = [l for l in new if id(l) not in taken_new]
    used_old, used_new = greedy_nearest_pairs(_directions(rest_old), _directions(rest_new))
    pairs = list(matched) + [(rest_old[i], rest_new[j]) for i, j in zip(used_old.tolist(), used_new.tolist())]
    used_old, used_new = set(used_old.tolist()), set(used_new.tolist())
    only_old = [l.name for i, l in enumerate(rest_old) if i not in used_old]
    only_new = [l.name for j, l in enumerate(rest_new) if j not in used_new]
    return pairs, only_old, only_new


def _match_by_name(old, new) -> tuple[list, list[str], list[str]]:
    """Pairs of equal names, then the rest by direction."""
    new_by_name = {light.name: light for light in new}
    named = [(light, new_by_name[light.name]) for light in old if light.name in new_by_name]
    return _match_by_direction(old, new, named)


def _pair_weights(matched) -> np.ndarray:
    return _luminances([a for a, _ in matched]) + _luminances([b for _, b in matched]) + 1e-300


def _residual(matched) -> float:
    """Energy-weighted mean angle (degrees) between pairs once the best rotation is removed."""
    if not matched:
        return 0.0
    weights = _pair_weights(matched)
    old = _directions([a for a, _ in matched])
    new = _directions([b for _, b in matched])
    rotation = best_rotation(old, new, weights)
    return float(np.average(angles_deg(old @ rotation.T, new), weights=weights))


def _pair_changes(matched) -> list[dict]:
    """Per matched pair: the change of direction and angle (degrees), of E⊥ and of colour (relative)."""
    old, new = [a for a, _ in matched], [b for _, b in matched]
    old_rgb, new_rgb = _illuminances(old), _illuminances(new)
    old_luminance, new_luminance = _luminances(old), _luminances(new)
    scale = np.maximum(np.maximum(old_luminance, new_luminance), 1e-300)
    peak = np.maximum(np.maximum(old_rgb.max(axis=1), new_rgb.max(axis=1)), 1e-300)[:, None]
    changes = zip(
        angles_deg(_directions(old), _directions(new)).tolist(),
        np.abs(np.array([a.angle for a in old]) - np.array([b.angle for b in new])).tolist(),
        (np.abs(new_luminance - old_luminance) / scale).tolist(),
        np.max(np.abs(old_rgb / peak - new_rgb / peak), axis=1).tolist(),
    )
    return [
        {"old": a.name, "new": b.name, "directionChange": direction, "angleChange": angle,
         "illuminanceChange": illuminance, "colorChange": colour}
        for a, b, (direction, angle, illuminance, colour) in zip(old, new, changes)
    ]


def diff_rigs(
    old: list[RigLight], new: list[RigLight], *, rtol: float = DEFAULT_RTOL, atol_deg: float = DEFAULT_ATOL_DEG
) -> RigDiff:
    """Compare two rigs (see the module docstring)."""
    result = RigDiff(rtol=rtol, atol_deg=atol_deg)
    by_name = _match_by_name(old, new)
    by_direction = _match_by_direction(old, new)
    matched, result.only_old, result.only_new = min(
        (by_name, by_direction), key=lambda matching: _residual(matching[0])
    )

    result.pairs = _pair_changes(matched)

    old_total = sum(_luminances(old).tolist())
    new_total = sum(_luminances(new).tolist())
    larger = max(old_total, new_total)
    result.energy_change = (new_total - old_total) / larger if larger > 0 else 0.0
    normals = sphere_normals(600)
    e_old = lights_irradiance(_as_lights(old), normals) @ BT709_LUMINANCE
    e_new = lights_irradiance(_as_lights(new), normals) @ BT709_LUMINANCE
    rms = max(float(np.sqrt(np.mean(e_old**2))), float(np.sqrt(np.mean(e_new**2))))
    result.irradiance_difference = float(np.sqrt(np.mean((e_new - e_old) ** 2)) / rms) if rms > 0 else 0.0
    if matched:
        rotation = best_rotation(
            _directions([a for a, _ in matched]), _directions([b for _, b in matched]), _pair_weights(matched)
        )
        angle, axis = _rotation_angle_axis(rotation)
        result.rotation_angle, result.rotation_axis = angle, [float(c) for c in axis]
    return result

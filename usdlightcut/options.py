"""
What a conversion is asked to do: :class:`ConvertOptions`
=========================================================

One frozen record of every option of :func:`usdlightcut.convert`, built by
the command line, the publishing hook and the tests alike, and checked once
(:meth:`ConvertOptions.checked`) before any work: a bad option is a
:class:`usdlightcut.BadInputError` before the stage is even opened.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

from usdlightcut.budget import DEFAULT_MAX_N, DEFAULT_TOLERANCE, MAX_AUTO_N, normalised_tolerance
from usdlightcut.core.effects import DOME_MODES
from usdlightcut.core.methods import DEFAULT_METHOD, METHODS
from usdlightcut.core.profiles import DEFAULT_PROFILE, Profile, profile_named
from usdlightcut.errors import BadInputError
from usdlightcut.paths import default_output_path, default_residual_path, default_wrapper_path, preview_step_paths

__all__ = ["ConvertOptions", "MAX_LIGHTS", "MAX_KEYS"]

#: The most regions a rig may ask for: a layer records N as a USD ``int``.
MAX_LIGHTS = 2**31 - 1

#: The most key lights ``--keys`` asks for: compact sources are few, and each is a light a renderer shades.
MAX_KEYS = 64


@dataclass(frozen=True)
class ConvertOptions:
    """
    The options of a conversion; :func:`usdlightcut.convert` documents each.

    Examples
    --------
    >>> ConvertOptions(n=16).n, ConvertOptions().method
    (16, 'irradiance-fit')
    >>> ConvertOptions(n="auto", tolerance="1%").checked().tolerance
    0.01
    >>> ConvertOptions(n=0).checked()
    Traceback (most recent call last):
    ...
    usdlightcut.errors.BadInputError: -n must be a whole number >= 1, got 0
    """

    n: int | str = "auto"
    tolerance: float | str | None = None
    max_n: int | None = None
    output: str | None = None
    dome: str | None = None
    angle: float | None = None
    keep_dome: bool = False
    dome_mode: str | None = None
    sublayer: bool | str = False
    method: str = DEFAULT_METHOD
    force: bool = False
    maxscript: str | None = None
    radius: float | None = None
    multiplier: float = 1.0
    json_path: str | None = None
    preview: str | None = None
    preview_width: int | None = None
    steps: bool = False
    bad_texels: str = "zero"
    layer: str | None = None
    variants: tuple[int, ...] | None = None
    colorspace: str | None = None
    time: float | None = None
    profile: str = DEFAULT_PROFILE
    cache: bool = True
    keys: int | None = None
    residual_texture: str | None = None
    keep_glossy: bool = False

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """Every option's name, as :func:`usdlightcut.convert` takes them as keywords."""
        return tuple(field.name for field in fields(cls))

    def checked(self) -> ConvertOptions:
        """
        These options checked and normalised: ``n`` a count or ``"auto"``,
        the tolerance a fraction and ``max_n`` set with ``auto`` (and only
        then), the dome mode ``--keep-dome`` implies, the variants distinct.

        Raises
        ------
        BadInputError
            For the first option that is wrong, named as the command line
            names it.
        """
        if self.method not in METHODS:
            raise BadInputError(f"unknown --method {self.method!r}; choose one of: {', '.join(METHODS)}")
        if self.angle is not None and not (0.0 <= self.angle <= 180.0):
            raise BadInputError(f"--angle must be between 0 and 180 degrees, got {self.angle}")
        if self.radius is not None and not self.radius > 0:
            raise BadInputError(f"--radius must be positive, got {self.radius}")
        if not self.multiplier >= 0:
            raise BadInputError(f"--multiplier must be >= 0, got {self.multiplier}")
        if self.steps and not self.preview:
            raise BadInputError("--steps needs --preview")
        if not isinstance(self.cache, (bool, np.bool_)):
            # A hook's cache="false" would be truthy: only a real boolean says yes or no.
            raise BadInputError(f"cache must be True or False (--no-cache), got {self.cache!r}")
        renderer = self.renderer()
        n, tolerance, max_n = _checked_budget(self.n, self.tolerance, self.max_n)
        dome_mode = self._dome_mode()
        _checked_cap(renderer, n, self.keys, self.variants)
        return replace(self, n=n, tolerance=tolerance, max_n=max_n, dome_mode=dome_mode,
                       variants=self._variants(), cache=bool(self.cache), keys=self._keys(dome_mode, n))

    def _keys(self, dome_mode: str | None, n) -> int | None:
        """``--keys`` checked against the dome mode: key lights are what a residual rig has instead of N."""
        residual = dome_mode == "residual"
        if self.keys is not None and not residual:
            raise BadInputError("--keys sets the key lights of --dome-mode residual; it needs that mode")
        if self.residual_texture is not None and dome_mode not in ("residual", None):
            raise BadInputError(f"--residual-texture is the residual dome's texture; it cannot go with "
                                f"--dome-mode {dome_mode}")
        if residual and n != "auto":
            raise BadInputError(f"-n {n} counts the lights of a replace rig; a residual rig has key lights "
                                "(--keys K, or the default rule)")
        if residual and self.variants is not None:
            raise BadInputError("--variants cannot go with --dome-mode residual: the residual dome is one texture")
        return None if self.keys is None else _whole(self.keys, "--keys", MAX_KEYS)

    def _dome_mode(self) -> str | None:
        dome_mode = self.dome_mode or ("add" if self.keep_dome else None)
        if dome_mode is not None and dome_mode not in DOME_MODES:
            raise BadInputError(f"--dome-mode must be one of {', '.join(DOME_MODES)}, not {dome_mode!r}")
        if self.keep_dome and dome_mode != "add":
            raise BadInputError(f"--keep-dome means --dome-mode add, not {dome_mode}")
        return dome_mode

    def _variants(self) -> tuple[int, ...] | None:
        if self.variants is None:
            return None
        variants = tuple(dict.fromkeys(int(v) for v in self.variants))
        if not variants or min(variants) < 1 or max(variants) > MAX_LIGHTS:
            raise BadInputError(f"--variants needs region counts from 1 to {MAX_LIGHTS}, got {list(variants)}")
        return variants

    def renderer(self) -> Profile:
        """The renderer profile named by ``profile``."""
        try:
            return profile_named(self.profile)
        except ValueError as error:
            raise BadInputError(str(error)) from None

    def output_path(self, stage_path: str) -> str:
        """The rig layer's path: ``output``, else beside the stage."""
        return self.output or default_output_path(stage_path)

    def wrapper_path(self, stage_path: str) -> str | None:
        """The ``--sublayer`` wrapper's path, or None."""
        if not self.sublayer:
            return None
        return default_wrapper_path(stage_path) if self.sublayer is True else str(self.sublayer)

    def residual_path(self, stage_path: str) -> str:
        """The residual dome's texture (``--dome-mode residual``): ``residual_texture``, else beside the rig layer."""
        return self.residual_texture or default_residual_path(self.output_path(stage_path))

    def planned_outputs(self, stage_path: str) -> list[tuple[str, str]]:
        """
        Every file this conversion writes, as ``(path, kind)``, the rig layer
        first. The residual texture is planned with ``--dome-mode residual``;
        when the budget chooses that mode it is checked then, still before
        anything is written.
        """
        planned = [(self.output_path(stage_path), "layer"), (self.wrapper_path(stage_path), "layer"),
                   (self.maxscript, "maxscript"), (self.json_path, "json"), (self.preview, "png")]
        if self.dome_mode == "residual":
            planned.append((self.residual_path(stage_path), "exr"))
        if self.preview and self.steps:
            planned += [(path, "png") for _, path in preview_step_paths(self.preview)]
        return [(path, kind) for path, kind in planned if path]


def _whole(value, what: str, largest: int | None = None) -> int:
    """A whole number >= 1 (not a bool, not a float with a fraction), or BadInputError."""
    whole = isinstance(value, (int, np.integer)) and not isinstance(value, bool) or (
        isinstance(value, (float, np.floating)) and math.isfinite(value) and float(value).is_integer())
    if not whole or value < 1:
        raise BadInputError(f"{what} must be a whole number >= 1, got {value!r}")
    if largest is not None and value > largest:
        raise BadInputError(f"{what} must be at most {largest}, got {value!r}")
    return int(value)


def _checked_cap(renderer: Profile, n, keys, variants) -> None:
    """A fixed N, ``--keys`` and ``--variants`` within the lights the renderer shades (``storm``: 16)."""
    cap = renderer.max_lights
    if cap is None:
        return
    if n != "auto" and not isinstance(n, str) and n > cap:
        raise BadInputError(f"--profile {renderer.name} shades at most {cap} lights; -n {n} would write more")
    if keys is not None and isinstance(keys, (int, np.integer)) and keys > cap - 1:
        raise BadInputError(f"--profile {renderer.name} shades at most {cap} lights, the residual dome one of "
                            f"them: --keys {keys} is more than {cap - 1}")
    if variants and max(int(v) for v in variants) > cap:
        raise BadInputError(f"--profile {renderer.name} shades at most {cap} lights; --variants "
                            f"{max(int(v) for v in variants)} would write more")


def _checked_budget(n, tolerance, max_n) -> tuple[int | str, float | None, int | None]:
    """``n`` (a count or ``"auto"``), the tolerance and the largest N, checked."""
    if n == "auto":
        try:
            tolerance = normalised_tolerance(DEFAULT_TOLERANCE if tolerance is None else tolerance)
        except ValueError as error:
            raise BadInputError(f"--tolerance: {error}") from None
        return n, tolerance, _whole(DEFAULT_MAX_N if max_n is None else max_n, "--max-n", MAX_AUTO_N)
    if isinstance(n, str):
        raise BadInputError(f"-n is a number of lights or 'auto', not {n!r}")
    n = _whole(n, "-n", MAX_LIGHTS)
    if tolerance is not None:
        raise BadInputError(f"--tolerance sets an automatic N; it cannot go with -n {n}")
    if max_n is not None:
        raise BadInputError(f"--max-n bounds an automatic N; it cannot go with -n {n}")
    return n, None, None

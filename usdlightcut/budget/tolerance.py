"""
The budget's tolerance: the largest relRMS error allowed on each simulated effect.
"""

from __future__ import annotations

__all__ = ["DEFAULT_TOLERANCE", "normalised_tolerance", "parse_tolerance"]

#: Default tolerance: relRMS of every simulated effect. About the smallest
#: luminance step one sees (a Weber fraction of 1–2 %).
DEFAULT_TOLERANCE = 0.02


def normalised_tolerance(value) -> float:
    """
    A tolerance as recorded and compared: a fraction in (0, 1) rounded to 9
    significant digits (so that ``1.1%`` and ``0.011`` are one tolerance);
    a string as :func:`parse_tolerance` reads it.

    Examples
    --------
    >>> normalised_tolerance("1.1%") == normalised_tolerance(0.011) == 0.011
    True
    """
    if isinstance(value, str):
        return parse_tolerance(value)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 < float(value) < 1.0:
        raise ValueError(f"the tolerance must be above 0 and below 100%, got {value!r}")
    return float(f"{float(value):.9g}")


def parse_tolerance(text: str) -> float:
    """
    ``"2%"`` or ``"0.02"`` as a fraction in (0, 1).

    Examples
    --------
    >>> parse_tolerance("2%"), parse_tolerance("0.005")
    (0.02, 0.005)
    >>> parse_tolerance("0")
    Traceback (most recent call last):
    ...
    ValueError: the tolerance must be above 0 and below 100%, got '0'
    """
    stripped = text.strip()
    try:
        value = float(stripped[:-1]) / 100.0 if stripped.endswith("%") else float(stripped)
    except ValueError:
        raise ValueError(f"the tolerance is a fraction like 0.02 or a percentage like 2%, got {text!r}") from None
    if not 0.0 < value < 1.0:  # NaN fails too
        raise ValueError(f"the tolerance must be above 0 and below 100%, got {text!r}")
    return float(f"{value:.9g}")

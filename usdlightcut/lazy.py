"""
Public names imported when first asked for: :func:`lazy_attributes`
=====================================================================

A package lists its public names and the module each lives in; a command
then imports only the modules it uses (``usdlightcut diff`` no cut, no fit)
while ``from usdlightcut.budget import choose_n`` works as ever (PEP 562).
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from collections.abc import Callable, Mapping

__all__ = ["lazy_attributes"]


def lazy_attributes(package: str, public: Mapping[str, str]) -> tuple[Callable, Callable]:
    """
    The ``__getattr__`` and ``__dir__`` of ``package`` whose names ``public``
    maps to their modules (``".search"``: relative to ``package``): a name
    is imported when first asked for, then kept in the package; so is a
    submodule asked for as an attribute (``usdlightcut.texture`` after
    ``import usdlightcut``).

    Examples
    --------
    >>> getter, names = lazy_attributes("json", {"JSONDecodeError": ".decoder"})
    >>> getter("JSONDecodeError").__name__, "JSONDecodeError" in names()
    ('JSONDecodeError', True)
    """

    def __getattr__(name: str):
        if name in public:
            value = getattr(importlib.import_module(public[name], package), name)
        elif _is_submodule(package, name):  # as an eager import would have bound it
            value = importlib.import_module(f"{package}.{name}")
        else:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        setattr(sys.modules[package], name, value)
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(public))

    return __getattr__, __dir__


def _is_submodule(package: str, name: str) -> bool:
    """Whether ``name`` is a module of the package ``package`` (never asked of a dunder, nor of a plain module)."""
    if name.startswith("__") or "__path__" not in vars(sys.modules[package]):
        return False
    return importlib.util.find_spec(f"{package}.{name}") is not None

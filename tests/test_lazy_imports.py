"""
The package's public names are imported when first asked for (usdlightcut.lazy): the API reads as it
always has, in any import order, and a command imports only what it runs.
"""

from __future__ import annotations

import subprocess
import sys

import pytest

#: What ``import usdlightcut`` offers (its docstring's public API and the names beside it).
PUBLIC = {"BadInputError", "__version__", "DEFAULT_TOLERANCE", "plan_effects", "DEFAULT_N", "CutResult",
          "cut_environment", "METHODS", "DistantLight", "SAMPLING_METHODS", "ConvertOptions", "Conversion",
          "convert", "CheckResult", "PublishResult", "check_rig", "evaluate_rig", "publish", "batch"}


def python(code: str) -> str:
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def test_star_import_gives_the_public_api():
    names = python("import usdlightcut; namespace = {}; exec('from usdlightcut import *', namespace); "
                   "print(' '.join(sorted(set(namespace) - {'__builtins__'})))").split()
    assert set(names) == PUBLIC


@pytest.mark.parametrize("first", ["usdlightcut.orchestration", "usdlightcut.cli.convert", "usdlightcut.pipeline"])
def test_convert_is_the_function_whatever_was_imported_first(first):
    assert python(f"import {first}, usdlightcut, inspect; print(inspect.isfunction(usdlightcut.convert))") == "True"


def test_submodules_are_attributes_as_after_an_eager_import():
    assert python("import usdlightcut; print(usdlightcut.texture.load_texture.__name__, "
                  "usdlightcut.budget.search.choose_n.__name__)") == "load_texture choose_n"
    assert python("from usdlightcut.pipeline.validation import stage_rig_errors; "
                  "print(stage_rig_errors.__module__)") == "usdlightcut.pipeline.stale_rigs"
    with pytest.raises(AssertionError, match="has no attribute 'no_such_name'"):
        python("import usdlightcut; usdlightcut.no_such_name")


def test_diff_imports_no_cut_and_no_fit():
    loaded = python("import sys, usdlightcut.cli.diff, usdlightcut.pipeline.diff; "
                    "print(' '.join(m for m in sys.modules if m.startswith('usdlightcut')))").split()
    assert not {"usdlightcut.core.fit", "usdlightcut.core.cut", "usdlightcut.orchestration",
                "usdlightcut.budget.search", "usdlightcut.environment"} & set(loaded)
    assert "usdlightcut.pipeline.validation" in loaded  # the validator is registered on import all the same

"""
The README and docs/ say what is true: every usda snippet opens in USD,
every Python snippet runs, every relative link and every module path exists.

The snippets run in a temporary copy of the samples, so that they never
rewrite a committed file (a test checks that too).
"""

from __future__ import annotations

import contextlib
import glob
import hashlib
import importlib
import io
import os
import re
import shutil
import unicodedata

import pytest
from pxr import Sdf, Usd, UsdLux

from conftest import REPO, SAMPLES

README = os.path.join(REPO, "README.md")
PAGES = [README] + sorted(glob.glob(os.path.join(REPO, "docs", "*.md")))

FENCE = re.compile(r"^```([\w+-]*)[ \t]*\n(.*?)^```[ \t]*$", re.S | re.M)
INLINE_CODE = re.compile(r"(`+)(.+?)\1", re.S)
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^()\s]+)\)")
HEADING = re.compile(r"^#{1,6}[ \t]+(.+?)[ \t]*#*[ \t]*$", re.M)
#: A usda list of asset paths written inline, such as ``subLayers = [@a.usda@, @b.usda@]``.
INLINE_ASSET_LIST = re.compile(r"^\s*\w+\s*=\s*\[\s*@")
#: Repository paths as the text names them in code spans.
REPO_PATH = re.compile(r"^(?:usdlightcut|tests|benchmarks|schemas|samples|docs)/[\w./-]*$")
MODULE_NAME = re.compile(r"^usdlightcut(?:\.[A-Za-z_]\w*)+$")


def relative(page: str) -> str:
    return os.path.relpath(page, REPO)


def text_of(page: str) -> str:
    with open(page, encoding="utf-8") as file:
        return file.read()


def fenced_blocks(page: str, language: str) -> list[str]:
    return [body for lang, body in FENCE.findall(text_of(page)) if lang == language]


def prose(page: str) -> str:
    """The page without its fenced blocks (whose text is code, not links)."""
    return FENCE.sub("", text_of(page))


def code_spans(page: str) -> list[str]:
    return [" ".join(span.split()) for _, span in INLINE_CODE.findall(prose(page))]


def snippets(language: str) -> list[tuple[str, int, str]]:
    return [(relative(page), index, body) for page in PAGES
            for index, body in enumerate(fenced_blocks(page, language))]


USDA = snippets("usda")
PYTHON = snippets("python")


def snippet_id(snippet) -> str:
    return f"{snippet[0]}#{snippet[1]}"


@pytest.fixture
def samples_copy(tmp_path, monkeypatch):
    """A copy of samples/ in a temporary folder, which becomes the current folder."""
    shutil.copytree(SAMPLES, tmp_path / "samples")
    monkeypatch.chdir(tmp_path)
    return tmp_path / "samples"


def tree_digest(folder: str) -> str:
    digest = hashlib.sha256()
    for root, dirs, names in os.walk(folder):
        dirs.sort()
        for name in sorted(names):
            path = os.path.join(root, name)
            digest.update(os.path.relpath(path, folder).encode())
            with open(path, "rb") as file:
                digest.update(file.read())
    return digest.hexdigest()


# --- usda ---------------------------------------------------------------------------------------------

def test_the_pages_have_usda_snippets_and_a_sublayer_example():
    assert USDA, "no ```usda block found in README.md or docs/"
    assert any(Sdf.Layer.CreateAnonymous(".usda").ImportFromString(body) and "subLayers" in body
               for _, _, body in USDA), "no sublayer example in a ```usda block"


@pytest.mark.parametrize("snippet", USDA, ids=snippet_id)
def test_usda_snippet_parses(snippet):
    page, index, body = snippet
    assert body.startswith("#usda 1.0\n"), f"{page}: usda block {index} lacks the '#usda 1.0' header"
    layer = Sdf.Layer.CreateAnonymous(".usda")
    assert layer.ImportFromString(body), f"{page}: usda block {index} does not parse"
    assert layer.pseudoRoot.nameChildren or layer.subLayerPaths, f"{page}: usda block {index} is empty"


def check_sublayer_example(text: str, samples_copy, where: str):
    """``text`` (a whole layer) written beside the courtyard sample composes the rig over the stage."""
    path = samples_copy / "courtyard" / "lit_example.usda"
    path.write_text(text, encoding="utf-8")
    layer = Sdf.Layer.FindOrOpen(str(path))
    assert layer is not None, where
    named = re.findall(r"@([^@]+)@", text)
    assert list(layer.subLayerPaths) == named, f"{where}: the sublayers are not read as sublayers"
    for sublayer in layer.subLayerPaths:
        assert Sdf.Layer.FindOrOpenRelativeToLayer(layer, sublayer) is not None, f"{where}: {sublayer} not found"
    stage = Usd.Stage.Open(str(path))
    lights = [prim for prim in stage.Traverse() if prim.IsA(UsdLux.DistantLight)]
    domes = [prim for prim in stage.Traverse() if prim.IsA(UsdLux.DomeLight)]
    assert lights and domes, f"{where}: the stage does not compose the rig over the dome"
    rigs = [i for i, name in enumerate(named) if "lightcut" in name]
    if rigs:  # the rig over the stage: it is the stronger (earlier) sublayer, and turns the dome's light off
        assert rigs[0] == 0, f"{where}: the rig must come first, over the stage"
        assert UsdLux.DomeLight(domes[0]).GetDiffuseAttr().Get() == 0, where


@pytest.mark.parametrize("snippet", [s for s in USDA if "subLayers" in s[2]], ids=snippet_id)
def test_sublayer_snippet_composes_the_rig_over_the_stage(snippet, samples_copy):
    page, index, body = snippet
    check_sublayer_example(body, samples_copy, f"{page}: usda block {index}")


def test_inline_sublayer_examples_are_usda(samples_copy):
    # The old README's `subLayerPaths = [@rig.usda@, @stage.usda@]` opened as an empty stage, silently.
    for page in PAGES:
        for span in code_spans(page):
            if INLINE_ASSET_LIST.match(span):
                check_sublayer_example(f"#usda 1.0\n(\n    {span}\n)\n", samples_copy, f"{relative(page)}: `{span}`")


# --- Python ---------------------------------------------------------------------------------------------

def test_the_readme_has_python_snippets():
    assert fenced_blocks(README, "python")


@pytest.mark.parametrize("snippet", PYTHON, ids=snippet_id)
def test_python_snippet_runs(snippet, samples_copy):
    page, index, body = snippet
    before = tree_digest(SAMPLES)
    code = compile(body, f"{page} python block {index}", "exec")
    with contextlib.redirect_stdout(io.StringIO()):
        exec(code, {"__name__": "__docs__"})
    assert tree_digest(SAMPLES) == before, f"{page}: python block {index} changed the committed samples"


# --- links and names ----------------------------------------------------------------------------------

def slug(heading: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = heading.strip().lower()
    text = "".join(c for c in text if c in " -_" or unicodedata.category(c)[0] in "LN")
    return text.replace(" ", "-")


def anchors(page: str) -> set[str]:
    return {slug(heading) for heading in HEADING.findall(prose(page))}


@pytest.mark.parametrize("page", PAGES, ids=relative)
def test_relative_links_point_at_existing_files(page):
    for target in LINK.findall(prose(page)):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # https:, mailto: …
            continue
        path, _, anchor = target.partition("#")
        resolved = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
        assert os.path.exists(resolved), f"{relative(page)}: link to {target} points at nothing"
        if anchor and resolved.endswith(".md"):
            assert anchor in anchors(resolved), f"{relative(page)}: link to {target}: no such heading"


def test_the_readme_links_every_page_of_docs():
    linked = {os.path.normpath(os.path.join(REPO, target.partition("#")[0]))
              for target in LINK.findall(prose(README))}
    assert set(PAGES[1:]) <= linked


@pytest.mark.parametrize("page", PAGES, ids=relative)
def test_named_paths_and_modules_exist(page):
    for span in code_spans(page):
        if REPO_PATH.match(span):
            assert os.path.exists(os.path.join(REPO, span)), f"{relative(page)}: `{span}` does not exist"
        elif MODULE_NAME.match(span):
            parts = span.split(".")
            for cut in range(len(parts), 0, -1):  # the longest importable prefix, then attributes
                try:
                    found = importlib.import_module(".".join(parts[:cut]))
                except ModuleNotFoundError:
                    continue
                for attribute in parts[cut:]:
                    assert hasattr(found, attribute), f"{relative(page)}: `{span}` does not exist"
                    found = getattr(found, attribute)
                break


def test_readme_stays_short():
    assert len(text_of(README).splitlines()) <= 300

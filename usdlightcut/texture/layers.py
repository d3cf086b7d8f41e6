"""
The layers of an image file, and which one is the environment
=============================================================

A *layer* is a group of channels of one part that makes an image: ``R``,
``G``, ``B`` (``beauty.R`` … under a prefix), else luminance ``Y`` with the
chroma ``RY``, ``BY`` that are there (``sky.Y`` …). Alpha and other channels
(``Z``, ``N.x``) make no layer. In a multi-part file a part's name names the
layer of its unprefixed channels (part ``beauty`` with ``R``, ``G``, ``B``
is layer ``beauty``) and prefixes the others (``main.beauty``, unless the
prefix is the part's name).

The rule (:func:`choose_layer`), what a compositor shows first:

1.  ``layer`` given: the layer of that name (its full name; or its prefix, or
    its part's name, if that names one layer); else bad input listing them.
2.  A single layer: that one.
3.  The unprefixed channels of a single-part file: the image itself
    (OpenEXR's default layer, Nuke's ``rgba``), whatever passes are beside it.
4.  The layer whose last name, case aside, is ``beauty``, then ``rgba``,
    ``rgb``, ``combined`` (Blender's): what renderers call the whole image.
5.  Otherwise bad input, naming the layers and ``--layer NAME``: the other
    layers are passes (``diffuse``, ``albedo``, ``specular``), views
    (``left``, ``right``) or parts that each carry some of the light or
    another view of it — taking one silently lost 83 % of a dome's energy.

Two layers at the same step (two parts with a ``beauty``) are ambiguous too.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from usdlightcut.errors import BadInputError

__all__ = ["Layer", "layers_of", "choose_layer", "PREFERRED_LAYERS"]

#: Step 4 of the rule: the names of the whole image, first preferred first.
PREFERRED_LAYERS = ("beauty", "rgba", "rgb", "combined")

#: Layer kinds: three colour channels, luminance with chroma, luminance alone.
RGB, LUMINANCE_CHROMA, LUMINANCE = "rgb", "luminance/chroma", "luminance"


@dataclass(frozen=True)
class Layer:
    """
    Attributes
    ----------
    part
        Index of the part that holds it.
    name
        How ``--layer`` names it; "" for the unprefixed channels of a
        single-part file.
    prefix
        Its channels' prefix without the dot ("" if none).
    part_name
        Its part's name ("" in a single-part file).
    kind
        :data:`RGB`, :data:`LUMINANCE_CHROMA` or :data:`LUMINANCE`.
    channels
        The channels to read, in order: R, G, B; Y, RY, BY (those there); Y.
    """

    part: int
    name: str
    prefix: str
    part_name: str
    kind: str
    channels: tuple[str, ...]

    @property
    def description(self) -> str:
        """The channels read, e.g. ``"R,G,B"`` or ``"sky.Y,sky.RY,sky.BY"``."""
        return ",".join(self.channels)

    @property
    def shown(self) -> str:
        """The name in messages; the unprefixed layer by its channels."""
        return self.name or f"(unprefixed {self.description})"


def _layer_name(prefix: str, part_name: str) -> str:
    if not part_name or prefix == part_name:
        return prefix
    return f"{part_name}.{prefix}" if prefix else part_name


def layers_of(parts: Sequence[tuple[str, Sequence[str]]]) -> list[Layer]:
    """
    The layers of a file's parts, given as (part name, channel names).

    Examples
    --------
    >>> [(l.name, l.kind) for l in layers_of([("", ["A", "B", "G", "R", "Z", "albedo.R", "albedo.G", "albedo.B"])])]
    [('', 'rgb'), ('albedo', 'rgb')]
    >>> [l.description for l in layers_of([("", ["sky.BY", "sky.RY", "sky.Y", "depth.Y", "Z"])])]
    ['depth.Y', 'sky.Y,sky.RY,sky.BY']
    >>> [l.name for l in layers_of([("beauty", ["R", "G", "B"]), ("passes", ["albedo.R", "albedo.G", "albedo.B"])])]
    ['beauty', 'passes.albedo']
    """
    multipart = len(parts) > 1
    found = []
    for index, (part_name, names) in enumerate(parts):
        part_name = (part_name or f"part{index}") if multipart else ""
        present = set(names)
        for prefix in sorted({name.rpartition(".")[0] for name in names}):
            dot = prefix + "." if prefix else ""
            rgb = tuple(dot + c for c in "RGB")
            if present.issuperset(rgb):
                kind, channels = RGB, rgb
            elif dot + "Y" in present:
                chroma = tuple(dot + c for c in ("RY", "BY") if dot + c in present)
                kind, channels = (LUMINANCE_CHROMA if chroma else LUMINANCE), (dot + "Y",) + chroma
            else:
                continue
            found.append(Layer(index, _layer_name(prefix, part_name), prefix, part_name, kind, channels))
    return found


def _named(layers: list[Layer], wanted: str) -> list[Layer]:
    exact = [layer for layer in layers if layer.name == wanted]
    if exact:
        return exact
    return [layer for layer in layers if wanted and wanted in (layer.prefix, layer.part_name)]


def _by_the_rule(layers: list[Layer], multipart: bool) -> list[Layer]:
    """The layers the first step of the rule that applies keeps (steps 3 and 4)."""
    if not multipart:
        unprefixed = [layer for layer in layers if not layer.prefix]
        if unprefixed:
            return unprefixed
    for preferred in PREFERRED_LAYERS:
        named = [layer for layer in layers if layer.name.rpartition(".")[2].lower() == preferred]
        if named:
            return named
    return layers


def choose_layer(parts: Sequence[tuple[str, Sequence[str]]], name: str, layer: str | None = None) -> Layer:
    """
    The layer to read by the rule of this module; ``name`` names the file
    in messages.

    Raises
    ------
    BadInputError
        No layer at all; ``layer`` names none (or several); several layers
        and none the main one.

    Examples
    --------
    >>> choose_layer([("", ["albedo.R", "albedo.G", "albedo.B", "beauty.R", "beauty.G", "beauty.B"])], "x.exr").name
    'beauty'
    >>> choose_layer([("", ["R", "G", "B", "rgba.R", "rgba.G", "rgba.B"])], "x.exr").description
    'R,G,B'
    >>> try:
    ...     choose_layer([("", ["a.R", "a.G", "a.B", "b.R", "b.G", "b.B"])], "x.exr")
    ... except BadInputError as error:
    ...     print(error)
    texture 'x.exr' has several layers and none is the whole image (a, b): choose one with --layer NAME
    """
    layers = layers_of(parts)
    if not layers:
        found = sorted(n for _, names in parts for n in names)
        raise BadInputError(f"texture {name!r} has no RGB or Y channels (found: {', '.join(found) or 'none'})")
    listed = ", ".join(layer.shown for layer in layers)
    if layer is not None:
        candidates = _named(layers, layer)
        if not candidates:
            raise BadInputError(f"texture {name!r} has no layer {layer!r} (its layers: {listed})")
        if len(candidates) > 1:
            raise BadInputError(f"texture {name!r}: --layer {layer!r} names several layers "
                                f"({', '.join(c.shown for c in candidates)}); give the full name")
        return candidates[0]
    candidates = layers if len(layers) == 1 else _by_the_rule(layers, multipart=len(parts) > 1)
    if len(candidates) > 1:
        shown = listed if len(candidates) == len(layers) else ", ".join(c.shown for c in candidates)
        raise BadInputError(f"texture {name!r} has several layers and none is the whole image ({shown}): "
                            "choose one with --layer NAME")
    return candidates[0]

"""
Every file a conversion writes, checked before and written whole
================================================================

-   :func:`check_outputs`: before any work, every planned output is
    writable, distinct and not the input stage.
-   :func:`write_outputs`: the rig layer (with its LOD variants), the
    ``--sublayer`` wrapper, the MaxScript, the JSON and the previews: every
    content built first, then all written as one
    :class:`usdlightcut.writers.files.OutputTransaction`, so that a failing
    output (a full disk, a preview that cannot be encoded, SIGTERM) leaves
    none of them, and every file of an earlier run as it was.
-   :class:`RigRecord`: what the outputs record of the conversion.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from usdlightcut.core.colour import COLOR_SPACES, USD_LABELS
from usdlightcut.core.cut import CutResult, angle_rule
from usdlightcut.core.lights import lights_from_regions
from usdlightcut.core.methods import method_named
from usdlightcut.core.profiles import Profile, authored_animation, authored_lights
from usdlightcut.core.projection.reduction import texture_region
from usdlightcut.core.sampling import SummedAreaTable, sample_regions
from usdlightcut.errors import BadInputError
from usdlightcut.options import ConvertOptions
from usdlightcut.paths import portable_path, preview_step_paths
from usdlightcut.texture import Texture
from usdlightcut.usd.layer import build_rig_layer
from usdlightcut.usd.wrapper import build_wrapper_layer, sublayer_path
from usdlightcut.usd.dome import DomeSource, dome_inputs_hash
from usdlightcut.version import __version__
from usdlightcut.writers import check_output, rig_json, rig_maxscript
from usdlightcut.writers.files import OutputTransaction
from usdlightcut.writers.maxscript import DEFAULT_RADIUS
from usdlightcut.writers.preview import DEFAULT_WIDTH, preview_image, preview_png
from usdlightcut.writers.residual import residual_exr

__all__ = ["RigRecord", "check_outputs", "checked_light_range", "write_outputs"]

#: Largest value a UsdLux ``float`` input holds.
FLOAT32_MAX = float(np.finfo(np.float32).max)


def check_outputs(stage_path: str, planned: list[tuple[str, str]], *, force: bool) -> list[tuple[str, str]]:
    """
    Every output ``(path, kind)`` checked before anything is written:
    writable, distinct, not the input, and a wrapper whose sublayers USD
    finds. ``planned`` is :meth:`ConvertOptions.planned_outputs`: the rig
    layer first, then the wrapper if any (the only other layer).
    """
    seen: set[str] = set()
    for path, kind in planned:
        real = os.path.realpath(path)
        if real == os.path.realpath(stage_path):
            raise BadInputError(f"output {path!r} is the input stage; usdlightcut never edits its input")
        if real in seen:
            raise BadInputError(f"two outputs are the same file {path!r}")
        seen.add(real)
        check_output(path, kind, force=force)
    layers = [path for path, kind in planned if kind == "layer"]
    for wrapper in layers[1:]:
        for sublayer in (layers[0], stage_path):
            sublayer_path(sublayer, wrapper)
    return list(planned)


@dataclass(frozen=True)
class RigRecord:
    """What a conversion's outputs record of it, beside the lights."""

    stage_path: str
    dome: DomeSource
    options: ConvertOptions  #: checked
    n: int  #: the N written (the budget's choice with ``-n auto``)
    digest: str  #: the texture's hash
    color_space: tuple  #: ``(name, luminance weights, where the name came from)``
    budget: dict  #: how N and the dome mode were chosen (``nRule``, ``tolerance`` …)
    stage_metadata: dict  #: the source stage's upAxis, metersPerUnit, defaultPrim and time rates, for the rig layer

    def metadata(self, result: CutResult, beside: str) -> dict:
        """Provenance, with the source stage relative to the file it goes in."""
        dome, options = self.dome, self.options
        return {
            "version": __version__,
            "sourceStage": portable_path(self.stage_path, os.path.dirname(os.path.abspath(beside))),
            "sourceDome": dome.path,
            "textureAsset": dome.texture_asset,
            "n": int(self.n),
            "regions": len(result.regions),
            "lights": len(result.lights),
            "method": options.method,
            "angleRule": angle_rule(options.angle),
            "luminance": ",".join(f"{w:.6f}" for w in self.color_space[1]),
            "colorSpace": self.color_space[0],
            "colorSpaceSource": self.color_space[2],
            "time": "earliest" if dome.time is None else f"{dome.time:g}",
            "animatedSamples": len(dome.animated_times),
            "badTexels": options.bad_texels,
            "domeMode": options.dome_mode,
            "profile": options.profile,
            **self.budget,
        }

    def provenance(self, count: int, cut: CutResult) -> dict:
        """What each rig (and each LOD variant) records for ``check``."""
        return {**self._shared(), "n": int(count), "regions": len(cut.regions), "lights": len(cut.lights)}

    def _shared(self) -> dict:
        options = self.options
        return {
            "sourceDome": self.dome.path,
            "textureAsset": self.dome.texture_asset,
            "textureHash": self.digest,
            "domeHash": dome_inputs_hash(self.dome),
            "method": options.method,
            "angleRule": angle_rule(options.angle),
            "colorSpace": self.color_space[0],
            "domeMode": options.dome_mode,
            "toolVersion": __version__,
        }


def _residual_entries(record: RigRecord, residual, output: str) -> tuple[dict | None, dict]:
    """The layer's dome texture override and the metadata of ``--dome-mode residual`` (None, {} otherwise)."""
    if residual is None:
        return None, {}
    path = record.options.residual_path(record.stage_path)
    file = portable_path(path, os.path.dirname(os.path.abspath(output)), anchored=True)
    keys = record.options.keys
    return ({"file": file, "format": residual.texture_format},
            {"residualTexture": file, "residualDigest": residual.digest, "keyRule": "default" if keys is None
             else f"count {keys}", "keys": len(residual.result.lights)})


def _rig_layer(record: RigRecord, result: CutResult, renderer: Profile, animation: dict | None,
               levels: dict[int, CutResult], output: str, residual=None):
    """The rig layer of ``result``, with a LOD variant per level of ``levels`` (N → its rig; ``--variants``)."""
    dome, options, n = record.dome, record.options, record.n
    variants = list(levels)
    lod = None
    if variants:
        lod = {f"n{count}": (authored_lights(renderer, cut.lights, dome), record.provenance(count, cut))
               for count, cut in levels.items()}
    shared = record._shared()
    texture_override, residual_metadata = _residual_entries(record, residual, output)
    return build_rig_layer(
        dome.path,
        authored_lights(renderer, result.lights, dome),
        parent_to_world=dome.parent_to_world,
        dome_mode=options.dome_mode,
        animation=authored_animation(renderer, animation),
        stage_metadata=record.stage_metadata,
        metadata={**record.metadata(result, output), "textureHash": shared["textureHash"],
                  "domeHash": shared["domeHash"], **({"variants": ",".join(map(str, variants))} if variants else {}),
                  **residual_metadata},
        provenance=record.provenance(n, result),
        variants=lod,
        default_variant=(f"n{n}" if variants and n in variants else None),
        emission={
            # What the dome gives diffuse and specular surfaces, as the renderer reads it.
            "diffuse": dome.diffuse if renderer.dome_multipliers else 1.0,
            "specular": dome.specular if renderer.dome_multipliers else 1.0,
            "carried": dome.carried,
            "schemas": dome.applied_schemas,
            # Only a Gf.ColorSpace name goes on the lights' colours.
            "colorSpace": USD_LABELS.get(COLOR_SPACES.get(record.color_space[0].lower(), "")),
        },
        extension=os.path.splitext(output)[1].lstrip(".") or "usda",
        residual=texture_override,
    )


def _previews(record: RigRecord, rgb: np.ndarray, result: CutResult, table: SummedAreaTable) -> list[tuple[str, bytes]]:
    """``(path, PNG)`` of the ``--preview`` picture of the cut, and with ``--steps`` of each round of splitting."""
    dome, options = record.dome, record.options
    width = options.preview_width or DEFAULT_WIDTH
    pictures = [(options.preview, preview_png(preview_image(rgb, result.regions, result.lights,
                                                            rotation=dome.rotation, width=width)))]
    if not options.steps:
        return pictures
    factor = rgb.shape[0] // table.shape[0]  # the table is of the map the regions are cut from
    for k, path in preview_step_paths(options.preview):
        regions = [texture_region(region, factor)
                   for region in sample_regions(table, 2**k, method_named(options.method).sampler)]
        lights = lights_from_regions(rgb, regions, scale=dome.radiance_scale, luminance_weights=record.color_space[1],
                                     rotation=dome.rotation, angle=options.angle)
        pictures.append((path, preview_png(preview_image(rgb, regions, lights, rotation=dome.rotation, width=width))))
    return pictures


def _texts(record: RigRecord, texture, result: CutResult, residual=None) -> list[tuple[str, str]]:
    """``(path, text)`` of the MaxScript and the JSON asked for (naming the residual texture, if any)."""
    options, up_axis = record.options, record.dome.up_axis
    texts = []

    def metadata(path: str) -> dict:
        return {**record.metadata(result, path), **_residual_entries(record, residual, path)[1]}

    if options.maxscript:
        texts.append((options.maxscript, rig_maxscript(
            result.lights, metadata=metadata(options.maxscript), up_axis=up_axis,
            radius=DEFAULT_RADIUS if options.radius is None else options.radius, multiplier=options.multiplier)))
    if options.json_path:
        height, width = texture.shape
        texts.append((options.json_path, rig_json(result.lights, metadata=metadata(options.json_path),
                                                  up_axis=up_axis, texture_size=(width, height))))
    return texts


def checked_light_range(result: CutResult, dome: DomeSource) -> None:
    """Refuse lights beyond or below what a float ``inputs:intensity`` holds."""
    brightest = max((light.intensity for light in result.lights), default=0.0)
    if brightest > FLOAT32_MAX:
        raise BadInputError(
            f"{dome.path}: a light would need intensity {brightest:.3g}, beyond a float "
            "inputs:intensity; lower the dome's intensity or exposure"
        )
    # Underflow, the mirror case: a channel whose E⊥ a float intensity·colour can no longer carry is lost light.
    for light in result.lights:
        carried = np.float32(light.intensity) * np.asarray(light.color, np.float32)
        if np.any((light.illuminance > 0) & ~(carried > 0)):
            raise BadInputError(
                f"{dome.path}: a light would need intensity {light.intensity:.3g}, below a float "
                "inputs:intensity (its light would be lost); raise the dome's intensity or exposure"
            )


def write_outputs(record: RigRecord, stage, texture: Texture, result: CutResult, table: SummedAreaTable, *,
                  animation: dict | None, levels: dict[int, CutResult] | None = None, residual=None) -> None:
    """
    Every output of the conversion ``record``: all of them, or (on any
    failure, a :class:`BadInputError` for a failing write) none, every file
    of an earlier run left as it was. ``texture``: the dome's, latlong (its
    texels read only for previews). ``levels``: the rig of each
    ``--variants`` N, in the order listed; ``residual``: the
    :class:`usdlightcut.residual_rig.ResidualRig` of ``--dome-mode residual``,
    whose texture is written with the rig.
    """
    options, stage_path = record.options, record.stage_path
    output, wrapper = options.output_path(stage_path), options.wrapper_path(stage_path)
    # Every content first: the temporaries exist only while they are written.
    rig = _rig_layer(record, result, options.renderer(), animation, levels or {}, output, residual)
    layers = [(wrapper, build_wrapper_layer(stage.GetRootLayer(), stage_path, output, wrapper))] if wrapper else []
    texts = _texts(record, texture, result, residual)
    pictures = _previews(record, texture.rgb, result, table) if options.preview else []
    with OutputTransaction() as transaction:
        for path, picture in pictures:
            transaction.add_bytes(picture, path)
        for path, text in texts:
            transaction.add_text(text, path)
        for path, layer in layers:
            transaction.add_layer(layer, path)
        if residual is not None:
            transaction.add(options.residual_path(stage_path),
                            residual_exr(residual.residual, pixel_type=residual.pixel_type,
                                         chromaticities=residual.chromaticities))
        # The rig last, renamed last: a new rig means every output is in place.
        transaction.add_layer(rig, output)
        transaction.commit()

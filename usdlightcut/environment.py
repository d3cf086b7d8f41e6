"""
A dome's texture as the cut and the evaluator need it
=====================================================

:func:`load_environment` reads the texture of a dome (a
:class:`usdlightcut.usd.dome.DomeSource`) — from its file, or through the
asset resolver inside a package — hashes its bytes (a file's while it
decodes), finds its layout and colour space, and resamples it to latlong. A constant dome (no texture)
is a small uniform map.

With the dome cache (:mod:`usdlightcut.cache`), what a decode learnt of a
texture file (its size, channels, bad texels, layout …) is kept under the
hash of its bytes, and the file's state (size, times, inode) under its
path. A later run that finds both hashes the file first — never trusting
its state — and, when the bytes are the same, decodes the pixels only if
something reads them (:class:`~usdlightcut.texture.DeferredTexture`): a
conversion whose cuts and choice come from the cache then costs a hash.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import threading
from dataclasses import dataclass, field, replace
from time import perf_counter

import numpy as np

from usdlightcut.core.colour import resolve_color_space
from usdlightcut.core.cut import CutResult
from usdlightcut.core.projection.reduction import ExactCentroids, reduced_latlong, reduction_factor
from usdlightcut.core.projection.resample import detect_layout, to_latlong
from usdlightcut.errors import BadInputError, require_file
from usdlightcut.progress import Progress
from usdlightcut.texture import DeferredTexture, Texture, constant_texture, load_texture
from usdlightcut.texture.hygiene import BAD_KINDS
from usdlightcut.usd.stage import read_texture_bytes
from usdlightcut.version import code_digest

__all__ = ["Environment", "load_environment", "texture_hash", "bad_texel_warning"]

#: Bytes of a texture file read at a time to hash it.
HASH_CHUNK = 1 << 20

#: The dome cache's kinds of this module: a file's state → the hash of its
#: bytes; the hash (and how it is read) → what its decode found.
SEEN_KIND, FACTS_KIND = "texture-seen", "texture-facts"


@dataclass
class Environment:
    """A dome's texture as the cut and the evaluator need it: latlong, linear, with its colour space."""

    texture: Texture  #: its ``rgb`` resampled to latlong when the layout is another
    digest: str  #: :func:`texture_hash` of the bytes read
    layout: str
    layout_reason: str
    color_space: tuple  #: ``(name, luminance weights, where the name came from)``
    timings: dict[str, float] = field(default_factory=dict)
    _centroids: dict = field(default_factory=dict, repr=False)  # ExactCentroids, by luminance weights

    @property
    def cut_factor(self) -> int:
        """By how much :attr:`cut_map` is reduced (:func:`~usdlightcut.core.projection.reduction.reduction_factor`)."""
        return reduction_factor(*self.texture.shape)

    @functools.cached_property
    def cut_map(self) -> np.ndarray:
        """
        The latlong map the regions are cut from: the texture's, or above
        :data:`~usdlightcut.core.projection.reduction.CUT_ROWS` rows its
        energy-exact reduction (:mod:`usdlightcut.core.projection.reduction`),
        made when first asked for (timed as ``timings["reduction"]``).
        """
        if self.cut_factor == 1:
            return self.texture.rgb
        start = perf_counter()
        reduced = reduced_latlong(self.texture.rgb, self.cut_factor)
        self.timings["reduction"] = self.timings.get("reduction", 0.0) + perf_counter() - start
        return reduced

    def exact_centroids(self, result: CutResult, luminance_weights, scale, rotation) -> CutResult:
        """
        ``result``, cut from :attr:`cut_map`, each light turned to its
        region's energy centroid in the texture
        (:class:`~usdlightcut.core.projection.reduction.ExactCentroids`, made
        once), timed in its ``timings["exact centroids"]``; ``result`` itself
        when the map is not reduced.
        """
        if self.cut_factor == 1:
            return result
        start = perf_counter()
        weights = np.asarray(luminance_weights, np.float64) * np.asarray(scale, np.float64)
        key = weights.tobytes()
        if key not in self._centroids:
            self._centroids[key] = ExactCentroids(self.texture.rgb, self.cut_map, self.cut_factor, weights)
        lights = self._centroids[key].turned(result.lights, rotation)
        return replace(result, lights=lights, timings={**result.timings, "exact centroids": perf_counter() - start})


def _in_package(dome) -> bool:
    """A texture inside a package (``scene.usdz[sky.exr]``), read through the asset resolver."""
    return dome.texture_path.endswith("]") and not os.path.exists(dome.texture_path)


def _load_dome_texture(dome, bad_texels: str, layer: str | None) -> Texture:
    if not dome.texture_asset:
        return constant_texture()
    if not _in_package(dome):
        return load_texture(dome.texture_path, name=dome.texture_asset, bad_texels=bad_texels, layer=layer)
    if not dome.texture_path.lower().rstrip("]").endswith(".exr"):
        raise BadInputError(f"texture {dome.texture_asset!r}: inside a package, only OpenEXR (.exr) is read")
    return load_texture(read_texture_bytes(dome.texture_path), name=dome.texture_asset, bad_texels=bad_texels,
                        layer=layer)


def _file_status(dome) -> os.stat_result | None:
    """``os.stat`` of a plain texture file (not a package's, not a constant dome), or None."""
    if not dome.texture_asset or _in_package(dome):
        return None
    try:
        return os.stat(dome.texture_path)
    except OSError:
        return None


def _texture_state(dome):
    """What tells a texture file changed: size, modification and change times (no utime resets the latter), inode."""
    status = _file_status(dome)
    return None if status is None else (status.st_size, status.st_mtime_ns, status.st_ctime_ns, status.st_ino)


def texture_hash(dome) -> str:
    """SHA-256 of the dome texture's bytes ("" for a constant dome)."""
    if not dome.texture_asset:
        return ""
    digest = hashlib.sha256()
    if _in_package(dome):
        digest.update(read_texture_bytes(dome.texture_path))
        return digest.hexdigest()
    require_file(dome.texture_path, "texture", dome.texture_asset)
    try:
        # Into one buffer, reused: no new bytes per chunk, and no mapping that would count
        # the whole file in the process's memory while a 16K map decodes beside it.
        buffer = bytearray(HASH_CHUNK)
        view = memoryview(buffer)
        with open(dome.texture_path, "rb", buffering=0) as stream:
            while size := stream.readinto(buffer):
                digest.update(view[:size])
    except OSError as error:
        raise BadInputError(f"cannot read texture {dome.texture_asset!r}: {error.strerror}") from None
    return digest.hexdigest()


def _texture_and_hash(dome, bad_texels: str, layer: str | None) -> tuple[Texture, str]:
    """
    The dome's texture and :func:`texture_hash`, the hash in a thread while
    the texture decodes: both let go of the GIL, so on two cores the hash
    costs no time. The errors are those of hashing first, then decoding.
    """
    if not dome.texture_asset or _in_package(dome):
        digest = texture_hash(dome)
        return _load_dome_texture(dome, bad_texels, layer), digest
    hashed: dict = {}

    def hash_texture():
        try:
            hashed["digest"] = texture_hash(dome)
        except BaseException as error:  # raised in the caller's thread, below
            hashed["error"] = error

    thread = threading.Thread(target=hash_texture, name="usdlightcut texture hash", daemon=True)
    thread.start()
    texture = failure = None
    try:
        texture = _load_dome_texture(dome, bad_texels, layer)
    except BadInputError as error:
        failure = error
    finally:
        thread.join()
    if "error" in hashed:
        raise hashed["error"]
    if failure is not None:
        raise failure
    return texture, hashed["digest"]


def bad_texel_warning(counts: dict, policy: str) -> list[str]:
    """What became of the texture's NaN, infinite and negative texels, in words, if it had any."""
    if not counts.get("any"):
        return []
    kinds = ", ".join(f"{counts[kind]} {kind}" for kind in BAD_KINDS if counts.get(kind))
    rule = "set to 0" if policy == "zero" else "clamped (+inf to the largest finite value, the rest to 0)"
    return [f"{counts['any']} bad texel(s) ({kinds}) {rule}; see --bad-texels"]


def _changed(dome) -> BadInputError:
    return BadInputError(f"texture {dome.texture_asset!r} changed while it was being read; run again")


def _latlong(dome, rgb: np.ndarray, layout: str) -> np.ndarray:
    """The texels of another ``layout`` resampled to latlong; a map that layout cannot hold is bad input."""
    try:
        return to_latlong(rgb, layout)
    except ValueError as error:
        raise BadInputError(f"texture {dome.texture_asset!r}: {error}") from None


def _layout(dome, texture) -> tuple[str, str]:
    """The texture's layout and why: as authored, or what ``automatic`` finds."""
    if dome.texture_format != "automatic":
        return dome.texture_format, "inputs:texture:format"
    if not dome.texture_asset:
        return "latlong", "constant dome"
    if texture.envmap == "cube":
        raise BadInputError(
            f"texture {dome.texture_asset!r} is an OpenEXR cube map (envmap header): "
            "that layout is not supported; author inputs:texture:format"
        )
    height, width = texture.shape
    return detect_layout(height, width, texture.envmap)


def load_environment(dome, *, bad_texels: str = "zero", colorspace: str | None = None, layer: str | None = None,
                     progress: Progress | None = None, cache=None) -> Environment:
    """
    Read the texture of ``dome`` (:func:`usdlightcut.usd.dome.read_dome`),
    find its layout and colour space, and resample it to latlong. ``layer``:
    the EXR layer (or part) to read, else the one the rule of
    :mod:`usdlightcut.texture` chooses. ``cache``: an
    :class:`~usdlightcut.cache.ArrayCache` that remembers the file (see the
    module docstring); its texture is then a
    :class:`~usdlightcut.texture.DeferredTexture` when the file's bytes are
    those of an earlier run.

    Raises
    ------
    BadInputError
        An unreadable or unsupported texture, or one that changed while it
        was read.
    """
    progress = progress or Progress(enabled=False)
    remembered = _remembered_environment(dome, cache, bad_texels, colorspace, layer)
    if remembered is not None:
        return remembered
    timings = {}
    start = perf_counter()
    with progress.step("loading texture"):
        before = _texture_state(dome)
        texture, digest = _texture_and_hash(dome, bad_texels, layer)
        if _texture_state(dome) != before:
            raise _changed(dome)
    layout, layout_reason = _layout(dome, texture)
    color_space = resolve_color_space(colorspace, dome.texture_color_space, texture.chromaticities)
    timings["texture"] = perf_counter() - start
    if layout != "latlong":
        start = perf_counter()
        with progress.step(f"resampling the {layout} map to latlong"):
            texture.rgb = _latlong(dome, texture.rgb, layout)
        timings["resample"] = perf_counter() - start
    _remember(dome, cache, bad_texels, layer, texture, digest, layout, layout_reason)
    return Environment(texture, digest, layout, layout_reason, color_space, timings)


def _file_state(dome) -> dict | None:
    """The state of a plain texture file as a cache key (:func:`_file_status`), or None."""
    status = _file_status(dome)
    if status is None:
        return None
    return {"path": os.path.abspath(dome.texture_path), "size": status.st_size, "modified": status.st_mtime_ns,
            "changed": status.st_ctime_ns, "inode": status.st_ino}


def _facts_key(digest: str, dome, bad_texels: str, layer: str | None) -> dict:
    # The extension too: it chooses the reader (OpenEXR, or OpenImageIO) of the same bytes.
    return {"texture": digest, "extension": os.path.splitext(dome.texture_path)[1].lower(),
            "format": dome.texture_format, "badTexels": bad_texels, "layer": layer, "code": code_digest()}


def _remember(dome, cache, bad_texels: str, layer: str | None, texture: Texture, digest: str, layout: str,
              layout_reason: str) -> None:
    """Keep what this decode found of the file, and the file's state, for the next run (:func:`_remembered_environment`)."""
    state = _file_state(dome) if cache is not None and cache.enabled else None
    if state is None:
        return
    facts = {"shape": list(texture.shape), "channels": texture.channels, "envmap": texture.envmap,
             "badTexels": texture.bad_texels, "chromaticities": texture.chromaticities, "layer": texture.layer,
             "part": texture.part, "pixelType": texture.pixel_type, "layout": layout, "layoutReason": layout_reason}
    if cache.put(FACTS_KIND, _facts_key(digest, dome, bad_texels, layer), {"facts": _json_bytes(facts)}):
        cache.put(SEEN_KIND, state, {"digest": _json_bytes(digest)})


def _json_bytes(value) -> np.ndarray:
    return np.frombuffer(json.dumps(value, sort_keys=True).encode(), np.uint8)


def _remembered_environment(dome, cache, bad_texels: str, colorspace: str | None, layer: str | None):
    """
    The environment of a file an earlier run decoded, its pixels deferred,
    if the cache remembers its state and its facts and its bytes hash as
    they did then; else None (decode it).
    """
    state = _file_state(dome) if cache is not None and cache.enabled else None
    seen = None if state is None else cache.get(SEEN_KIND, state)
    if seen is None:
        return None
    digest = json.loads(bytes(seen["digest"]).decode())
    found = cache.get(FACTS_KIND, _facts_key(digest, dome, bad_texels, layer))
    if found is None:
        return None
    start = perf_counter()
    before = _texture_state(dome)
    if texture_hash(dome) != digest:
        return None  # new bytes under the same state: decoded as any new file
    if _texture_state(dome) != before:
        raise _changed(dome)
    facts = json.loads(bytes(found["facts"]).decode())

    def load() -> np.ndarray:
        # Hashed again beside the decode (as a cold run does): the pixels are those of the bytes remembered.
        texture, decoded_digest = _texture_and_hash(dome, bad_texels, layer)
        if decoded_digest != digest or _texture_state(dome) != before:
            raise _changed(dome)
        return texture.rgb if facts["layout"] == "latlong" else _latlong(dome, texture.rgb, facts["layout"])

    chromaticities = None if facts["chromaticities"] is None else tuple(facts["chromaticities"])
    texture = DeferredTexture(facts["shape"], load, channels=facts["channels"], envmap=facts["envmap"],
                              bad_texels=facts["badTexels"], chromaticities=chromaticities, layer=facts["layer"],
                              part=facts["part"], pixel_type=facts["pixelType"])
    color_space = resolve_color_space(colorspace, dome.texture_color_space, texture.chromaticities)
    return Environment(texture, digest, facts["layout"], facts["layoutReason"], color_space,
                       {"texture": perf_counter() - start})

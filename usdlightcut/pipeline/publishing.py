"""
The publishing hook: :func:`publish` a rig only when it is stale
================================================================

A publish regenerates the rig only when :func:`usdlightcut.pipeline.check_rig`
finds it stale or missing (or an extra output asked for does not exist yet);
otherwise it touches nothing, byte for byte. Two publishers of one rig at
once are serialised by a lock file beside the rig (``filelock``), and the
second one checks again under the lock before converting: it finds the
first one's rig and writes nothing.
"""

from __future__ import annotations

import contextlib
import os
from dataclasses import dataclass


from usdlightcut.budget import DEFAULT_MAX_N
from usdlightcut.orchestration import convert
from usdlightcut.core.cut import ANGLE_RULE
from usdlightcut.core.methods import DEFAULT_METHOD
from usdlightcut.core.profiles import DEFAULT_PROFILE
from usdlightcut.errors import BadInputError
from usdlightcut.paths import default_output_path
from usdlightcut.pipeline.check import CHECK_PARAMETERS, asked_dome_mode, check_rig
from usdlightcut.pipeline.provenance import RECORDED_DEFAULTS, read_provenance

__all__ = ["PublishResult", "publish", "LOCK_TIMEOUT"]

#: Seconds a publisher waits for another one's conversion of the same rig.
#: A 16K map at ``-n auto`` converts in about a minute on one core: ten
#: minutes is a publisher that hangs, not one at work (a crashed one releases
#: its lock with its process).
LOCK_TIMEOUT = 600.0

#: Outputs of :func:`usdlightcut.convert` besides the rig layer.
_EXTRA_OUTPUTS = ("maxscript", "json_path", "preview")


@dataclass
class PublishResult:
    """
    What :func:`publish` did: ``action`` is ``"unchanged"`` (nothing
    written), ``"created"`` (there was no rig) or ``"regenerated"``.
    """

    action: str
    rig_path: str
    reasons: list[str]
    conversion: object | None = None

    @property
    def wrote(self) -> bool:
        return self.action != "unchanged"


@contextlib.contextmanager
def _publish_lock(rig_path: str, timeout: float):
    """
    An exclusive lock for regenerating ``rig_path``: the file
    ``.<name>.lock`` beside it, made only when a conversion is needed and
    left there (waiters must share one file: a third publisher locking a
    new one while the second holds the old would convert again).

    Raises
    ------
    BadInputError
        The rig's folder does not exist or is not writable, or another
        publisher held the lock for more than ``timeout`` seconds.
    """
    # Imported here: filelock pulls in asyncio (~40 ms), which every other command would pay at start.
    from filelock import FileLock, Timeout

    folder, name = os.path.split(os.path.abspath(rig_path))
    if not os.path.isdir(folder):  # filelock would create it: a typo in the path must not
        raise BadInputError(f"output directory {folder!r} does not exist")
    lock = FileLock(os.path.join(folder, f".{name}.lock"), timeout=timeout)
    try:
        lock.acquire()
    except Timeout:
        raise BadInputError(
            f"another publisher has been writing {rig_path!r} for over {timeout:g} s (lock {lock.lock_file!r})"
        ) from None
    except OSError as error:
        raise BadInputError(f"cannot write to {folder!r}: {error.strerror}") from None
    try:
        yield
    finally:
        lock.release()


def _convert_arguments(dome_path: str, recorded: dict, asked: dict, options: dict,
                       rig_folder: str | None = None) -> dict:
    """
    The keywords of :func:`usdlightcut.convert` for regenerating a rig that
    recorded ``recorded``: what was ``asked``, else the rig's own values
    (else the defaults of a new rig), and the other ``options``.
    ``rig_folder``: where the rig is (its residual texture is recorded
    relative to it).
    """
    options = dict(options)
    angle, variants, n = asked.get("angle"), asked.get("variants"), asked.get("n")
    tolerance, dome_mode = asked.get("tolerance"), asked.get("dome_mode")
    rule = recorded.get("angleRule", ANGLE_RULE)
    if angle is None:
        angle = float(rule.split()[1]) if rule.startswith("fixed ") else None
    elif angle == ANGLE_RULE:
        angle = None
    if variants is None and recorded.get("variants"):
        variants = [int(v) for v in str(recorded["variants"]).split(",")]
    if n is None:
        automatic = not recorded or recorded.get("nRule") == "auto" or tolerance is not None
        n = "auto" if automatic else int(recorded["n"])
    max_n = options.pop("max_n", None)
    if n == "auto" and recorded.get("nRule") == "auto":
        tolerance = float(recorded["tolerance"]) if tolerance is None else tolerance
        max_n = int(recorded.get("maxN", DEFAULT_MAX_N)) if max_n is None else max_n
    if dome_mode is None and recorded and recorded.get("domeModeRule", "asked") == "asked":
        dome_mode = recorded.get("domeMode", RECORDED_DEFAULTS["domeMode"])
    # A colour space the rig was given (not read from the texture) is asked again.
    given_colorspace = recorded.get("colorSpace") if recorded.get("colorSpaceSource") == "--colorspace" else None
    if dome_mode == "residual":  # key lights, not N: their rule and the residual's place again
        n, variants = "auto", None
        key_rule = str(recorded.get("keyRule", "default"))
        options.setdefault("keys", int(key_rule.split()[1]) if key_rule.startswith("count ") else None)
        if recorded.get("residualTexture") and rig_folder is not None:
            options.setdefault("residual_texture", os.path.join(rig_folder, recorded["residualTexture"]))
    return dict(
        options,
        dome=dome_path,
        n=n,
        tolerance=tolerance if n == "auto" else None,
        max_n=max_n if n == "auto" else None,
        method=asked.get("method") or recorded.get("method") or DEFAULT_METHOD,
        angle=angle,
        dome_mode=dome_mode,
        profile=asked.get("profile") or recorded.get("profile", DEFAULT_PROFILE),
        variants=variants,
        bad_texels=asked.get("bad_texels") or recorded.get("badTexels", RECORDED_DEFAULTS["badTexels"]),
        colorspace=options.pop("colorspace", None) or given_colorspace,
    )


def publish(stage_path: str, rig_path: str | None = None, *, lock_timeout: float = LOCK_TIMEOUT,
            **options) -> PublishResult:
    """
    Make sure the rig of ``stage_path`` is up to date: convert only when
    :func:`usdlightcut.pipeline.check_rig` finds it stale or missing, or an
    extra output asked for (``maxscript``, ``json_path``, ``preview``) does
    not exist yet; otherwise write nothing.

    Parameters
    ----------
    stage_path
        The source stage.
    rig_path
        The rig layer (default ``<stage>.lightcut.usda``).
    lock_timeout
        Seconds to wait for another publisher of the same rig
        (:data:`LOCK_TIMEOUT`).
    **options
        The parameters of :func:`usdlightcut.pipeline.check_rig` (``dome``,
        ``n``, ``method``, ``angle``, ``keep_dome``, ``dome_mode``,
        ``variants``, ``bad_texels``, ``tolerance``, ``profile``): those not
        given keep the existing rig's (or the defaults for a new rig) — an
        automatic N stays automatic at its tolerance, ``angle="spread"``
        returns to the spread rule, a dome mode chosen from the scene is
        chosen again; and any other keyword of :func:`usdlightcut.convert`
        but ``output``.

    Raises
    ------
    BadInputError
        As :func:`usdlightcut.convert`; or the rig's folder does not exist,
        or another publisher held the lock for over ``lock_timeout`` seconds.
    """
    if "output" in options:
        raise TypeError("publish() takes the rig's path as rig_path, not output")
    rig_path = rig_path or default_output_path(stage_path)
    asked = {key: options.pop(key) for key in CHECK_PARAMETERS if key in options}
    asked["dome_mode"] = asked_dome_mode(asked.pop("keep_dome", None), asked.get("dome_mode"))
    missing = [options[key] for key in _EXTRA_OUTPUTS if options.get(key) and not os.path.exists(options[key])]

    def needed():
        result = check_rig(stage_path, rig_path, **asked)
        return result, result.reasons + [f"{path} does not exist" for path in missing if not os.path.exists(path)]

    _, reasons = needed()
    if not reasons:
        return PublishResult("unchanged", rig_path, [])
    with _publish_lock(rig_path, lock_timeout):
        again, reasons = needed()
        if not reasons:  # another publisher made it meanwhile
            return PublishResult("unchanged", rig_path, [])
        existed = os.path.exists(rig_path)
        recorded = (read_provenance(rig_path) if existed else None) or {}
        arguments = _convert_arguments(again.dome_path, recorded, asked, options,
                                       os.path.dirname(os.path.abspath(rig_path)))
        conversion = convert(stage_path, output=rig_path, **arguments)
    return PublishResult("regenerated" if existed else "created", rig_path, reasons, conversion)

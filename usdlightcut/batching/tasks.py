"""
One stage's work in a batch, as a worker process (or a Dask worker) runs it
===========================================================================

Two tasks per stage, plain functions of plain values so that any scheduler
can ship them (they are pickled to processes and to Dask workers):

-   :func:`survey_stage`: ``check_rig`` (is the rig up to date?), and for a
    stage to convert its *group*: the texture's file and the dome's inputs
    hash, which key the dome cache. A batch converts one stage of a group
    before the others, which then read its truths, choice of N and rigs
    from the cache instead of computing them again.
-   :func:`convert_stage`: :func:`usdlightcut.publish` with the batch's
    options (it checks again, converts only a stale or missing rig and keeps
    the parameters of an existing rig that were not asked for), or with
    ``force_all`` :func:`usdlightcut.convert`, exactly as ``usdlightcut STAGE
    [options]`` runs.

Each returns a :class:`~usdlightcut.batching.records.StageRecord` as a dict;
bad input and bugs end in the record (one line each), never in an
exception, so one stage never stops the others. ``KeyboardInterrupt`` is
not caught: the run stops.
"""

from __future__ import annotations

import os
import traceback
from dataclasses import dataclass, field
from time import perf_counter

from usdlightcut.orchestration import convert
from usdlightcut.errors import BadInputError
from usdlightcut.paths import default_output_path
from usdlightcut.pipeline.check import CHECK_PARAMETERS, check_rig
from usdlightcut.pipeline.provenance import read_provenance
from usdlightcut.pipeline.publishing import publish
from usdlightcut.batching.records import BAD_INPUT, CONVERTED, INTERNAL, STALE, UP_TO_DATE, StageRecord, one_line
from usdlightcut.usd.dome import dome_inputs_hash, read_dome
from usdlightcut.usd.stage import open_stage

__all__ = ["BatchSettings", "survey_stage", "convert_stage"]


@dataclass(frozen=True)
class BatchSettings:
    """
    What every stage of a batch is asked: ``options``, the keywords of
    :func:`usdlightcut.convert` given (those left out are not asked:
    ``check_rig`` does not compare them and ``publish`` keeps the rig's);
    ``force_all`` converts every stage; ``check_only`` converts none.
    """

    options: dict = field(default_factory=dict)
    force_all: bool = False
    check_only: bool = False

    @property
    def asked(self) -> dict:
        """The options ``check_rig`` compares with a rig."""
        return {key: value for key, value in self.options.items() if key in CHECK_PARAMETERS}


def _guarded(stage: str, work) -> dict:
    """``work(record)`` filling a record of ``stage``; its bad input or bug ends in the record."""
    start = perf_counter()
    record = StageRecord(stage, rig=default_output_path(stage))
    try:
        work(record)
    except BadInputError as error:
        record.status, record.message = BAD_INPUT, one_line(error)
    except Exception as error:  # noqa: BLE001 - a bug in one stage must not stop the others
        if os.environ.get("USDLIGHTCUT_DEBUG"):
            traceback.print_exc()  # on the worker's stderr, which is the command's
        record.status, record.message = INTERNAL, one_line(error, named=True)
    record.seconds = perf_counter() - start
    return record.as_dict()


def _group(stage: str, dome_path: str, time) -> str:
    """What the dome cache is keyed by, of the dome: its texture's file and every other input read."""
    dome = read_dome(open_stage(stage, []), dome_path, time)
    return f"{dome.texture_path}\n{dome_inputs_hash(dome)}"


def survey_stage(stage: str, settings: BatchSettings) -> dict:
    """Is the rig of ``stage`` up to date (``up to date`` / ``stale``, why), and the dome's cache group."""
    def work(record: StageRecord) -> None:
        options = settings.options
        if settings.force_all:
            record.status, record.message = STALE, "--force-all"
            record.group = _group(stage, options.get("dome"), options.get("time"))
            return
        result = check_rig(stage, **settings.asked)
        record.dome = result.dome_path
        if result.up_to_date:
            recorded = read_provenance(record.rig) or {}
            record.status, record.n, record.dome_mode = UP_TO_DATE, recorded.get("n"), recorded.get("domeMode")
        else:
            record.status, record.message = STALE, "; ".join(result.reasons)
            if not settings.check_only:
                record.group = _group(stage, result.dome_path, options.get("time"))

    return _guarded(stage, work)


def convert_stage(stage: str, settings: BatchSettings) -> dict:
    """Convert ``stage`` (``publish``, or ``convert`` with ``force_all``): ``converted`` or ``up to date``."""
    def work(record: StageRecord) -> None:
        if settings.force_all:
            conversion = convert(stage, **settings.options)
        else:
            result = publish(stage, **settings.options)
            if not result.wrote:  # another publisher of this rig made it meanwhile
                record.status = UP_TO_DATE
                return
            conversion = result.conversion
        report = conversion.report()
        record.status, record.rig, record.dome = CONVERTED, report["output"], report["dome"]
        record.n, record.dome_mode, record.energy = report["n"], report["domeMode"], report["energyCaptured"]
        record.errors = dict((report["budget"] or {}).get("errors", {}))
        record.message = "; ".join(report["warnings"])

    return _guarded(stage, work)

"""
What the commands print: reports as text lines or as JSON
=========================================================

Every function takes a report (the dictionaries of
:meth:`usdlightcut.Conversion.report`, :func:`usdlightcut.pipeline.evaluate_rig`
and :func:`usdlightcut.render.render_check`, or a check's result) and returns text; none
prints.

Examples
--------
>>> percent(0.0123)
'1.230%'
>>> print(json_text({"error": float("nan"), "lights": 4}))
{
  "error": null,
  "lights": 4
}
"""

from __future__ import annotations

import json
import math

__all__ = [
    "check_summary",
    "check_report",
    "conversion_summary",
    "conversion_warnings",
    "evaluation_summary",
    "json_text",
    "percent",
    "render_summary",
]


def json_text(report: dict) -> str:
    """Strict JSON: a non-finite number (an empty effect) becomes null."""
    def clean(value):
        if isinstance(value, float) and not math.isfinite(value):
            return None
        if isinstance(value, dict):
            return {key: clean(item) for key, item in value.items()}
        if isinstance(value, (list, tuple)):
            return [clean(item) for item in value]
        return value

    return json.dumps(clean(report), indent=2, sort_keys=True, allow_nan=False)


def percent(value: float) -> str:
    return f"{100.0 * value:.3f}%"


def conversion_summary(report: dict) -> str:
    """A conversion's report (``usdlightcut STAGE``) as lines of text."""
    timings = report["timings"]
    steps = ", ".join(f"{name} {seconds * 1000:.0f} ms" for name, seconds in timings.items())
    residual = report.get("residual")
    head = (f"{report['dome']} -> {report['lights']} key DistantLights + the residual dome {residual['texture']}"
            if residual else f"{report['dome']} -> {report['lights']} DistantLights ({report['regions']} regions, "
            f"N={report['n']}, {report['method']})")
    energy = (f"the keys carry {report['energyCaptured']:.9f} of the energy, the residual dome the rest"
              if residual else f"energy captured {report['energyCaptured']:.9f}")
    lines = [
        f"{head} in {report['output']}",
        f"texture {report['texture'] or '(none: constant dome)'} "
        f"{report['textureSize'][0]}x{report['textureSize'][1]} latlong ({report['textureChannels']}"
        + (f" of layer {report['textureLayer']}" if report.get("textureLayer") else "")
        + ("" if report["layout"] == "latlong" else f"; resampled from {report['layout']}, {report['layoutReason']}")
        + ("" if report.get("cutSize", report["textureSize"]) == report["textureSize"] else
           f"; cut at {report['cutSize'][0]}x{report['cutSize'][1]}, its energy-exact reduction")
        + "), " + energy,
        f"time: {steps}; total {sum(timings.values()) * 1000:.0f} ms",
    ]
    if report.get("scene"):
        scene = report["scene"]
        lines.append(f"the scene uses: {', '.join(scene['effects'])} ({scene['surfaces']} lit surfaces"
                     + (f", seen by {', '.join(scene['cameras'])})" if scene["cameras"] else ", no camera)"))
    plan = report.get("plan")
    if plan:
        lines.append(f"dome mode {plan['domeMode']}: {plan['reason']}")
        lines.append(f"the lights carry {', '.join(plan['lightsCarry']) or 'nothing the scene shows'}"
                     + (f"; the dome keeps {', '.join(plan['domeCarries'])}" if plan["domeCarries"] else ""))
    budget = report.get("budget")
    if budget:
        errors = ", ".join(f"{effect} {percent(error)}" for effect, error in budget["errors"].items())
        tried = " ".join(str(step["n"]) for step in budget["steps"])
        rig = "keys + residual" if residual else f"N={budget['n']}"
        missed = "misses" if residual else "is the best of the ladder, and misses"
        lines.append(
            f"{rig} {'meets' if budget['met'] else missed} the "
            f"tolerance {100 * budget['tolerance']:g}%" + (f": {errors}" if errors else " (nothing to simulate)")
            + (f" (tried N = {tried}" + _from_cache(budget) + ")" if tried else "")
        )
        weighed = budget.get("domeModeChoice")
        if weighed and not weighed["chosen"]:
            lines.append(f"keys + residual dome not chosen: {weighed['reason']}")
        bounds = budget.get("evaluatorError") or {}
        if bounds:
            lines.append("the truth it was measured against is off by at most "
                         + ", ".join(f"{effect} {percent(bound)}" for effect, bound in bounds.items()))
    if report["wrapper"]:
        lines.append(f"wrapper stage {report['wrapper']}")
    if report["otherOutputs"]:
        lines.append("also wrote " + ", ".join(report["otherOutputs"]))
    return "\n".join(lines)


def _from_cache(budget: dict) -> str:
    """What the dome cache gave the budget, for its summary line."""
    return {"choice": "; the choice from the dome cache", "truth": "; the truth from the dome cache"}.get(
        budget.get("cache"), "")


def conversion_warnings(report: dict) -> list[str]:
    """The conversion's warnings (the bad texels' included), one line each."""
    return list(report["warnings"])


def evaluation_summary(report: dict) -> str:
    """The evaluator's report (``usdlightcut evaluate``, ``--report``) as lines of text."""
    lines = [f"energy {report['energy']:.9f} of the dome's"]

    def errors(label: str, error: dict) -> str:
        rgb = "/".join(f"{100.0 * e:.3f}" for e in error["relRMSrgb"])
        # A relRMS measured on a sample of surfaces says how far the sample may put it (one standard error).
        spread = f" ± {percent(error['samplingError'])}" if "samplingError" in error else ""
        return (f"{label:<16} relRMS {percent(error['relRMS']):>8}{spread}  max {percent(error['maxRel']):>8}  "
                f"RGB {rgb} %")

    if "diffuse" in report:
        lines.append(errors("diffuse", report["diffuse"]))
    for alpha, error in report.get("glossy", {}).items():
        lines.append(errors(f"glossy GGX a={alpha}", error))
    if "shadow" in report:
        lines.append(errors("shadow (sphere)", report["shadow"]))
    if "renderCost" in report:
        cost = report["renderCost"]
        lines.append(
            f"render cost      {cost['lights']} lights vs {cost['domeSamplesForEqualDiffuseError']:.4g} "
            "importance-sampled dome samples per shading point for the same diffuse error"
        )
    aggregation = report.get("aggregation", {})
    if aggregation:
        parts = [f"{effect} {percent(value['bound'])} (certified)" if value.get("certified")
                 else f"{effect} {percent(value['quarterBlocksChange'])} (change with a quarter of the blocks)"
                 for effect, value in aggregation.items()]
        lines.append("evaluator's own error, at most: " + ", ".join(parts))
    return "\n".join(lines)


def render_summary(report: dict) -> str:
    """The render check's report (``usdlightcut render-check``) as lines of text."""
    lines = [
        f"{report['resolution']}x{report['resolution']} px, {report['spp']} spp each; {report['lights']} lights "
        f"({report['emitters']} directional emitters), {report['pixels']} pixels of geometry",
        f"rig vs dome: relRMSE {percent(report['relRMSE'])} (noise floor {percent(report['noiseFloor'])}, "
        f"without it {percent(report['relRMSEWithoutNoise'])}), mean ratio {report['meanRatio']:.4f}",
    ]
    ground = report.get("ground")
    if ground:
        lines.append(f"ground alone: relRMSE {percent(ground['relRMSE'])} (noise floor {percent(ground['noiseFloor'])}, "
                     f"without it {percent(ground['relRMSEWithoutNoise'])})")
    if report.get("evaluatorAtGroundPixels") is not None:
        lines.append(f"our evaluator's shadow case at those ground points: {percent(report['evaluatorAtGroundPixels'])}")
    if report.get("skipped"):
        lines.append("not drawn: " + ", ".join(report["skipped"]))
    seconds = ", ".join(f"{key} {value:.1f} s" for key, value in report["seconds"].items())
    lines.append(f"time: {seconds}")
    return "\n".join(lines)


def check_report(result) -> dict:
    """A :class:`usdlightcut.pipeline.CheckResult` as ``check --json`` prints it."""
    return {"rig": result.rig_path, "dome": result.dome_path, "upToDate": result.up_to_date,
            "reasons": result.reasons}


def check_summary(result) -> str:
    """A :class:`usdlightcut.pipeline.CheckResult` as one line of text."""
    if result.up_to_date:
        return f"up to date: {result.rig_path}"
    return f"stale: {result.rig_path}: " + "; ".join(result.reasons)

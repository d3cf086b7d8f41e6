"""
Which light a sample takes: the noise of keys + residual under each emitter-selection rule.

    python benchmarks/light_selection.py [--samples sun_sky courtyard sunset] [--resolution 48] [--spp 32]

Needs the ``render`` extra. For each sample, in a temporary copy, makes the
keys + residual rig (``usdlightcut STAGE --dome-mode residual``) and renders
the dome alone and the rig under several ways of choosing the emitter a
sample takes, each image as two renders of half the samples (half their
difference its noise), the noise relative to the RMS of a dome image of 4×
the samples: the power rule the render check uses (a light's E⊥, a kept
dome's ∫L dω), the rule it replaced (the dome ∫L dω/4), the dome at 4∫L dω,
uniform (each light and the dome alike), each key a far emissive disc (an
area light, MIS with the BSDF), and the keys and the residual alone (with
their share of the image). Prints one line per rule; these are the numbers of
docs/render-check.md's table *Which light a sample takes*.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLES = os.path.join(HERE, "..", "samples")

#: Rule name → what it is.
RULES = {
    "power": "keys + residual, dome weighed ∫L dω (the render check's rule)",
    "quarter": "keys + residual, dome weighed ∫L dω/4 (the rule before)",
    "fourfold": "keys + residual, dome weighed 4 ∫L dω",
    "uniform": "keys + residual, each light and the dome alike",
    "discs": "keys + residual, each key a far emissive disc, power weights",
    "keys": "the keys alone",
    "residual": "the residual alone",
}


def _residual_rig(stage: str, folder: str) -> str:
    rig = os.path.join(folder, "residual.usda")
    subprocess.run([sys.executable, "-m", "usdlightcut", stage, "--dome-mode", "residual", "-o", rig, "-q",
                    "--force"], check=True)
    return rig


def _discs(rig, bounds: list[np.ndarray]) -> dict:
    """Each light of the rig as a disc of its cone's radiance, far from the scene's centre (1000 units)."""
    import mitsuba as mi

    from usdlightcut.render.scene import emitter_power

    box = np.array([np.min([b[0] for b in bounds], axis=0), np.max([b[1] for b in bounds], axis=0)])
    centre, distance, discs = box.mean(axis=0), 1000.0, {}
    for index, light in enumerate(rig.diffuse):
        direction = np.asarray(light.direction, np.float64) / np.linalg.norm(light.direction)
        half_angle = math.radians(float(light.angle)) / 2.0
        radiance = np.asarray(light.illuminance, np.float64) / (math.pi * math.sin(half_angle) ** 2)
        place = mi.ScalarTransform4f().look_at(origin=(centre + distance * direction).tolist(),
                                               target=centre.tolist(), up=[0.3, 0.1, 0.9])
        discs[f"light{index:05d}_disc"] = {
            "type": "disk", "to_world": place @ mi.ScalarTransform4f().scale(distance * math.tan(half_angle)),
            "emitter": {"type": "area", "radiance": {"type": "rgb", "value": radiance.tolist()},
                        "sampling_weight": emitter_power(irradiance=light.illuminance)}}
    return discs


def _ruled(scene: dict, rule: str, rig, bounds) -> dict:
    """The rig's scene with its emitters weighed by ``rule``."""
    lights = [key for key in scene if key.startswith("light")]
    if rule == "keys":
        return {key: value for key, value in scene.items() if key != "dome"}
    if rule == "residual":
        return {key: value for key, value in scene.items() if key not in lights}
    scene = dict(scene, dome=dict(scene["dome"]))
    if rule in ("quarter", "fourfold"):
        scene["dome"]["sampling_weight"] *= 0.25 if rule == "quarter" else 4.0
    elif rule == "uniform":  # each light weighs 1 over its directions, the dome 1
        per_light = {}
        for key in lights:
            per_light.setdefault(key[:10], []).append(key)
        for keys in per_light.values():
            for key in keys:
                scene[key] = dict(scene[key], sampling_weight=1.0 / len(keys))
        scene["dome"]["sampling_weight"] = 1.0
    elif rule == "discs":
        scene = {key: value for key, value in scene.items() if key not in lights}
        scene.update(_discs(rig, bounds))
    return scene


def measure(stage: str, rig_path: str, resolution: int, spp: int) -> list[tuple[str, float, float]]:
    """``(rule, noise, mean ratio)`` of the dome alone and each rule, against a dome image of 4× ``spp``."""
    import mitsuba as mi

    from usdlightcut.core.colour import BT709_LUMINANCE
    from usdlightcut.core.geometry import world_up
    from usdlightcut.environment import load_environment
    from usdlightcut.pipeline import compose_rig
    from usdlightcut.render.check import dome_scene, render_halves, rig_scene, visible_geometry
    from usdlightcut.render.scene import camera_sensor, rig_emitters
    from usdlightcut.render.shapes import stage_shapes

    rig = compose_rig(stage, rig_path)
    rgb = load_environment(rig.source).texture.rgb
    shapes, _, bounds, flat = stage_shapes(rig.stage, rig.time)
    half = spp // 2
    sensor = camera_sensor(rig.stage, rig.time, bounds, world_up(rig.source.up_axis), resolution, half)
    mask = visible_geometry(shapes, sensor, flat)[0]
    dome = mi.load_dict(dome_scene(rig, shapes, sensor, rgb))
    reference = render_halves(dome, (101, 102), 4 * half)[0][mask] @ BT709_LUMINANCE
    norm = float(np.sqrt(np.mean(reference**2)))

    def scored(scene) -> tuple[float, float]:
        image, noise, _ = render_halves(scene, (1, 2), half)
        return (float(np.sqrt(np.mean((noise[mask] @ BT709_LUMINANCE) ** 2))) / norm,
                float((image[mask] @ BT709_LUMINANCE).mean() / reference.mean()))

    rows = [("dome", *scored(dome))]
    lit, _ = rig_scene(rig, shapes, sensor, rig_emitters(rig.diffuse), rgb)
    for rule in RULES:
        rows.append((rule, *scored(mi.load_dict(_ruled(lit, rule, rig, bounds)))))
    return rows


def main(argv=None) -> int:
    from usdlightcut.render import mitsuba_available

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--samples", nargs="+", default=["sun_sky", "courtyard", "sunset"])
    parser.add_argument("--resolution", type=int, default=48)
    parser.add_argument("--spp", type=int, default=32)
    arguments = parser.parse_args(argv)
    problem = mitsuba_available()
    if problem:
        print(problem, file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as folder:
        for name in arguments.samples:
            shutil.copytree(os.path.join(SAMPLES, name), os.path.join(folder, name))
            stage = os.path.join(folder, name, "stage.usda")
            rows = measure(stage, _residual_rig(stage, os.path.join(folder, name)), arguments.resolution,
                           arguments.spp)
            dome = rows[0][1]
            for rule, noise, mean in rows:
                what = RULES.get(rule, "the dome alone")
                print(f"{name:10s} {what:64s} noise {100 * noise:6.2f} % ({noise / dome:.2f}×)  mean {mean:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

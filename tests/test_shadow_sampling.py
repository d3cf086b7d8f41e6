"""The shadow effect states its sampling error (issue 19): its 96 ground points are a sample of the ground."""

import math

import numpy as np
import pytest

from usdlightcut import cut_environment
from usdlightcut.core.colour import BT709_LUMINANCE
from usdlightcut.core.geometry import tangent_frame
from usdlightcut.core.projection.latlong import texel_directions
from usdlightcut.evaluation import DomeReference
from usdlightcut.evaluation.metric import irradiance_error
from usdlightcut.evaluation.shadow import SHADOW_AZIMUTHS, SHADOW_DISTANCES, environment_shadow, lights_shadow

UP = np.array([0.0, 1.0, 0.0])


def _sky_with_sun(height=64):
    directions = texel_directions(height, 2 * height)
    rgb = 0.3 + 0.7 * np.clip(directions[..., 1:2], 0, 1) * np.array([0.5, 0.7, 1.0])
    sun = np.array([0.5, 0.6, 0.62]) / np.linalg.norm([0.5, 0.6, 0.62])
    return (rgb + 300.0 * (directions @ sun > math.cos(0.08))[..., None]).astype(np.float32)


def _ring_points(azimuths: int, phase: float) -> np.ndarray:
    """The evaluator's rings (its distances) at ``azimuths`` azimuths turned by ``phase`` of a step."""
    frame = tangent_frame(UP)
    azimuth = 2.0 * math.pi * (np.arange(azimuths) + 0.5 + phase) / azimuths
    rho, phi = np.meshgrid(np.array(SHADOW_DISTANCES), azimuth, indexing="ij")
    return np.stack([rho * np.cos(phi), rho * np.sin(phi), np.zeros_like(rho)], -1).reshape(-1, 3) @ frame.T


@pytest.mark.parametrize("n", [4, 16])
def test_the_shadow_relrms_is_within_its_stated_sampling_error_of_the_whole_rings(n):
    # The evaluator's 96 points against every azimuth of its rings (1 536 points: the same rings, so the same
    # weighting): the difference is the azimuths' sampling, which the stated error must cover (2 SE; measured
    # 0.23 and 0.62 SE here).
    rgb = _sky_with_sun()
    reference = DomeReference(rgb, scale=np.ones(3), rotation=np.eye(3), luminance_weights=BT709_LUMINANCE,
                              up=UP, effects=("shadow",))
    lights = cut_environment(rgb, n, method="debevec2005").lights
    shadow = reference.evaluate(lights)["shadow"]
    assert 0.0 < shadow["samplingError"] < shadow["relRMS"]
    dense = _ring_points(16 * SHADOW_AZIMUTHS, 0.0)
    options = dict(scale=np.ones(3), rotation=np.eye(3), luminance_weights=BT709_LUMINANCE, cells=1 << 13)
    truth = environment_shadow(rgb, dense, UP, UP, **options)
    whole = irradiance_error(truth, lights_shadow(lights, dense, UP, UP), BT709_LUMINANCE)["relRMS"]
    assert abs(shadow["relRMS"] - whole) <= 2.0 * shadow["samplingError"], (shadow, whole)
    # … and it is no formality: other 96-point sets of the same rings move the relRMS by a share of it (0.15 and
    # 1.1 SE here).
    others = []
    for phase in (0.25, 0.5):
        points = _ring_points(SHADOW_AZIMUTHS, phase)
        others.append(irradiance_error(environment_shadow(rgb, points, UP, UP, **options),
                                       lights_shadow(lights, points, UP, UP), BT709_LUMINANCE)["relRMS"])
    assert max(abs(other - whole) for other in others) > 0.1 * shadow["samplingError"]

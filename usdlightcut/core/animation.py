"""
Animated dome emission carried onto the lights
==============================================

The cut (and fit) is made once, at the time asked for; where the dome's
emission inputs are animated, every light carries the dome's own samples
so that its E⊥ follows the dome's at every time, between samples too: USD
interpolates each input of the lights as it does the dome's.

This module knows nothing of USD.
"""

from __future__ import annotations

import numpy as np

from usdlightcut.core.lights import lights_from_regions

__all__ = ["emission_animation"]


def emission_animation(rgb: np.ndarray, lights, dome, luminance_weights: np.ndarray) -> dict | None:
    """
    Where the emission of ``dome`` (a :class:`usdlightcut.usd.dome.DomeSource`)
    is animated: ``{"inputs": the dome's animated inputs, "sums": region →
    the light's E⊥ per unit of the dome's intensity·2^exposure·colour,
    "emission": the dome's inputs at the cut's time}``, else None.

    Each light then carries the dome's samples: intensity × its largest unit
    E⊥, colour × its normalised unit E⊥, exposure and temperature as they
    are. A channel the dome does not emit at the cut's time takes its
    region's texture sum, as the median cut would.
    """
    if not dome.emission_animation:
        return None
    scale = np.asarray(dome.radiance_scale, np.float64)
    safe = np.where(scale > 0, scale, 1.0)
    unit = lights_from_regions(rgb, [light.region for light in lights], scale=np.ones(3),
                               luminance_weights=luminance_weights, angle=0.0)
    texture_sums = {tuple(light.region): light.illuminance for light in unit}
    sums = {
        tuple(light.region): np.where(
            scale > 0, light.illuminance / safe, texture_sums.get(tuple(light.region), np.zeros(3))
        )
        for light in lights
    }
    return {"inputs": dome.emission_animation,
            "sums": sums,
            "emission": {"intensity": dome.intensity, "exposure": dome.exposure, "color": dome.color,
                         "temperature": dome.color_temperature}}

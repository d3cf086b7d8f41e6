"""refit_lights with the prior in the weights' per-channel simplex fit too (Tikhonov toward the cut's own
per-channel energies), and the LM's prior as in prior.py; λ from W["lam"], d:w ratio W["ratio"]."""
import math
from dataclasses import replace
import numpy as np
import usdlightcut.core.fit as fit
from usdlightcut.core.fit import (HORIZON_WEIGHT, _fit_weights, cap_irradiance, cap_fraction_above, facing_fraction,
                                  threadpool_limits)
import mz
W = {"lam": 0.1, "ratio": 0.3, "wfit": True, "info": ""}

def refit_lights(lights, target, *, move=True, soft=False):
    if not lights:
        return []
    weights = target.luminance_weights
    directions = np.array([l.direction for l in lights], np.float64)
    angles = np.array([l.angle for l in lights], np.float64)
    half_angle = np.radians(angles) / 2.0
    facing = facing_fraction(angles) if soft else np.ones(len(lights))
    cones = np.stack([half_angle, facing], axis=1)
    emitted = np.array([l.illuminance for l in lights], np.float64) / facing[:, None]
    normals, channels, horizon = target.normals, target.irradiance, 0.0
    if soft and target.above is not None and HORIZON_WEIGHT > 0:
        horizon = HORIZON_WEIGHT * math.sqrt(len(normals)) / 4.0
        normals = np.vstack([normals, [[0.0, 1.0, 0.0]]])
        channels = np.vstack([channels, horizon * np.asarray(target.above, np.float64)])
    start_luminance = emitted @ weights
    energy = emitted.sum(axis=0)
    K = len(normals)
    lam = W["lam"]
    with threadpool_limits(limits=1, user_api="blas"):
        d0 = directions.copy()
        wanted = channels @ weights
        total = float(weights @ energy)
        centers = np.column_stack([d0, start_luminance])
        mz.S["ratio"] = W["ratio"]
        directions, luminance = mz._lm(normals, wanted, total, d0.copy(), start_luminance.copy(), centers, cones,
                                       horizon, lam, 20)
        with np.errstate(invalid="ignore", divide="ignore"):
            chroma = np.where(start_luminance[:, None] > 0, emitted / start_luminance[:, None], 1.0)
        start = chroma * luminance[:, None]
        kernel = cap_irradiance(normals @ directions.T, half_angle) * facing
        if horizon:
            kernel[-1] = horizon * cap_fraction_above(directions[:, 1], half_angle)
        cw = lam * W["ratio"] * math.sqrt(K) if W["wfit"] else 0.0
        if cw:
            # rows cw·(w − w0): stacked under the kernel, so the same FISTA solves the regularised problem
            kk = np.vstack([kernel, cw * np.eye(len(lights))])
            ch = np.vstack([channels, cw * emitted])
            fitted = _fit_weights(kk, ch, energy, start)
        else:
            fitted = _fit_weights(kernel, channels, energy, start)
        rl = np.linalg.norm(wanted - kernel @ (fitted @ weights))
        W["info"] = f"r {rl / np.linalg.norm(wanted):.2e}"
    captured = float((fitted @ weights).sum())
    illuminance = fitted * facing[:, None]
    return [replace(l, direction=directions[i], illuminance=illuminance[i],
                    energy_fraction=float(fitted[i] @ weights) / captured if captured > 0 else 0.0)
            for i, l in enumerate(lights)]

def install():
    fit.refit_lights = refit_lights

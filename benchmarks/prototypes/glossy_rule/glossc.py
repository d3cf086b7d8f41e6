"""The prior's strength by the glossy contract itself: the weakest λ (fixed d:w ratio) whose lights' glossy error
against the dome, on the fit's own glossy sample (independent of the evaluator's), is no worse than the cut's."""
import math
from dataclasses import replace
import numpy as np
import usdlightcut.core.fit as fit
from usdlightcut.core.fit import (HORIZON_WEIGHT, _fit_weights, cap_irradiance, cap_fraction_above, facing_fraction,
                                  threadpool_limits)
from usdlightcut.core.geometry import cone_directions, tangent_frame, unit
from usdlightcut.core.irradiance import fit_normals
from usdlightcut.evaluation.ggx_Walter2007 import smith_lambda
from usdlightcut.evaluation.glossy import environment_glossy
from usdlightcut.core.colour import BT709_LUMINANCE
import mz
G = {"ratio": 0.3, "alphas": (0.2, 0.5), "normals": 256, "samples": 18, "cells": 1 << 13, "log": [],
     "margin": 0.0, "wfit": True}
DOME = {}

def configs(count):
    normals = fit_normals(count)
    tangent = tangent_frame(unit(normals))[..., 0]
    views = [math.cos(a) * normals + math.sin(a) * tangent for a in np.radians((0.0, 45.0, 75.0))]
    return np.tile(normals, (3, 1)), np.concatenate(views)

def set_dome(rgb):
    key = id(rgb)
    if key not in DOME:
        nrm, vw = configs(G["normals"])
        DOME[key] = (nrm, vw, [environment_glossy(rgb, nrm, vw, a, scale=np.ones(3), rotation=np.eye(3),
                     luminance_weights=BT709_LUMINANCE, cells=G["cells"]) @ BT709_LUMINANCE for a in G["alphas"]])
    G["dome"] = DOME[key]

def ggx_matrix(normals, views, d, alpha):
    cos_v = np.sum(normals * views, axis=1)[:, None]
    cos_l = normals @ d.T
    hl = np.sqrt(np.maximum(2.0 + 2.0 * (views @ d.T), 0.0))
    cos_h = (cos_v + cos_l) / np.where(hl > 0, hl, 1.0)
    a2 = alpha * alpha
    den = cos_h * cos_h * (a2 - 1.0) + 1.0
    v = a2 / (math.pi * den * den)
    v /= (1.0 + smith_lambda(cos_v, alpha) + smith_lambda(cos_l, alpha)) * (4.0 * np.where(cos_v > 0, cos_v, 1.0))
    v[~((cos_l > 0) & (cos_v > 0) & (hl > 0))] = 0.0
    return v

def glossy_errors(directions, half_angles, eperp):
    """relRMS per α of lights (E⊥ luminance eperp) against the dome at the fit's glossy sample."""
    nrm, vw, dome = G["dome"]
    pts, wts, seg = [], [], []
    for i, (d, h) in enumerate(zip(directions, half_angles)):
        p, w = cone_directions(d, float(h), G["samples"])
        pts.append(p); wts.append(w * eperp[i])
    P, Wt = np.concatenate(pts), np.concatenate(wts)
    out = []
    for a, g in zip(G["alphas"], dome):
        model = ggx_matrix(nrm, vw, P, a) @ Wt
        out.append(float(np.linalg.norm(model - g) / np.linalg.norm(g)))
    return np.array(out)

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
    d0 = directions.copy()
    wanted = channels @ weights
    total = float(weights @ energy)
    centers = np.column_stack([d0, start_luminance])
    with np.errstate(invalid="ignore", divide="ignore"):
        chroma = np.where(start_luminance[:, None] > 0, emitted / start_luminance[:, None], 1.0)
    mz.S["ratio"] = G["ratio"]

    def trial(lam):
        dirs, lum = mz._lm(normals, wanted, total, d0.copy(), start_luminance.copy(), centers, cones, horizon, lam, 20)
        kernel = cap_irradiance(normals @ dirs.T, half_angle) * facing
        if horizon:
            kernel[-1] = horizon * cap_fraction_above(dirs[:, 1], half_angle)
        cw = lam * G["ratio"] * math.sqrt(K) if G["wfit"] else 0.0
        if cw:
            fitted = _fit_weights(np.vstack([kernel, cw * np.eye(len(lights))]), np.vstack([channels, cw * emitted]),
                                  energy, chroma * lum[:, None])
        else:
            fitted = _fit_weights(kernel, channels, energy, chroma * lum[:, None])
        err = glossy_errors(dirs, half_angle, (fitted @ weights) * facing)
        return dirs, fitted, err

    with threadpool_limits(limits=1, user_api="blas"):
        cut_err = (G["bar"] if G.get("bar") is not None else glossy_errors(d0, half_angle, start_luminance * facing)) * (1 + G["margin"])
        tried = {}
        lam = 0.0
        sol = trial(0.0); tried[0.0] = sol
        if not np.all(sol[2] <= cut_err):
            lo, hi = 0.0, None
            lam = 0.01
            while hi is None:
                sol = trial(lam); tried[lam] = sol
                if np.all(sol[2] <= cut_err):
                    hi = lam
                else:
                    lo, lam = lam, lam * 10
                    if lam > 100:
                        hi = math.inf
                        break
            if hi != math.inf:
                for _ in range(3):
                    mid = math.sqrt(max(lo, hi / 100) * hi)
                    sol = trial(mid); tried[mid] = sol
                    if np.all(sol[2] <= cut_err):
                        hi = mid
                    else:
                        lo = mid
                lam = hi
                sol = tried[hi]
            else:
                lam, sol = math.inf, (d0, emitted, cut_err)
        directions, fitted, err = sol
        G["log"].append(f"lam {lam:.3g} fits {len(tried)} gerr {err.round(4).tolist()} cut {cut_err.round(4).tolist()}")
    captured = float((fitted @ weights).sum())
    illuminance = fitted * facing[:, None]
    return [replace(l, direction=directions[i], illuminance=illuminance[i],
                    energy_fraction=float(fitted[i] @ weights) / captured if captured > 0 else 0.0)
            for i, l in enumerate(lights)]

def install():
    fit.refit_lights = refit_lights

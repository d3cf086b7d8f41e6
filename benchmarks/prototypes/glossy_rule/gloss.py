"""Prototype: glossy-change rows (GGX point kernels at fixed normal×view pairs) as the fit's trust region."""
import math
import numpy as np
import usdlightcut.core.fit as fit
from usdlightcut.core.fit import _softmax, _Damping, _ITERATIONS, _RELATIVE_GAIN, _TURN, GROUP_LIGHTS
from usdlightcut.core.geometry import nearby_blocks, tangent_frame, unit
from usdlightcut.core.irradiance import cap_irradiance, cap_fraction_above, fit_normals
from usdlightcut.core.lights import facing_fraction
from usdlightcut.evaluation.ggx_Walter2007 import smith_lambda

S = {"kappa": 1.0, "alphas": (0.2, 0.5), "normals": 256, "eps": 1e-4}
ST = {}

def configs(count):
    normals = fit_normals(count)
    tangent = tangent_frame(unit(normals))[..., 0]
    views = [math.cos(a) * normals + math.sin(a) * tangent for a in np.radians((0.0, 45.0, 75.0))]
    return np.tile(normals, (3, 1)), np.concatenate(views)

def ggx(directions):
    halves = ST.get("halves")
    if halves is None or not ST.get("soft"):
        return ggx_points(directions)
    from usdlightcut.core.geometry import cone_directions
    rows = []
    for d, h in zip(directions, halves):
        pts, wts = cone_directions(d, float(h), S.get("cone", 18))
        rows.append((wts * (1 + math.cos(h)) / 2) @ ggx_points(pts))
    return np.array(rows)

def ggx_points(directions):
    """(N, C·len(alphas)) point GGX kernel of each light direction."""
    normals, views = ST["configs"]
    cos_v = np.sum(normals * views, axis=1)[None, :]
    out = []
    for alpha in S["alphas"]:
        cos_l = directions @ normals.T
        hl = np.sqrt(np.maximum(2.0 + 2.0 * (directions @ views.T), 0.0))
        cos_h = (cos_v + cos_l) / np.where(hl > 0, hl, 1.0)
        a2 = alpha * alpha
        den = cos_h * cos_h * (a2 - 1.0) + 1.0
        val = a2 / (math.pi * den * den)
        val /= (1.0 + smith_lambda(cos_v, alpha) + smith_lambda(cos_l, alpha)) * (4.0 * np.where(cos_v > 0, cos_v, 1.0))
        val[~((cos_l > 0) & (cos_v > 0) & (hl > 0))] = 0.0
        out.append(val * ST["mu"][alpha])
    return np.concatenate(out, axis=1)

def parts(directions, normals, cones, horizon):
    """(kernel, d1, d2): rows = diffuse normals then glossy pairs; d1/d2 along tangent_frame."""
    cos = directions @ normals.T
    kernel, slope = cap_irradiance(cos, np.ascontiguousarray(cones[:, 0])[:, None], slope=True)
    kernel, slope = kernel * cones[:, 1:2], slope * cones[:, 1:2]
    if horizon:
        share, share_slope = cap_fraction_above(cos[:, -1], cones[:, 0], slope=True)
        kernel[:, -1], slope[:, -1] = horizon * share, horizon * share_slope
    frames = tangent_frame(directions)
    first, second = frames[..., 0], frames[..., 1]
    d1, d2 = slope * (first @ normals.T), slope * (second @ normals.T)
    g = ggx(directions)
    e = S["eps"]
    g1 = (ggx(unit(directions + e * first)) - g) / e
    g2 = (ggx(unit(directions + e * second)) - g) / e
    return np.hstack([kernel, g]), np.hstack([d1, g1]), np.hstack([d2, g2])

def _step(normals, wanted, total, directions, logits, cones, cap, damping, horizon):
    kernel, d1, d2 = cap
    count = len(directions)
    w = _softmax(logits, total)
    residual = wanted - w @ kernel
    cost = float(residual @ residual)
    if cost == 0.0:
        return None
    jacobian = np.empty((3 * count, kernel.shape[1]))
    jacobian[:count] = (kernel - (wanted - residual)[None, :] / total) * w[:, None]
    jacobian[count:2 * count] = d1 * w[:, None]
    jacobian[2 * count:] = d2 * w[:, None]
    frames = tangent_frame(directions)
    first, second = frames[..., 0], frames[..., 1]
    normal_matrix = jacobian @ jacobian.T
    gradient = jacobian @ residual
    diagonal = np.diag(np.diag(normal_matrix) + 1e-12 * np.trace(normal_matrix) / len(normal_matrix))
    while damping.value < 1e8:
        step = np.linalg.solve(normal_matrix + damping.value * diagonal, gradient)
        trial = directions + step[count:2 * count, None] * first + step[2 * count:, None] * second
        trial /= np.linalg.norm(trial, axis=1, keepdims=True)
        trial_cap = parts(trial, normals, cones, horizon)
        trial_residual = wanted - _softmax(logits + step[:count], total) @ trial_cap[0]
        trial_cost = float(trial_residual @ trial_residual)
        if trial_cost < cost:
            predicted = float(step @ (damping.value * (diagonal @ step) + gradient))
            damping.accepted((cost - trial_cost) / predicted if predicted > 0 else 0.0)
            return trial, logits + step[:count], trial_cap, (cost - trial_cost) / cost
        damping.rejected()
    return None

def setup(normals, wanted, directions, start):
    """Scale μ_α and glossy targets of the cut's lights; returns the extended wanted vector."""
    ST["configs"] = configs(S["normals"])
    ST["mu"] = {a: 1.0 for a in S["alphas"]}
    g0 = ggx(directions)
    C = len(ST["configs"][0])
    K = len(normals)
    rms_e = math.sqrt(np.mean(wanted ** 2))
    for i, a in enumerate(S["alphas"]):
        block = start @ g0[:, i * C:(i + 1) * C]
        ST["mu"][a] = S["kappa"] * rms_e / math.sqrt(np.mean(block ** 2)) * math.sqrt(K / C)
    ST["d0"] = directions.copy()
    return np.concatenate([wanted, start @ ggx(directions)])

def _fit(normals, wanted, total, directions, start, cones, horizon):
    wanted = setup(normals, wanted, directions, start)
    logits = np.log(np.maximum(start, total * 1e-12))
    if len(directions) > GROUP_LIGHTS:
        return _fit_by_blocks(normals, wanted, total, directions, _softmax(logits, total), cones, horizon)
    cap = parts(directions, normals, cones, horizon)
    damping, small_gains = _Damping(), 0
    for _ in range(_ITERATIONS):
        step = _step(normals, wanted, total, directions, logits, cones, cap, damping, horizon)
        if step is None:
            break
        directions, logits, cap, gain = step
        small_gains = small_gains + 1 if gain < _RELATIVE_GAIN else 0
        if small_gains >= 3:
            break
    return directions, _softmax(logits, total)

def _fit_by_blocks(normals, wanted, total, directions, w, cones, horizon):
    partitions = [nearby_blocks(directions, GROUP_LIGHTS), nearby_blocks(directions @ _TURN.T, GROUP_LIGHTS)]
    dampings = [[_Damping(blocks=True) for _ in groups] for groups in partitions]
    kernel, d1, d2 = parts(directions, normals, cones, horizon)
    order = np.arange(len(directions))
    for sweep in range(_ITERATIONS):
        groups = partitions[sweep % 2]
        here = np.concatenate(groups)
        where = np.argsort(order)[here]
        directions, w, cones, order = directions[where], w[where], cones[where], here
        kernel, d1, d2 = kernel[where], d1[where], d2[where]
        bounds = np.cumsum([0] + [len(group) for group in groups])
        model, moved = w @ kernel, False
        for a, b, damping in zip(bounds[:-1], bounds[1:], dampings[sweep % 2]):
            share = float(w[a:b].sum())
            others = model - w[a:b] @ kernel[a:b]
            step = _step(normals, wanted - others, share, directions[a:b], np.log(np.maximum(w[a:b], share * 1e-12)),
                         cones[a:b], (kernel[a:b], d1[a:b], d2[a:b]), damping, horizon) if share > 0 else None
            if step is not None:
                directions[a:b], logits, (kernel[a:b], d1[a:b], d2[a:b]), _ = step
                w[a:b] = _softmax(logits, share)
                model, moved = others + w[a:b] @ kernel[a:b], True
        if not moved:
            break
    inverse = np.argsort(order)
    return directions[inverse], w[inverse]

_orig_refit = fit.refit_lights
_orig_weights = fit._fit_weights

def refit_lights(lights, target, *, move=True, soft=False):
    ST["emitted0"] = np.array([l.illuminance for l in lights]) / (facing_fraction(np.array([l.angle for l in lights]))[:, None] if soft else 1.0)
    ST["dirs0"] = np.array([l.direction for l in lights])
    ST["halves"] = np.radians([l.angle for l in lights]) / 2
    ST["soft"] = soft
    ST["configs"] = configs(S["normals"])
    return _orig_refit(lights, target, move=move, soft=soft)

def _fit_weights(kernel, wanted, totals, start):
    if not S.get("weights", True):
        return _orig_weights(kernel, wanted, totals, start)
    # glossy rows at the final directions, unknown here: recover them from the kernel? use dirs stash
    directions = ST["final"]
    if "mu" not in ST:
        return _orig_weights(kernel, wanted, totals, start)
    g = ggx(directions)  # (N, R)
    g0 = ggx(ST["dirs0"])
    return _orig_weights(np.vstack([kernel, g.T]), np.vstack([wanted, g0.T @ ST["emitted0"]]), totals, start)

def _fit_wrap(normals, wanted, total, directions, start, cones, horizon):
    d, w = _fit(normals, wanted, total, directions, start, cones, horizon)
    ST["final"] = d
    return d, w

def install():
    fit._fit = _fit_wrap
    fit.refit_lights = refit_lights
    fit._fit_weights = _fit_weights

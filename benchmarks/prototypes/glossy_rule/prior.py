"""Experimental LM with a Tikhonov prior toward the cut's directions (and weights)."""
import math
import numpy as np
import usdlightcut.core.fit as fit
from usdlightcut.core.fit import _softmax, _Damping, _ITERATIONS, _RELATIVE_GAIN, _TURN, GROUP_LIGHTS
from usdlightcut.core.geometry import nearby_blocks, tangent_frame
from usdlightcut.core.irradiance import cap_irradiance, cap_fraction_above

P = {"d": 0.0, "w": 0.0}

def _kernel(cosines, cones, horizon):
    kernel, slope = cap_irradiance(cosines, np.ascontiguousarray(cones[:, 0])[:, None], slope=True)
    kernel, slope = kernel * cones[:, 1:2], slope * cones[:, 1:2]
    if horizon:
        share, share_slope = cap_fraction_above(cosines[:, -1], cones[:, 0], slope=True)
        kernel[:, -1], slope[:, -1] = horizon * share, horizon * share_slope
    return kernel, slope

def _prior_cost(directions, w, cones, K):
    d0, w0 = cones[:, 2:5], cones[:, 5]
    cd = P["d"] * math.sqrt(K) * w0
    cw = P["w"] * math.sqrt(K)
    return float(np.sum(cd[:, None] ** 2 * (directions - d0) ** 2)) + float(cw**2 * np.sum((w - w0) ** 2))

def _step(normals, wanted, total, directions, logits, cones, cap, damping, horizon):
    kernel, slope = cap
    count = len(directions)
    K = len(normals)
    w = _softmax(logits, total)
    residual = wanted - w @ kernel
    cost = float(residual @ residual) + _prior_cost(directions, w, cones, K)
    if cost == 0.0:
        return None
    jacobian = np.empty((3 * count, len(normals)), np.float32 if damping.blocks else np.float64)
    jacobian[:count] = (kernel - (wanted - residual)[None, :] / total) * w[:, None]
    frames = tangent_frame(directions)
    first, second = frames[..., 0], frames[..., 1]
    weighted_slope = slope * w[:, None]
    jacobian[count : 2 * count] = weighted_slope * (first @ normals.T)
    jacobian[2 * count :] = weighted_slope * (second @ normals.T)
    normal_matrix = np.asarray(jacobian @ jacobian.T, np.float64)
    gradient = np.asarray(jacobian @ residual.astype(jacobian.dtype), np.float64)
    d0, w0 = cones[:, 2:5], cones[:, 5]
    cd2 = (P["d"] * math.sqrt(K) * w0) ** 2
    off = directions - d0
    idx = np.arange(count)
    normal_matrix[count + idx, count + idx] += cd2
    normal_matrix[2 * count + idx, 2 * count + idx] += cd2
    gradient[count:2 * count] -= cd2 * np.sum(off * first, axis=1)
    gradient[2 * count:] -= cd2 * np.sum(off * second, axis=1)
    if P["w"]:
        cw2 = P["w"] ** 2 * K
        jw = w[:, None] * (np.eye(count) - w[None, :] / total)  # ∂w_i/∂s_j
        normal_matrix[:count, :count] += cw2 * jw.T @ jw
        gradient[:count] -= cw2 * jw.T @ (w - w0)
    diagonal = np.diag(np.diag(normal_matrix) + 1e-12 * np.trace(normal_matrix) / len(normal_matrix))
    while damping.value < 1e8:
        step = np.linalg.solve(normal_matrix + damping.value * diagonal, gradient)
        trial = directions + step[count : 2 * count, None] * first + step[2 * count :, None] * second
        trial /= np.linalg.norm(trial, axis=1, keepdims=True)
        trial_cap = _kernel(trial @ normals.T, cones, horizon)
        tw = _softmax(logits + step[:count], total)
        trial_residual = wanted - tw @ trial_cap[0]
        trial_cost = float(trial_residual @ trial_residual) + _prior_cost(trial, tw, cones, K)
        if trial_cost < cost:
            predicted = float(step @ (damping.value * (diagonal @ step) + gradient))
            damping.accepted((cost - trial_cost) / predicted if predicted > 0 else 0.0)
            return trial, logits + step[:count], trial_cap, (cost - trial_cost) / cost
        damping.rejected()
    return None

def _fit(normals, wanted, total, directions, start, cones, horizon):
    cones = np.column_stack([cones, directions, start])
    logits = np.log(np.maximum(start, total * 1e-12))
    if len(directions) > GROUP_LIGHTS:
        return _fit_by_blocks(normals, wanted, total, directions, _softmax(logits, total), cones, horizon)
    cap = _kernel(directions @ normals.T, cones, horizon)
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
    kernel, slope = _kernel(directions @ normals.T, cones, horizon)
    order = np.arange(len(directions))
    for sweep in range(_ITERATIONS):
        groups = partitions[sweep % 2]
        here = np.concatenate(groups)
        where = np.argsort(order)[here]
        directions, w, cones, order = directions[where], w[where], cones[where], here
        kernel, slope = kernel[where], slope[where]
        bounds = np.cumsum([0] + [len(group) for group in groups])
        model, moved = w @ kernel, False
        for a, b, damping in zip(bounds[:-1], bounds[1:], dampings[sweep % 2]):
            share = float(w[a:b].sum())
            others = model - w[a:b] @ kernel[a:b]
            # the weights prior inside a block: its w0 rescaled to the block's share
            c = cones[a:b].copy()
            if c[:, 5].sum() > 0:
                c[:, 5] *= share / c[:, 5].sum()
            step = _step(normals, wanted - others, share, directions[a:b], np.log(np.maximum(w[a:b], share * 1e-12)),
                         c, (kernel[a:b], slope[a:b]), damping, horizon) if share > 0 else None
            if step is not None:
                directions[a:b], logits, (kernel[a:b], slope[a:b]), _ = step
                w[a:b] = _softmax(logits, share)
                model, moved = others + w[a:b] @ kernel[a:b], True
        if not moved:
            break
    inverse = np.argsort(order)
    return directions[inverse], w[inverse]

def install():
    fit._fit, fit._step, fit._fit_by_blocks, fit._kernel = _fit, _step, _fit_by_blocks, _kernel

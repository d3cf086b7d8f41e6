"""Morozov's discrepancy principle on the prior's strength: the strongest λ (fixed d:w ratio) whose
diffuse data residual stays within (1+eps) of the unregularised fit's on the same regions."""
import math
import numpy as np
import usdlightcut.core.fit as fit
import prior
from prior import _kernel, _step, _fit_by_blocks
from usdlightcut.core.fit import _softmax, _Damping, _ITERATIONS, _RELATIVE_GAIN, GROUP_LIGHTS

orig_fit = fit._fit
S = {"eps": 0.1, "ratio": 0.3, "lam0": 0.1, "steps": 6, "log": [], "iters": _ITERATIONS, "warm": True}

def _lm(normals, wanted, total, directions, w, centers, cones, horizon, lam, iters):
    prior.P.update(d=lam, w=lam * S["ratio"])
    c = np.column_stack([cones, centers])
    if len(directions) > GROUP_LIGHTS:
        return _fit_by_blocks(normals, wanted, total, directions, w.copy(), c, horizon)
    logits = np.log(np.maximum(w, total * 1e-12))
    cap = _kernel(directions @ normals.T, c, horizon)
    damping, small = _Damping(), 0
    for _ in range(iters):
        st = _step(normals, wanted, total, directions, logits, c, cap, damping, horizon)
        if st is None:
            break
        directions, logits, cap, gain = st
        small = small + 1 if gain < _RELATIVE_GAIN else 0
        if small >= 3:
            break
    return directions, _softmax(logits, total)

def resid(normals, wanted, d, w, cones, horizon):
    k, _ = _kernel(d @ normals.T, cones, horizon)
    r = wanted - w @ k
    return float(np.sqrt(r @ r))

def _fit(normals, wanted, total, directions, start, cones, horizon):
    d0 = directions.copy()
    w0 = total * start / start.sum()
    free = _lm(normals, wanted, total, d0, w0, np.column_stack([d0, w0]), cones, horizon, 0.0, _ITERATIONS)
    r0 = resid(normals, wanted, *free, cones, horizon)
    bound = (1 + S["eps"]) * r0
    centers = np.column_stack([d0, w0])
    tried = {0.0: (free, r0)}
    lo, hi, lam = 0.0, math.inf, S["lam0"]
    best = free
    for _ in range(S["steps"]):
        # warm start: the solution of the nearest λ tried (in log), or the cut
        if S["warm"]:
            near = min(tried, key=lambda l: abs(math.log(max(l, 1e-9)) - math.log(lam)))
            init = tried[near][0]
        else:
            init = (d0, w0)
        sol = _lm(normals, wanted, total, init[0].copy(), init[1].copy(), centers, cones, horizon, lam, S["iters"])
        r = resid(normals, wanted, *sol, cones, horizon)
        tried[lam] = (sol, r)
        if r <= bound:
            lo, best = lam, sol
        else:
            hi = lam
        if r <= bound and r >= (1 + S["eps"] / 2) * r0:   # feasible and near the bound: done
            break
        lam = lam * 10 if hi == math.inf else (math.sqrt(lo * hi) if lo > 0 else hi / 10)
    S["log"].append((len(directions), lo, r0, tried[lo][1] / r0 if lo in tried else 1.0, len(tried) - 1))
    return best

def install():
    fit._fit = _fit

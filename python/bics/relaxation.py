"""The limit of a relaxing series, as bics pair's --rule fit estimates it.

The same algorithm as include/bics/diagnostics/relaxation.hpp (python/tests/test_relaxation.py
checks that both give the same estimates on a saved capsule-pair orbit): y(t) = Z + B exp(-(t - t1)/tau)
fitted by variable projection on a geometric grid of 200 values of tau, refined by golden-section
search; an estimate at time t is the mean of the limits of fits over the last L, 1.5 L and 2 L
time units, with the error bar the larger of their spread and the change since the estimate
made L/2 earlier (the latest one made by then, at most L earlier); optionally from the series'
first maximum on (a series that overshoots its limit looks at its turning point as if at rest).
"""
import math

import numpy as np


def _linear(t, y, tau):
    e = np.exp(-(t - t[0]) / tau)
    em, ym = e.mean(), y.mean()
    de, dy = e - em, y - ym
    see, sey, syy = float(de @ de), float(de @ dy), float(dy @ dy)
    b = sey / see if see > 0 else 0.0
    return ym - b * em, b * math.exp(-(t[-1] - t[0]) / tau), max(syy - b * sey, 0.0)


def fit_relaxation(t, y, tau_min, tau_max):
    """(limit, amplitude at the window's end, tau, resolved): resolved when tau is inside the bounds."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if len(t) < 4 or len(t) != len(y):
        raise ValueError("fit_relaxation: needs at least four points")
    grid = 200
    lmin, lmax = math.log(tau_min), math.log(tau_max)
    h = (lmax - lmin) / (grid - 1)
    ss = [_linear(t, y, math.exp(lmin + k * h))[2] for k in range(grid)]
    best = int(np.argmin(ss))
    resolved = 0 < best < grid - 1
    a, b = lmin + max(best - 1, 0) * h, lmin + min(best + 1, grid - 1) * h
    g = 0.5 * (math.sqrt(5.0) - 1.0)
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = _linear(t, y, math.exp(c))[2], _linear(t, y, math.exp(d))[2]
    for _ in range(60):
        if b - a <= 1e-10:
            break
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = _linear(t, y, math.exp(c))[2]
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = _linear(t, y, math.exp(d))[2]
    tau = math.exp(0.5 * (a + b))
    z, amp, _ = _linear(t, y, tau)
    return z, amp, tau, resolved


def first_maximum(t, y, window, flat):
    """The index of the series' first maximum: of its running mean over [t_k - L/4, t_k + L/4]
    (where the data cover it), confirmed once that mean has fallen more than flat below it; None
    before then."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    h = 0.25 * window
    eps = 1e-9 * np.maximum(1.0, np.abs(t))
    covered = t + h <= t[-1] + eps
    lo = np.searchsorted(t, t - h - eps, side="left")
    hi = np.searchsorted(t, t + h + eps, side="right")
    c = np.concatenate(([0.0], np.cumsum(y)))
    means = (c[hi] - c[lo]) / (hi - lo)
    best, i_best = -math.inf, 0
    for k in range(len(t)):
        if not covered[k]:
            return None
        s = float(means[k])
        if s > best:
            best, i_best = s, k
        elif s < best - flat:
            return i_best
    return None


def limit_estimates(t, y, window, flat=0.0, every=1.0, from_first_maximum=False):
    """The estimates (t, value, error) an estimator updated every `every` time units makes along
    the series; error is None while an estimate has no error bar yet. With from_first_maximum
    only the data from the series' first maximum on count, once it is confirmed, or all of it once
    a series started at its limit has stayed within flat since the start for 2 L (as bics pair
    does: its pairs overshoot their distance)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    L = window
    out, history = [], []
    i_max = None if from_first_maximum else 0
    for k, tk in enumerate(t):
        if abs(tk / every - round(tk / every)) > 1e-6:
            continue
        eps = 1e-9 * max(1.0, abs(tk))
        if i_max is None:
            i_max = first_maximum(t[:k + 1], y[:k + 1], L, flat)
            if i_max is None and flat > 0 and tk - t[0] >= 2.0 * L - eps:
                w = y[:k + 1]
                if w.max() - w.min() <= flat:  # at rest since the start
                    i_max = 0
            if i_max is None:
                continue
        if tk - t[i_max] < 2.5 * L - eps:
            continue
        zs = []
        windows = []
        for f in (1.0, 1.5, 2.0):
            m = (t >= tk - f * L - eps) & (t <= tk)  # after the maximum: 2.5 L of data since it
            windows.append((f, t[m], y[m]))
        if any(len(tt) < 8 for _, tt, _ in windows):
            continue
        for f, tt, yy in windows:
            if yy.max() - yy.min() <= flat:
                zs.append(float(yy.mean()))
                continue
            z, _, _, resolved = fit_relaxation(tt, yy, f * L / 20.0, 20.0 * f * L)
            if not resolved:
                zs = None
                break
            zs.append(z)
        if zs is None:
            history.append((tk, None))
            continue
        value = sum(zs) / 3.0
        spread = max(zs) - min(zs)
        before = None
        for h in history:
            if h[0] <= tk - 0.5 * L + eps:
                before = h
        history.append((tk, value))
        error = None
        if before is not None and before[1] is not None and before[0] >= tk - L - eps:
            error = max(spread, abs(value - before[1]))
        out.append((float(tk), value, error))
    return out


def limit(t, y, window, flat=0.0, from_first_maximum=False):
    """The last estimate with an error bar: (t, value, error), or None."""
    valid = [e for e in limit_estimates(t, y, window, flat, from_first_maximum=from_first_maximum) if e[2] is not None]
    return valid[-1] if valid else None

"""bics.relaxation against bics pair's estimator (include/bics/diagnostics/relaxation.hpp): the
same fits of a known exponential, and the same estimates on the saved W = 3 capsule-pair orbit
(tests/diagnostics/test_relaxation.cpp prints the C++ values checked here: t = 96, 106, 116 for
accuracies 2, 1 and 0.5 %)."""
import math
import os

import numpy as np

from bics.relaxation import fit_relaxation, limit, limit_estimates
from bics.table import read_columns


def test_fit_recovers_an_exponential():
    t = 30.0 + 0.1 * np.arange(401)
    z, amp, tau, resolved = fit_relaxation(t, 1.87 + 0.3 * np.exp(-t / 45.0), 2.0, 800.0)
    assert resolved
    assert abs(z - 1.87) < 1e-7 * 1.87
    assert abs(tau - 45.0) < 1e-6 * 45.0
    assert abs(amp - 0.3 * math.exp(-70.0 / 45.0)) < 1e-6 * amp
    assert not fit_relaxation(0.1 * np.arange(201), 2.0 - 0.001 * np.arange(201), 1.0, 400.0)[3]


def test_same_estimates_as_bics_pair_on_the_saved_orbit(source_dir):
    o = read_columns(os.path.join(source_dir, "data", "states", "pair-approach-3", "orbit-W3.00.csv"))
    est = [e for e in limit_estimates(o["t"], o["dZ"] / 3.0, 20.0) if e[2] is not None]

    def first_within(acc):
        return next(e for e in est if e[2] <= acc * abs(e[1]))
    # the C++ estimator's stops (value, error bar) to its printed digits
    for acc, (t, value, error) in {0.02: (96, 1.86833, 0.0340216), 0.01: (106, 1.87457, 0.0180209),
                                   0.005: (116, 1.8743, 0.00895856)}.items():
        e = first_within(acc)
        assert e[0] == t
        assert abs(e[1] - value) < 1e-5 and abs(e[2] - error) < 1e-6


def test_from_the_first_maximum_as_bics_pair(source_dir):
    # the same orbit from dZ's first maximum on (t = 36.8): the C++ values of
    # tests/diagnostics/test_relaxation.cpp; and the W = 3.5 rise to its first maximum, where the
    # plain estimate stops on the turning point, gets no estimate
    o = read_columns(os.path.join(source_dir, "data", "states", "pair-approach-3", "orbit-W3.00.csv"))
    est = [e for e in limit_estimates(o["t"], o["dZ"] / 3.0, 20.0, from_first_maximum=True) if e[2] is not None]
    e = next(e for e in est if e[2] <= 0.02 * abs(e[1]))
    assert e[0] == 97 and abs(e[1] - 1.87066) < 1e-5 and abs(e[2] - 0.0282475) < 1e-6
    e = next(e for e in est if e[2] <= 0.01 * abs(e[1]))
    assert e[0] == 106 and abs(e[1] - 1.87457) < 1e-5
    r = read_columns(os.path.join(source_dir, "tests", "data", "pair-approach-3.5", "orbit-W3.50.csv"))
    flat = 0.25 * 0.01 * 1.2 * 3.5
    plain = limit(r["t"], r["dZ"], 20.0, flat)
    assert plain is not None and abs(plain[1] / 3.5 - 2.0445) < 1e-4 and plain[2] < 0.01 * plain[1]
    assert limit(r["t"], r["dZ"], 20.0, flat, from_first_maximum=True) is None


def test_limit_of_a_flat_series():
    t = 0.1 * np.arange(201)
    got = limit(t, 3.0 + 2e-4 * np.sin(0.7 * np.arange(201)), 5.0, flat=1e-3)
    assert got is not None and abs(got[1] - 3.0) < 2e-4 and got[2] < 1e-4

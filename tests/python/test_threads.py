"""Threads: concurrent calls (concurrent.futures, 4 workers) give the same results as one at a time.
cffi releases the GIL around the C calls, so these do run at once; the library's error record is per
thread and ARPACK is serialised by the package's lock.  Reference: the same calls made sequentially;
equality is exact (no tolerance: the computations are deterministic)."""
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import drop_seconds

CALLS = [
    ("eval", ("steady",), {"sigma_b": 0.5}),
    ("eval", ("two_part",), dict(sigma_b=2, E_l=1, E_r=1.25, eta_l=1.5, gamma_l=1.5, L_l=30, L_r=30)),
    ("eval", ("active_modes",), dict(zeta=2, kappa=0.1, n=12)),
    ("eval", ("spectrum",), dict(zeta=2, kappa=0.1)),
    ("spectrum", (), dict(zeta=2, kappa=0.1, modes=8)),
    ("spectrum", (), dict(sigma_b=0.5, solver="arpack", modes=4)),
    ("spectrum", (), dict(sigma_b=0.5, E_l=1, E_r=1, eta_l=1.5, gamma_l=1.5, L_l0=15, L_r0=15, solver="exact")),
    ("simulate", ("S1",), dict(t_end=10)),
    ("simulate", (), dict(sigma_b=0.5, t_end=5, scheme="accurate", tol=1e-3)),
    ("eval", ("velocity",), dict(sigma_b=2, x=9, L=1)),  # an error, raised in its own thread
]


def one(gp, call):
    name, args, kw = call
    try:
        return drop_seconds(getattr(gp, name)(*args, **kw).as_dict())
    except gp.InputError as e:
        return ("InputError", str(e))


@pytest.mark.parametrize("workers", [2, 4])
def test_concurrent_equals_sequential(gp, workers):
    calls = CALLS * 2
    seq = [one(gp, c) for c in calls]
    with ThreadPoolExecutor(workers) as ex:
        par = list(ex.map(lambda c: one(gp, c), calls))
    assert par == seq
    assert seq[-1][0] == "InputError" and "outside the tissue" in seq[-1][1]


def test_concurrent_sweep(gp):
    kw = dict(vary={"sigma_b": (0.1, 0.9, 9)}, quantity="relaxation", table="dict", n=1)
    a = gp.sweep("imposed-determinate", jobs=1, **kw)
    b = gp.sweep("imposed-determinate", jobs=3, **kw)
    assert a.keys() == b.keys()
    for k in a:
        assert list(a[k]) == list(b[k]), k

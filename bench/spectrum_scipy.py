#!/usr/bin/python3
"""spectrum_scipy.py - the SciPy peer of growphase's spectrum solvers.

Reads a pencil A x = mu B x written by bench_spectrum (--scipy), solves it as
a user would with Debian's python3-scipy, and prints one line:
    eigh_seconds eigsh_seconds mu_1 ... mu_K (eigh) mu_1 ... mu_K (eigsh)
- scipy.linalg.eigh(B, -A, subset_by_index=[n-K, n-1]): the same inverted
  symmetric-definite pencil that gp_spectrum_solve_dense hands to dsygvx
  (theta = -1/mu), the K wanted eigenpairs only (driver gvx, as in C);
- scipy.sparse.linalg.eigsh(A, k=K, M=B, sigma=0): ARPACK shift-invert about
  0, as gp_spectrum_solve_arpack does.
File format: int64 n, int64 K, then A and B as n*n float64, column-major.
Usage: /usr/bin/python3 spectrum_scipy.py FILE [REPEATS]
"""
import sys
import time

import numpy as np
import scipy.linalg
import scipy.sparse.linalg


def main():
    path = sys.argv[1]
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    with open(path, "rb") as f:
        n, k = (int(x) for x in np.fromfile(f, dtype=np.int64, count=2))
        a = np.fromfile(f, dtype=np.float64, count=n * n).reshape((n, n), order="F")
        b = np.fromfile(f, dtype=np.float64, count=n * n).reshape((n, n), order="F")
    te, ts = [], []
    for _ in range(reps):
        t0 = time.perf_counter()
        theta = scipy.linalg.eigh(b, -a, subset_by_index=[n - k, n - 1], driver="gvx")[0]
        te.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        w = scipy.sparse.linalg.eigsh(a, k=k, M=b, sigma=0.0, which="LM", return_eigenvectors=True)[0]
        ts.append(time.perf_counter() - t0)
    mu_e = np.sort(-1.0 / theta)[::-1][:k]
    mu_s = np.sort(w)[::-1][:k]
    print(" ".join(["%.6e" % np.median(te), "%.6e" % np.median(ts)] + ["%.17g" % x for x in mu_e] +
                   ["%.17g" % x for x in mu_s]))


if __name__ == "__main__":
    main()

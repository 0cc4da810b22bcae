#!/usr/bin/python3
"""test_netcdf.py - `simulate --fields FILE.nc` (and `sweep --out FILE.nc`) writes a CF netCDF-4 file that xarray opens, with the
parameters as attributes, and whose numbers are those of the run: L(t) equals the CSV rows of the same
run to the last digit, x and u satisfy u = x - X exactly, x at the ends gives L, and rho starts at rho0.
A failing run leaves no file behind.

usage: test_netcdf.py path/to/growphase
"""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np
import xarray as xr

gp = sys.argv[1]
tmp = tempfile.mkdtemp()
failures = 0


def ok(label, cond, detail=""):
    global failures
    print("%s %s%s" % ("PASS" if cond else "FAIL", label, (": " + detail) if detail else ""))
    failures += 0 if cond else 1


def run(args):
    return subprocess.run([gp] + args, capture_output=True, text=True, timeout=600)


for label, args, two, accurate in [
    ("S1 paper scheme", ["simulate", "S1", "--t-end", "10"], False, False),
    ("two-part-moduli accurate", ["simulate", "two-part-moduli", "--t-end", "4", "--scheme", "accurate", "--tol",
                                  "1e-3"], True, True),
]:
    nc = os.path.join(tmp, "f.nc")
    rows = os.path.join(tmp, "rows.csv")
    p = run(args + ["--fields", nc, "--out", rows])
    ok(label + ": exit 0", p.returncode == 0, p.stderr.strip())
    if p.returncode != 0:
        continue
    d = xr.open_dataset(nc)
    ok(label + ": dimensions time and X", set(d.sizes) == {"time", "X"}, str(dict(d.sizes)))
    want = {"x", "u", "v", "lambda", "L", "dLdt"} | (set() if two else {"rho"})
    ok(label + ": variables", want <= set(d.data_vars), str(sorted(d.data_vars)))
    a = d.attrs
    ok(label + ": CF conventions and version", a.get("Conventions") == "CF-1.8" and "growphase_version" in a)
    ok(label + ": scheme attribute", a.get("scheme") == ("accurate" if accurate else "paper"))
    params = ["param_E", "param_eta", "param_gamma"] + (["param_E_l", "param_E_r", "param_L_l0", "param_sigma_b"]
                                                        if two else ["param_zeta", "param_kappa", "param_D"])
    ok(label + ": parameters as attributes", all(k in a for k in params), str(sorted(k for k in a if k.startswith("param_"))))
    if accurate:
        ok(label + ": tolerance and error estimate", a.get("tolerance") == 1e-3 and 0 <= float(a["L_error_estimate"]) <= 1e-3,
           "%r %r" % (a.get("tolerance"), a.get("L_error_estimate")))
    with open(rows) as f:
        r = list(csv.DictReader(f))
    tL = np.array([[float(x["t"]), float(x["L"])] for x in r])
    ok(label + ": one snapshot per CSV row", d.sizes["time"] == len(tL), "%d vs %d" % (d.sizes["time"], len(tL)))
    if d.sizes["time"] == len(tL):
        # CSV numbers round-trip (15-17 digits), so equality is exact
        ok(label + ": time equals the CSV rows", np.array_equal(d.time.values, tL[:, 0]))
        dl = np.max(np.abs(d.L.values - tL[:, 1]))
        ok(label + ": L equals the CSV rows (last digit)", dl == 0.0, "max |diff| %g" % dl)
    x, u, X = d.x.values, d.u.values, d.X.values
    # u = x - X on the material grid: exact at t = 0 (u = 0), to rounding of x later (|x| <= L)
    err = np.max(np.abs(x - u - X[None, :]))
    ok(label + ": u = x - X", err <= 64 * np.finfo(float).eps * np.max(np.abs(x)), "max %g" % err)
    ends = np.max(np.abs((x[:, -1] - x[:, 0]) - d.L.values))
    ok(label + ": x at the ends gives L", ends <= 64 * np.finfo(float).eps * np.max(d.L.values), "max %g" % ends)
    if not two:
        ok(label + ": rho = rho0 at t = 0", np.all(d.rho.values[0] == 1.0))
    ok(label + ": no NaN", all(np.isfinite(d[v].values).all() for v in want))
    d.close()

# A run that fails leaves no file: dt beyond the forward-Euler limit is refused.
bad = os.path.join(tmp, "bad.nc")
p = run(["simulate", "sigma_b=0.5", "--t-end", "10", "--dt", "4.5", "--fields", bad])
ok("refused run: exit non-zero", p.returncode != 0, str(p.returncode))
ok("refused run: no file and no temporary left", not any(n.startswith("bad.nc") for n in os.listdir(tmp)),
   str(os.listdir(tmp)))
p = run(["simulate", "sigma_b=0.5", "--t-end", "1", "--fields", os.path.join(tmp, "no", "such", "dir.nc")])
ok("unwritable path: exit 4 with a message", p.returncode == 4 and "cannot write" in p.stderr, p.stderr.strip())

# sweep --out FILE.nc: the same numbers as the CSV of the same sweep, bit for bit (the CSV's digits
# read back exactly), a failed point as NaN with its status and message, the parameters as attributes.
for label, args in [
    ("sweep of a closed form", ["sweep", "S1", "--vary", "zeta=0.4:6:8", "--vary", "kappa=0.1:10:3:log", "--quantity",
                                "steady"]),
    ("sweep of the simulation", ["sweep", "imposed-determinate", "--vary", "sigma_b=0.2:0.6:3", "t=2", "--quantity",
                                 "simulation", "--scheme", "accurate", "--tol", "1e-3"]),
]:
    nc, rows = os.path.join(tmp, "s.nc"), os.path.join(tmp, "s.csv")
    p1, p2 = run(args + ["--out", nc]), run(args + ["--out", rows])
    ok(label + ": exit 0 (nc, csv)", p1.returncode == 0 and p2.returncode == 0, p1.stderr.strip() + p2.stderr.strip())
    if p1.returncode or p2.returncode:
        continue
    d = xr.open_dataset(nc)
    with open(rows) as f:
        r = list(csv.DictReader(f))
    ok(label + ": one point per CSV row", d.sizes["point"] == len(r), "%d vs %d" % (d.sizes["point"], len(r)))
    same = True
    for name in r[0].keys():
        col = d[name].values
        for i, row in enumerate(r):
            t = row[name]
            if name in ("status", "message") or col.dtype == object:
                same &= str(col[i]) == t
            else:
                same &= (np.isnan(col[i]) and t == "") or (t != "" and col[i] == float(t))
    ok(label + ": every cell equals the CSV's", same)
    ok(label + ": parameters as attributes", all(k in d.attrs for k in ("param_E", "param_L0")), str(sorted(d.attrs)))
    if "zeta" in d:
        ok(label + ": failed points (zeta f(rho0) >= E) are NaN with status failed",
           bool(np.all(np.isnan(d.length_ratio.values[d.status.values == "failed"]))) and "failed" in set(d.status.values))
    d.close()
ok("sweep --out FILE.nc --resume is refused", run(["sweep", "S1", "--vary", "zeta=1:2:2", "--quantity", "steady", "--out",
                                                   os.path.join(tmp, "r.nc"), "--resume"]).returncode == 2)
ok("no temporary files left", not [n for n in os.listdir(tmp) if ".tmp." in n], str(os.listdir(tmp)))

print("%d failure(s)" % failures)
sys.exit(1 if failures else 0)

#!/usr/bin/python3
"""test_schema.py - every command's --json output is one object that the committed JSON Schema
(data/schema/growphase.schema.json, draft 2020-12) accepts, with the envelope first and no NaN/inf.

usage: test_schema.py path/to/growphase path/to/data/schema/growphase.schema.json
Checks that the schema itself is valid and that it is not vacuous (doctored outputs are refused).
"""
import json
import os
import subprocess
import sys
import tempfile

import jsonschema

gp, schema_path = sys.argv[1], sys.argv[2]
schema = json.load(open(schema_path))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failures = 0


def refuse_constant(name):
    raise ValueError("non-finite number %s in JSON output" % name)


def run(args):
    p = subprocess.run([gp] + args, capture_output=True, text=True, timeout=600)
    if p.returncode not in (0, 1):  # validate exits 1 when a claim fails; the JSON is still whole
        raise RuntimeError("exit %d: %s" % (p.returncode, p.stderr.strip()))
    return json.loads(p.stdout, parse_constant=refuse_constant)


def check(label, args, command):
    global failures
    try:
        d = run(args)
        keys = list(d.keys())
        assert keys[:3] == ["growphase", "command", "status"], "envelope not first: %s" % keys[:3]
        assert d["command"] == command, "command %r, expected %r" % (d["command"], command)
        errors = sorted(validator.iter_errors(d), key=lambda e: list(e.path))
        if errors:
            raise AssertionError("; ".join("%s: %s" % (list(e.path), e.message) for e in errors[:3]))
        print("PASS %s" % label)
        return d
    except Exception as e:  # noqa: BLE001 - one line per failing check
        failures += 1
        print("FAIL %s: %s" % (label, e))
        return None


tmp = tempfile.mkdtemp()
traj = os.path.join(tmp, "s1.csv")
subprocess.run([gp, "simulate", "S1", "--t-end", "20", "--out", traj], check=True, capture_output=True)

cases = [
    ("eval steady", ["eval", "steady", "sigma_b=0.5", "--json"], "eval"),
    ("eval two_part (booleans, nulls)", ["eval", "two_part", "sigma_b=2", "E_l=1", "E_r=1.25", "eta_l=1.5",
                                         "gamma_l=1.5", "L_l=3", "L_r=4", "--json"], "eval"),
    ("eval active_modes (arrays)", ["eval", "active_modes", "zeta=2", "kappa=0.1", "n=12", "--json"], "eval"),
    ("simulate", ["simulate", "sigma_b=0.5", "--t-end", "5", "--json"], "simulate"),
    ("simulate accurate", ["simulate", "sigma_b=0.5", "--t-end", "5", "--scheme", "accurate", "--tol", "1e-4",
                           "--json"], "simulate"),
    ("spectrum", ["spectrum", "zeta=2", "kappa=0.1", "--json"], "spectrum"),
    ("spectrum exact two-part", ["spectrum", "sigma_b=0.5", "E_l=1", "E_r=1", "eta_l=1.5", "gamma_l=1.5",
                                 "L_l0=15", "L_r0=15", "--solver", "exact", "--json"], "spectrum"),
    ("scaling", ["scaling", "--eps", "0.5:1e-3:4", "--json"], "scaling"),
    ("track", ["track", "zeta=2", "--vary", "kappa=1:0.1:4", "--modes", "2", "--json"], "track"),
    ("run", ["run", "imposed-determinate", "two-part-matched", "--json"], "run"),
    ("orbit near onset", ["orbit", "zeta=2", "kappa=0.1478", "--start", "hopf", "--json"], "orbit"),
    ("boundary", ["boundary", "zeta=2", "--vary", "zeta=1.8:2:2", "--along", "kappa", "--json"], "boundary"),
    ("validate", ["validate", "S1", "--trajectory", traj, "--json"], "validate"),
]
if os.environ.get("GP_SCHEMA_REPORT", "1") == "1":
    cases.append(("report", ["report", "--json"], "report"))
for label, args, command in cases:
    check(label, args, command)

# The schema is not vacuous: doctored copies of a good output are refused.
good = run(["spectrum", "sigma_b=0.5", "--modes", "2", "--json"])
bad_cases = {
    "no envelope": {k: v for k, v in good.items() if k != "growphase"},
    "unknown command": dict(good, command="frobnicate"),
    "eigenvalue without re": dict(good, eigenvalues=[{"im": 0, "residual": 0}]),
    "stable as a word": dict(good, stable="yes"),
}
for label, d in bad_cases.items():
    if validator.is_valid(d):
        failures += 1
        print("FAIL schema accepts a doctored output (%s)" % label)
    else:
        print("PASS schema refuses a doctored output (%s)" % label)

print("%d failure(s)" % failures)
sys.exit(1 if failures else 0)

"""Shared helpers: the CLI to compare against ($GROWPHASE_CLI, set by ctest) and argument conversion."""
import json
import os
import subprocess

import pytest

CLI = os.environ.get("GROWPHASE_CLI", "build/growphase")


def cli(*args, check=True):
    """Run the CLI; returns (returncode, stdout, stderr)."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError("growphase %s failed (%d): %s" % (" ".join(args), p.returncode, p.stderr))
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args, "--json")[1])


def kwargs_of(assignments, typed=True):
    """name=value strings to keyword arguments.  typed: numbers as int/float (so the package's repr
    formatting is what reaches the library), else the CLI's text unchanged."""
    kw = {}
    for a in assignments:
        k, v = a.split("=", 1)
        if typed:
            try:
                v = int(v)
            except ValueError:
                try:
                    v = float(v)
                except ValueError:
                    pass
        kw[k] = v
    return kw


def drop_seconds(d):
    """The envelope without wall-clock times (the only members that differ between two runs)."""
    d = dict(d)
    d.pop("seconds", None)
    if isinstance(d.get("outputs"), dict):
        d["outputs"] = {k: v for k, v in d["outputs"].items() if k != "seconds"}
    return d


@pytest.fixture(scope="session")
def gp():
    import growphase

    return growphase


EPS = 2.220446049250313e-16


def cjson_number(v):
    """The double the CLI's JSON gives back for v: v itself.  The CLI prints every JSON number with
    gp_format_double, which reads back exactly (src/cli/output.c, exact_numbers; cJSON's own printing
    could be 1 ulp off), so the package's doubles must equal the CLI's to the last bit."""
    return v


def as_cli_json(x):
    """Apply cJSON's number printing to every float of a nested structure."""
    if isinstance(x, float):
        return cjson_number(x)
    if isinstance(x, dict):
        return {k: as_cli_json(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [as_cli_json(v) for v in x]
    return x

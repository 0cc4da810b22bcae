"""simulate: the package's summary equals the CLI's --json outputs, its arrays the --out CSV and its
fields the --fields netCDF file, exactly (the CSV and the JSON print round-trip digits; the netCDF
file holds the doubles): the same library run in-process and from the command line."""
import csv
import json
import os

import numpy as np
import pytest

from conftest import as_cli_json, cli, drop_seconds, kwargs_of

CASES = [
    ("S1", ["--t-end", "20"], {"t_end": 20}),
    ("", ["sigma_b=0.5", "--t-end", "20", "--scheme", "accurate", "--tol", "1e-4"],
     {"sigma_b": 0.5, "t_end": 20, "scheme": "accurate", "tol": 1e-4}),
    ("imposed-indeterminate", ["--t-end", "10"], {"t_end": 10}),
    ("two-part-matched", ["--t-end", "10", "--every", "0.5"], {"t_end": 10, "every": 0.5}),
    ("S3", ["kappa=0.2", "--t-end", "30"], {"t_end": 30, "kappa": 0.2}),
]


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) if r[k] != "" else np.nan for r in rows]) for k in rows[0]}


@pytest.mark.parametrize("scene,args,kw", CASES, ids=[c[0] or "no scene" for c in CASES])
def test_simulate_equals_cli(gp, tmp_path, scene, args, kw):
    out = str(tmp_path / "traj.csv")
    import json

    rc, txt, _ = cli("simulate", *([scene] if scene else []), *args, "--json", "--out", out)
    want = json.loads(txt)
    r = gp.simulate(scene or None, **kw)
    assert as_cli_json(drop_seconds(r.as_dict())) == drop_seconds(want)
    for k, v in want["outputs"].items():
        if k != "seconds":
            assert as_cli_json(getattr(r, k)) == v, k
    traj = read_csv(out)
    for k in ("t", "L", "dLdt"):
        assert np.array_equal(getattr(r, k), traj[k]), k
    if "L_l" in traj:
        assert np.array_equal(r.L_l, traj["L_l"]) and np.array_equal(r.L_r, traj["L_r"])
    else:
        assert r.L_l is None
    if "L_err" in traj:
        assert np.array_equal(r.L_err, traj["L_err"], equal_nan=True)


def test_fields_equal_netcdf(gp, tmp_path):
    xr = pytest.importorskip("xarray")
    nc = str(tmp_path / "f.nc")
    cli("simulate", "S1", "--t-end", "10", "--fields", nc)
    want = xr.open_dataset(nc)
    r = gp.simulate("S1", t_end=10, fields=True)
    ds = r.fields
    assert ds["rho"].dims == ("time", "X")
    for k in ("time", "X", "x", "u", "v", "rho", "lambda", "L", "dLdt"):
        assert np.array_equal(ds[k].values, want[k].values), k
    for k, v in want.attrs.items():
        if k.startswith("param_") or k in ("scheme", "dx", "dt", "scene", "growphase_version"):
            assert ds.attrs[k] == v, k
    want.close()


def test_fields_accurate_equal_netcdf(gp, tmp_path):
    xr = pytest.importorskip("xarray")
    nc = str(tmp_path / "f.nc")
    cli("simulate", "sigma_b=0.5", "--t-end", "5", "--scheme", "accurate", "--tol", "1e-3", "--fields", nc)
    want = xr.open_dataset(nc)
    ds = gp.simulate(sigma_b=0.5, t_end=5, scheme="accurate", tol=1e-3, fields=True).fields
    for k in ("time", "X", "x", "u", "v", "lambda", "L", "dLdt"):
        assert np.array_equal(ds[k].values, want[k].values), k
    assert "rho" not in ds
    assert ds.attrs["L_error_estimate"] == want.attrs["L_error_estimate"]
    want.close()


def test_scene_overrides(gp):
    sc = gp.scene("S1", kappa=0.5)
    assert sc.params["kappa"] == 0.5 and sc.params["zeta"] == 2.0 and sc.t_end == 200
    r = gp.simulate(sc, t_end=2)
    assert r.inputs["kappa"] == 0.5
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "..", "..", "data", "scenes", "S1.ini")
    assert gp.scene(path).params == gp.scene("S1").params


def test_unstable_run_raises(gp):
    with pytest.raises(gp.NumericalError):
        gp.simulate(sigma_b=0.5, t_end=10, dt=10)


def _read_csv(path):
    with open(path) as f:
        rows = [ln.strip() for ln in f if ln.strip() and not ln.startswith("#")]
    head = rows[0].split(",")
    data = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    return {h: data[:, i] for i, h in enumerate(head)}


@pytest.mark.parametrize("scene,extra", [("imposed-determinate", ["--t-end", "20"]),
                                         ("imposed-determinate", ["--t-end", "20", "sigma_b=0.6"]),
                                         ("S1", ["--t-end", "30"])])
def test_validate_equals_cli_json(gp, tmp_path, scene, extra):
    # The same CSV (parsed by strtod in the CLI, float() here: both exact) judged by the CLI and the
    # package: every claim equal to the last digit (the claims are one library function,
    # gp_validate_trajectory); sigma_b=0.6 is a trajectory of another tissue, so a claim must fail.
    path = str(tmp_path / "traj.csv")
    cli("simulate", scene, *[a for a in extra if "=" in a], *[a for a in extra if "=" not in a], "--out", path)
    rc, out, _ = cli("validate", scene, "--trajectory", path, "--json", check=False)
    want = json.loads(out)
    c = _read_csv(path)
    v = gp.validate(c["t"], c["L"], scene, dLdt=c.get("dLdt"), L_l=c.get("L_l"), L_r=c.get("L_r"), trajectory=path)
    assert as_cli_json(v.as_dict()) == want
    assert (rc == 1) == (not v.valid)
    if "sigma_b=0.6" in extra:
        assert not v.valid

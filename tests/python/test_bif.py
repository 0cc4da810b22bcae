"""gp.orbit and gp.boundary against the CLI's `orbit --json` and `boundary --json`: every number but
`seconds` (wall-clock time) equal to the last digit (the CLI prints doubles so that they read back
exactly, src/cli/output.c; the package calls the same library functions in the same order, so equality
is exact, not within a tolerance), on cheap cases (meshes of 16-32 Chebyshev intervals, a few seconds
each); the CLI's bad input raises InputError with the library's message where the library gives one,
a numerical failure NumericalError, each where the CLI exits 2 and 3."""
import doctest

import numpy as np
import pytest

from conftest import cli, cli_json, drop_seconds

ORBIT_CASES = [
    # (CLI arguments, keyword arguments of gp.orbit)
    ("zeta=2 kappa=0.1478 --start hopf --mesh 24", dict(zeta=2, kappa=0.1478, start="hopf", mesh=24)),
    ("S3 --mesh 16 --t-skip 400", dict(scene="S3", mesh=16, t_skip=400)),
    ("zeta=2 kappa=0.1478 --start hopf --mesh 16 --check-mesh 20",
     dict(zeta=2, kappa=0.1478, start="hopf", mesh=16, check_mesh=20)),
    ("zeta=2 --vary kappa=0.13:0.16:4 --mesh 16", dict(zeta=2, vary={"kappa": (0.13, 0.16, 4)}, mesh=16)),
    # rk8pd: the BDF start run fails here at N = 16 (a negative stretch; the same CLI error before and after)
    ("zeta=2 kappa=0.12 --mesh 16 --t-skip 400 --tol 1e-9 --integrator rk8pd",
     dict(zeta=2, kappa=0.12, mesh=16, t_skip=400, tol=1e-9, integrator="rk8pd")),
    # the P1 time-stepper's check from the orbit's state, and the start run on a coarser mesh
    ("zeta=2 kappa=0.1478 --start hopf --mesh 16 --check-run 3 --check-run-tol 1e-4",
     dict(zeta=2, kappa=0.1478, start="hopf", mesh=16, check_run=3, check_run_tol=1e-4)),
    ("S3 --mesh 32 --start-mesh 24", dict(scene="S3", mesh=32, start_mesh=24)),
]


@pytest.mark.parametrize("args,kw", ORBIT_CASES, ids=[c[0] for c in ORBIT_CASES])
def test_orbit_equals_cli_json(gp, args, kw):
    want = cli_json("orbit", *args.split())
    r = gp.orbit(**kw)
    got = r.as_dict()
    for d in (got, want):  # the check run's own wall-clock time
        d.get("run_check", {}).pop("seconds", None)
    assert drop_seconds(got) == drop_seconds(want)
    if "check_run" in kw:
        assert r.run_check["periods"] == kw["check_run"] and r.run_check["crossings"] >= 3
    if "start_mesh" in kw:
        assert r.start_orbit["mesh"] == kw["start_mesh"]
    if r.branch is None:
        m = np.array([complex(x["re"], x["im"]) for x in want["floquet_multipliers"]])
        assert r.floquet_multipliers.dtype == complex and np.array_equal(r.floquet_multipliers, m)
        assert r.period == want["period"] and r.L_max == want["L_max"] and r.stable == want["stable"]
        N = want["mesh"]
        assert r.X.shape == (N + 1,) and r.y0.ndim == 1 and np.isfinite(r.y0).all()
    else:
        assert r.values.tolist() == [x["kappa"] for x in want["branch"]]
        assert r.L_amplitude.tolist() == [x["L_amplitude"] for x in want["branch"]]
        assert r.stable.tolist() == [x["stable"] for x in want["branch"]]


def test_orbit_vary_as_text(gp):
    # vary= as the CLI's text and as a dict give the same grid (the library's parser)
    a = gp.orbit(zeta=2, vary="kappa=0.14:0.16:2", mesh=16)
    b = gp.orbit(zeta=2, vary={"kappa": (0.14, 0.16, 2)}, mesh=16)
    assert drop_seconds(a.as_dict()) == drop_seconds(b.as_dict())


BOUNDARY_CASES = [
    ("zeta=2 --vary zeta=1.9:2:2 --along kappa --mesh 32",
     dict(zeta=2, vary={"zeta": (1.9, 2, 2)}, along="kappa", mesh=32)),
    ("zeta=2 --vary zeta=2:2.1:2 --along kappa=1:0.01 --mesh 24 --xtol 1e-10",
     dict(zeta=2, vary="zeta=2:2.1:2", along=("kappa", 1, 0.01), mesh=24, xtol=1e-10)),
    ("zeta=2 rho_bc=neumann --vary zeta=2:2.2:2 --along kappa --mesh 16",
     dict(zeta=2, rho_bc="neumann", vary={"zeta": (2, 2.2, 2)}, along="kappa", mesh=16)),
    # NAME2 other than kappa without a range: the library's default 100x .. 1/100x its value (E = 1)
    ("zeta=2 kappa=0.2 --vary zeta=2:2.05:2 --along E --mesh 16",
     dict(zeta=2, kappa=0.2, vary="zeta=2:2.05:2", along="E", mesh=16)),
]


@pytest.mark.parametrize("args,kw", BOUNDARY_CASES, ids=[c[0] for c in BOUNDARY_CASES])
def test_boundary_equals_cli_json(gp, args, kw):
    want = cli_json("boundary", *args.split())
    b = gp.boundary(**kw)
    assert drop_seconds(b.as_dict()) == drop_seconds(want)
    an, vn = want["along"], want["vary"]
    assert b.along_values.tolist() == [x[an] for x in want["points"]]
    assert b.values.tolist() == [x[vn] for x in want["points"]]
    assert b.mode_index.tolist() == [x["mode_index"] for x in want["points"]]
    assert [None if np.isnan(v) else v for v in b.lyapunov] == [x["lyapunov"] for x in want["points"]]


def test_boundary_closed_form(gp):
    # an independent reference: at rho_bc = rho0 the trace of MODEL.md's 2x2 per mode vanishes at
    # kappa_c = 0.15275330216397 for zeta = 2 (the value); the semi-discrete model at N = 32
    # resolves the critical mode (n = 7 at zeta = 2) to far better than 1e-8.
    b = gp.boundary(zeta=2, vary={"zeta": (2, 2.05, 2)}, along="kappa", mesh=32)
    assert abs(b.along_values[0] - 0.15275330216397) < 1e-8
    assert b.hopf.all() and (b.lyapunov < 0).all()


# ---- bad input: (CLI arguments, gp call, word of the message[, True: the library's message, the same
# text as the CLI's]); the others are the package's own option checks, phrased for keywords ------------
BAD = [
    ("orbit zeta=2 --mesh 4", lambda gp: gp.orbit(zeta=2, mesh=4), "mesh"),
    ("orbit zeta=2 --mesh 300", lambda gp: gp.orbit(zeta=2, mesh=300), "mesh"),
    ("orbit zeta=2 --mesh 2.5", lambda gp: gp.orbit(zeta=2, mesh=2.5), "mesh"),
    ("orbit zeta=2 --start nowhere", lambda gp: gp.orbit(zeta=2, start="nowhere"), "start"),
    ("orbit zeta=2 --integrator euler", lambda gp: gp.orbit(zeta=2, integrator="euler"), "integrator"),
    ("orbit zeta=2 --tol 1", lambda gp: gp.orbit(zeta=2, tol=1), "tol"),
    ("orbit zeta=2 --t-skip -1", lambda gp: gp.orbit(zeta=2, t_skip=-1), "t_skip"),
    ("orbit zeta=2 --check-mesh 2", lambda gp: gp.orbit(zeta=2, check_mesh=2), "check_mesh"),
    ("orbit zeta=2 --check-run 2", lambda gp: gp.orbit(zeta=2, check_run=2), "check_run"),
    ("orbit zeta=2 --check-run-tol 2", lambda gp: gp.orbit(zeta=2, check_run_tol=2), "check_run_tol"),
    ("orbit zeta=2 --start-mesh 4", lambda gp: gp.orbit(zeta=2, start_mesh=4), "start_mesh"),
    ("orbit zeta=2 --hopf-param nope", lambda gp: gp.orbit(zeta=2, hopf_param="nope"), "nope"),
    ("orbit zeta=2 --vary kappa=0.1:0.2:1", lambda gp: gp.orbit(zeta=2, vary={"kappa": (0.1, 0.2, 1)}), "COUNT", True),
    ("orbit zeta=2 --vary kappa=0.1:0.1:3", lambda gp: gp.orbit(zeta=2, vary="kappa=0.1:0.1:3"), "kappa", True),
    ("orbit zeta=2 --vary nope=0.1:0.2:3", lambda gp: gp.orbit(zeta=2, vary="nope=0.1:0.2:3"), "nope"),
    ("orbit zeta=2 kappa=-1", lambda gp: gp.orbit(zeta=2, kappa=-1), "kappa", True),
    ("orbit sigma_b=0.5", lambda gp: gp.orbit(sigma_b=0.5), "active model only", True),
    ("orbit zeta=2 rho_bc=zero", lambda gp: gp.orbit(zeta=2, rho_bc="zero"), "rho_bc = zero", True),
    ("orbit zeta=2 kappa=1 --start hopf --mesh 16", lambda gp: gp.orbit(zeta=2, kappa=1, start="hopf", mesh=16),
     "square-root law", True),
    ("boundary zeta=2 --vary zeta=1:2:3 --along nope", lambda gp: gp.boundary(zeta=2, vary="zeta=1:2:3", along="nope"),
     "nope"),
    ("boundary zeta=2 --vary zeta=1:2:3 --along kappa=1:1",
     lambda gp: gp.boundary(zeta=2, vary="zeta=1:2:3", along="kappa=1:1"), "FROM != TO"),
    ("boundary zeta=2 --vary zeta=1:2:3 --along kappa=1",
     lambda gp: gp.boundary(zeta=2, vary="zeta=1:2:3", along="kappa=1"), "FROM:TO"),
    ("boundary zeta=2 --vary zeta=1:2:0 --along kappa",
     lambda gp: gp.boundary(zeta=2, vary={"zeta": (1, 2, 0)}, along="kappa"), "COUNT", True),
    ("boundary zeta=2 --vary zeta=1:2:3 --along kappa --xtol 1",
     lambda gp: gp.boundary(zeta=2, vary="zeta=1:2:3", along="kappa", xtol=1), "xtol"),
    ("boundary zeta=2 --vary zeta=1:2:3 --along kappa --mesh 7",
     lambda gp: gp.boundary(zeta=2, vary="zeta=1:2:3", along="kappa", mesh=7), "mesh"),
    ("boundary zeta=2 D=0 --vary zeta=1:2:3 --along D",
     lambda gp: gp.boundary(zeta=2, D=0, vary="zeta=1:2:3", along="D"), "not positive", True),
    ("boundary sigma_b=0.5 --vary E=1:2:2 --along kappa",
     lambda gp: gp.boundary(sigma_b=0.5, vary="E=1:2:2", along="kappa"), "active model only", True),
]


@pytest.mark.parametrize("case", BAD, ids=[c[0] for c in BAD])
def test_bad_input(gp, case):
    args, call, word = case[:3]
    rc, _, err = cli(*args.split(), check=False)
    assert rc == 2, err
    with pytest.raises(gp.InputError) as e:
        call(gp)
    assert isinstance(e.value, ValueError)
    assert word in str(e.value)
    if len(case) > 3:  # the library's message: the same text as the CLI's
        assert "growphase: error: " + str(e.value) + "\n" == err


def test_numerical_failure(gp):
    # the run comes (nearly) to rest near onset: Newton collapses onto the steady state (CLI exit 3)
    rc, _, err = cli("orbit", "zeta=2", "kappa=0.14", "--mesh", "16", "--t-skip", "300", check=False)
    assert rc == 3, err
    with pytest.raises(gp.NumericalError) as e:
        gp.orbit(zeta=2, kappa=0.14, mesh=16, t_skip=300)
    assert isinstance(e.value, RuntimeError) and str(e.value) in err


@pytest.mark.parametrize("name", ["orbit", "boundary"])
def test_docstring_examples_run(gp, name):
    f = getattr(gp, name)
    assert "Parameters" in f.__doc__ and ">>>" in f.__doc__
    t = doctest.DocTestFinder().find(f, name, globs={"gp": gp})[0]
    r = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    r.run(t)
    assert r.failures == 0

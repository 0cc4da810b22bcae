"""spectrum: the package against the CLI's --json (exact equality of every number but `seconds`,
which is wall-clock time; see test_eval.py for why equality is exact), one part, two parts, active
rho_bc = rho0 and neumann, every solver."""
import numpy as np
import pytest

from conftest import as_cli_json, cli_json, drop_seconds, kwargs_of

CASES = [
    ("sigma_b=0.5", {}),
    ("sigma_b=0.5", {"solver": "exact"}),
    ("sigma_b=0.5", {"solver": "arpack", "modes": 4}),
    ("sigma_b=0.5 E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 L_l0=15 L_r0=15", {"solver": "exact"}),
    ("sigma_b=0.5 E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 L_l0=15 L_r0=15", {"family": "poly", "basis": 16}),
    ("zeta=2 kappa=1", {}),
    ("zeta=2 kappa=0.1", {"modes": 8}),
    ("zeta=2 kappa=0.1", {"solver": "exact", "modes": 8}),
    ("zeta=2 kappa=0.1 rho_bc=neumann", {"modes": 5}),
    ("zeta=2 kappa=0.1 rho_bc=neumann", {"solver": "dense", "family": "poly", "basis": 20, "modes": 5}),
    ("zeta=2 kappa=0.5", {"solver": "dense", "check": False}),
]


def cli_args(opts):
    a = []
    for k, v in opts.items():
        if k == "check":
            a += [] if v else ["--no-check"]
        else:
            a += ["--" + k, str(v)]
    return a


@pytest.mark.parametrize("args,opts", CASES, ids=["%s %s" % c for c in CASES])
def test_spectrum_equals_cli_json(gp, args, opts):
    args = args.split()
    want = cli_json("spectrum", *args, *cli_args(opts))
    r = gp.spectrum(**kwargs_of(args), **opts)
    assert as_cli_json(drop_seconds(r.as_dict())) == drop_seconds(want)
    ev = np.array([complex(e["re"], e["im"]) for e in want["eigenvalues"]])
    assert r.eigenvalues.dtype == complex and r.eigenvalues.ndim == 1
    assert [complex(*as_cli_json([z.real, z.imag])) for z in r.eigenvalues] == list(ev)
    assert r.stable == want["stable"] and r.oscillatory == want["oscillatory"] and r.solver == want["solver"]
    assert r.mode_index.shape == ev.shape and r.residual.shape == ev.shape


def test_least_stable_first(gp):
    r = gp.spectrum(zeta=2, kappa=0.1, modes=8)
    assert np.all(np.diff(r.eigenvalues.real) <= 0)
    assert not r.stable and r.oscillatory


@pytest.mark.parametrize("args,opts", [("sigma_b=0.5", {"modes": 3}), ("zeta=2 kappa=0.1", {"modes": 3})])
def test_eigenfunctions_equal_cli_json(gp, args, opts):
    # --eigenfunctions: the arrays on the result and in as_dict() equal the CLI's to the last digit.
    args = args.split()
    want = cli_json("spectrum", *args, *cli_args(opts), "--eigenfunctions")
    r = gp.spectrum(**kwargs_of(args), **opts, eigenfunctions=True)
    assert as_cli_json(drop_seconds(r.as_dict())) == drop_seconds(want)
    f = r.eigenfunctions
    assert f["du"].shape == (3, 101) and f["drho"].shape == (3, 101) and f["X_over_L0"].shape == (101,)
    # the stated normalisation, an exact relation of the output: max |du| = 1 (to rounding, 1e-12)
    assert np.allclose(np.abs(f["du"]).max(axis=1), 1.0, rtol=0, atol=1e-12)
    assert gp.spectrum(sigma_b=0.5).eigenfunctions is None

"""Every eval quantity: the package's as_dict() equals the CLI's --json, to the last digit.

Reference: the CLI itself (an independent front end over the same library: its own argument parsing,
its own JSON writer).  cJSON prints 15 significant digits, or 17 where 15 would not read back, so
json.loads gives back the very double the library computed: equality is exact (no tolerance).
"""
import pytest

from conftest import as_cli_json, cli, cli_json, cjson_number, drop_seconds, kwargs_of

# One or more cases per quantity of `eval --list` (the README's examples among them).
CASES = [
    "regime sigma_b=0.5",
    "regime zeta=2 rho_hat=1.7",
    "regime sigma_b=1.2 E_l=1 E_r=2",
    "steady sigma_b=0.5",
    "steady zeta=2 kappa=0.1",
    "steady sigma_b=0.5 E_l=1 E_r=2 L_l0=3 L_r0=4",
    "steady sigma_b=0.7 d=3",
    "velocity sigma_b=1.5 x=0.3 L=20",
    "velocity sigma_b=2 eta=1.3 gamma=0.7 x=-4.1 L=9.3",
    "growth_rate zeta=10 L=40",
    "growth_rate sigma_b=1.5 L=3.7",
    "growing_length sigma_b=1.5 t=3.3",
    "midpoint sigma_b=1.5 L=20 L0=10",
    "two_part sigma_b=2 E_l=1 E_r=1.25 eta_l=1.5 gamma_l=1.5 L_l=30 L_r=30 L_l0=15 L_r0=15",
    "fractions sigma_b=2 E_l=1 E_r=1.25 eta_l=1.5 gamma_l=1.5",
    "mixed sigma_b=1.5 E_l=1 E_r=2 L_l0=15 L_r0=15",
    "green x=0.2 y=-1.1 L=5",
    "relaxation sigma_b=0.5 n=1",
    "relaxation sigma_b=0.999 n=3 L0=7",
    "active_modes zeta=2 kappa=0.1 n=12",
    "simulation sigma_b=0.5 t=5",
    "simulation zeta=2 t=3",
    "regulation rho=0.8",
    "seth_hill lambda=2 m=0",
    "seth_hill lambda=1.7 m=-2",
    "spectrum sigma_b=0.5",
    "spectrum zeta=2 kappa=0.1 n=4",
]


def test_every_quantity_covered(gp):
    covered = {c.split()[0] for c in CASES}
    rc, out, _ = cli("eval", "--list")
    listed = {line.split()[0] for line in out.splitlines()[1:] if line.strip() and not line.startswith(" ")
              and not line.startswith("parameters")}
    assert set(gp.quantities()) == listed
    assert listed <= covered, listed - covered


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("typed", [True, False], ids=["numbers", "text"])
def test_eval_equals_cli_json(gp, case, typed):
    q, *args = case.split()
    want = cli_json("eval", q, *args)
    kw = kwargs_of(args, typed)
    params = {"lambda": kw.pop("lambda")} if "lambda" in kw else None
    r = gp.eval(q, params, **kw)
    assert as_cli_json(drop_seconds(r.as_dict())) == drop_seconds(want)
    for k, v in want["outputs"].items():  # every output an attribute
        if k != "seconds" and not isinstance(v, list):
            assert as_cli_json(getattr(r, k)) == v


def test_attributes(gp):
    r = gp.eval("steady", sigma_b=0.5)
    assert r.length_ratio == 2.0 and r["length"] == 20.0
    assert r.inputs["sigma_b"] == 0.5 and r.method == "closed form"
    with pytest.raises(AttributeError):
        r.no_such_output
    r = gp.eval("active_modes", zeta=2, kappa=0.1, n=3)
    assert r.mu_re.shape == (6,) and r.mu_re.dtype.kind == "f"
    assert gp.eval("seth_hill", lambda_=2, m=0).strain == gp.eval("seth_hill", {"lambda": 2}, m=0).strain


def test_float_repr_round_trips(gp):
    # 0.1 + 0.2 has no 15-digit form: the package passes repr (17 digits), the library reads the same double
    x = 0.1 + 0.2
    r = gp.eval("velocity", sigma_b=1.5, x=x, L=20)
    assert r.inputs["x"] == x
    assert cjson_number(r.v) == cli_json("eval", "velocity", "sigma_b=1.5", "x=%r" % x, "L=20")["outputs"]["v"]

"""The CLI's bad-input table (tests/cli/test_bad_input.sh), from Python: each case raises InputError
(a ValueError), and where the CLI's message comes from the library (gp_last_error) the exception
carries the very same text.  Cases that are about the CLI's own syntax (unknown options, a name given
twice on a command line, usage lines) have no Python form and are left out; option errors
(modes=0, t_end=-1, ...) are the package's own and are checked for the exception and the word."""
import pytest

from conftest import cli, kwargs_of

# (CLI arguments, word the message must hold); the Python call is derived from the arguments.
LIBRARY_CASES = [
    ("eval velocity sigma_b=2 eta=-1 x=0 L=1", "eta"),
    ("eval velocity sigma_b=2 eta=0 x=0 L=1", "eta"),
    ("eval velocity sigma_b=2 gamma=nan x=0 L=1", "gamma"),
    ("eval velocity sigma_b=2 E=inf x=0 L=1", "E"),
    ("eval velocity sigma_b=1e999 x=0 L=1", "sigma_b"),
    ("eval velocity sigma_b= x=0 L=1", "sigma_b"),
    ("eval velocity sigma_b=abc x=0 L=1", "sigma_b"),
    ("eval velocity sigma_b=2x x=0 L=1", "sigma_b"),
    ("eval velocity sigma_b=2 etta=1 x=0 L=1", "unknown parameter 'etta'"),
    ("eval velocity sigma_b=2 L=1", "needs parameter x"),
    ("eval velocity sigma_b=2 zeta=3 x=0 L=1", "not both"),
    ("eval velocity x=0 L=1", "no drive"),
    ("eval velocity sigma_b=2 x=3 L=1", "outside the tissue"),
    ("eval steady sigma_b=1.5", "grows perennially"),
    ("eval steady zeta=4", "grows perennially"),
    ("eval steady sigma_b=1.2 E_l=1 E_r=2 L_l0=1 L_r0=1", "E_l"),
    ("eval growth_rate sigma_b=0.5 L=3", "growing branch"),
    ("eval growing_length sigma_b=0.5 t=1", "needs s > E"),
    ("eval relaxation sigma_b=1.5 n=1", "relaxation"),
    ("eval relaxation sigma_b=0.5 n=1.5", "integer"),
    ("eval steady sigma_b=0.5 d=4", "integer"),
    ("eval active_modes zeta=2 n=3 rho_bc=dirichlet", "rho_bc"),
    ("eval active_modes zeta=2 n=3 rho_bc=neumann", "rho_bc = rho0"),
    ("eval active_modes sigma_b=0.5 n=3", "zeta"),
    ("eval fractions sigma_b=3.1 E_l=1 E_r=3", "interface outruns"),
    ("eval fractions sigma_b=2 E_l=1 E_r=3", "both parts must grow"),
    ("eval steady sigma_b=0.5 E_l=1 E_r=2 L_l0=3", "L_l0 and L_r0"),
    ("eval steady sigma_b=0.5 E_l=1 E_r=2 d=2", "d = 2"),
    ("eval seth_hill lambda=0 m=1", "lambda"),
    ("eval steady sigma_b=0.5\x1b[31mRED", "sigma_b"),
    ("spectrum sigma_b=1.5", "grows perennially"),
    ("spectrum sigma_b=0.5 eta=-1", "eta"),
    ("spectrum zeta=2 rho_bc=zero", "rho_bc = zero"),
    ("simulate sigma_b=nan --t-end 1", "sigma_b"),
    ("run nosuchscene", "unknown scene"),
    ("sweep nosuchscene --vary kappa=1:2:3 --quantity steady", "unknown scene"),
]


def py_call(gp, args):
    cmd, *rest = args
    assign = [a for a in rest if "=" in a and not a.startswith("--")]
    kw = kwargs_of(assign, typed=False)  # the CLI's text, unchanged
    params = {k: kw.pop(k) for k in list(kw) if k == "lambda"}
    if cmd == "eval":
        return lambda: gp.eval(rest[0], params, **kw)
    if cmd == "spectrum":
        return lambda: gp.spectrum(params, **kw)
    if cmd == "simulate":
        return lambda: gp.simulate(params=kw, t_end=1)
    if cmd == "run":
        return lambda: gp.run(rest[0])
    if cmd == "sweep":
        return lambda: gp.sweep(rest[0], vary={"kappa": (1, 2, 3)}, quantity="steady")
    raise AssertionError(cmd)


@pytest.mark.parametrize("args,word", LIBRARY_CASES, ids=[c[0] for c in LIBRARY_CASES])
def test_same_message_as_cli(gp, args, word):
    argv = args.split()
    rc, out, err = cli(*argv, check=False)
    assert rc == 2 and out == ""
    cli_msg = err.strip().splitlines()[0]
    assert cli_msg.startswith("growphase: error: ")
    with pytest.raises(gp.InputError) as e:
        py_call(gp, argv)()
    assert isinstance(e.value, ValueError)
    assert str(e.value) == cli_msg[len("growphase: error: "):]
    assert word in str(e.value)
    assert "\x1b" not in str(e.value)


# The package's own option checks (the CLI's equivalents are its usage errors).
OPTION_CASES = [
    (lambda gp: gp.eval("velocityy", sigma_b=2), "unknown quantity"),
    (lambda gp: gp.spectrum(sigma_b=0.5, basis=3, modes=6), "must exceed"),
    (lambda gp: gp.spectrum(sigma_b=0.5, modes=0), "modes"),
    (lambda gp: gp.spectrum(sigma_b=0.5, basis=100000000), "basis"),
    (lambda gp: gp.spectrum(sigma_b=0.5, solver="lapack"), "solver"),
    (lambda gp: gp.simulate(sigma_b=0.5), "t_end"),
    (lambda gp: gp.simulate(sigma_b=0.5, t_end=-1), "t_end"),
    (lambda gp: gp.simulate(sigma_b=0.5, t_end=10, every=0), "every"),
    (lambda gp: gp.simulate(sigma_b=0.5, t_end=10, scheme="accurate", integrator="rk4"), "integrator"),
    (lambda gp: gp.run("S1", t_end=-5), "t_end"),
    (lambda gp: gp.sweep("S1", vary={"kapa": (1, 2, 3)}, quantity="steady"), "kapa"),
    (lambda gp: gp.sweep("S1", vary={"kappa": (1, 2, 0)}, quantity="steady"), "COUNT"),
    (lambda gp: gp.sweep("S1", vary={"kappa": (-1, 2, 3, "log")}, quantity="steady"), "log axis"),
    (lambda gp: gp.sweep("S1", vary={}, quantity="steady"), "one or two"),
    (lambda gp: gp.sweep("S1", vary={"kappa": (1, 2, 3)}, quantity="nope"), "unknown quantity"),
    (lambda gp: gp.eval("steady", sigma_b=True), "number"),
]


@pytest.mark.parametrize("call,word", OPTION_CASES, ids=[c[1] for c in OPTION_CASES])
def test_option_errors(gp, call, word):
    with pytest.raises(gp.InputError) as e:
        call(gp)
    assert word in str(e.value)


def test_numerical_error_is_runtime_error(gp):
    rc, _, err = cli("simulate", "sigma_b=0.5", "--t-end", "10", "--dt", "10", check=False)
    with pytest.raises(gp.NumericalError) as e:
        gp.simulate(sigma_b=0.5, t_end=10, dt=10)
    assert isinstance(e.value, RuntimeError)
    assert rc == 3 and err.splitlines()[0] == "growphase: error: " + str(e.value)

"""_api.py - the functions that mirror the CLI's commands (eval, spectrum, simulate, ...)."""
import math
import warnings

import numpy as np

from . import _core
from ._core import ARPACK_LOCK, InputError, NumericalError, check, ffi, inputs_dict, lib, s
from ._progress import Hook as _Hook

__all__ = ["eval", "quantities", "spectrum", "simulate", "scaling", "track", "run", "sweep", "validate",
           "Result", "SpectrumResult", "SimulateResult"]


def _envelope(command, body):
    env = {"growphase": _core.version(), "command": command, "status": "ok"}
    env.update(body)
    return env


def _note_unused(p, who, scene_given=None):
    for i in range(lib.GP_NPARAMS):
        if p.given[i] and not p.used[i]:
            name = s(lib.gp_param_info_of(i).name)
            by = " by the scene" if scene_given is not None and name in scene_given else ""
            warnings.warn("parameter %s was given%s but %s does not use it" % (name, by, who), stacklevel=3)


class _Outputs:
    """Outputs as attributes (``r.length_ratio``) and items (``r["length_ratio"]``)."""

    outputs = {}

    def __getattr__(self, name):
        try:
            return self.__dict__["outputs"][name]
        except KeyError:
            raise AttributeError("%s has no output %r (outputs: %s)"
                                 % (type(self).__name__, name, ", ".join(self.__dict__.get("outputs", {})))) from None

    def __getitem__(self, name):
        return self.outputs[name]

    def __dir__(self):
        return list(super().__dir__()) + list(self.outputs)


def _out_value(o):
    k = o.kind
    if k == lib.GP_OUT_NUM:
        return o.num
    if k == lib.GP_OUT_WORD:
        return s(o.word)
    if k == lib.GP_OUT_BOOL:
        return bool(o.b)
    if k == lib.GP_OUT_NULL:
        return None
    return np.frombuffer(ffi.buffer(o.arr, o.n * 8), dtype=np.float64).copy()


def _json_value(v):
    if isinstance(v, np.ndarray):
        return [_core._num(x) for x in v]
    if isinstance(v, float):
        return _core._num(v)
    return v


class Result(_Outputs):
    """The answer of `eval`: every output an attribute, plus `quantity`, `inputs` (every parameter the
    computation read, defaults included), `method`, `reason`, `assumptions`, `errors` (estimated absolute
    errors where stated) and `as_dict()` (the CLI's ``--json`` object)."""

    def __init__(self, command, r, p):
        self.command = command
        self.quantity = s(r.quantity)
        self.outputs = {}
        self.errors = {}
        for i in range(r.nout):
            o = r.out[i]
            name = s(o.name)
            self.outputs[name] = _out_value(o)
            if o.kind == lib.GP_OUT_NUM and not math.isnan(o.err):
                self.errors[name] = o.err
        self.inputs = inputs_dict(p)
        self.method = s(r.method)
        self.reason = s(r.reason)
        self.assumptions = s(r.assumptions)
        self.seconds = None if math.isnan(r.seconds) else r.seconds

    def as_dict(self):
        """The object ``growphase eval QUANTITY ... --json`` prints (json.loads of it compares equal)."""
        body = {"quantity": self.quantity, "inputs": dict(self.inputs),
                "outputs": {k: _json_value(v) for k, v in self.outputs.items()}}
        for k in ("method", "reason", "assumptions"):
            if getattr(self, k):
                body[k] = getattr(self, k)
        if self.seconds is not None:
            body["seconds"] = self.seconds
        return _envelope(self.command, body)

    def __repr__(self):
        return "Result(%r, %s)" % (self.quantity, ", ".join("%s=%r" % kv for kv in self.outputs.items()))


def quantities():
    """The quantities of `eval`: {name: (inputs, outputs)} as ``growphase eval --list`` shows them.

    Example
    -------
    >>> "steady" in gp.quantities()
    True
    """
    out = {}
    for i in range(lib.gp_quantity_count()):
        q = lib.gp_quantity_at(i)
        out[s(q.name)] = (s(q.inputs), s(q.outputs))
    return out


def _quantity(name):
    q = lib.gp_quantity_lookup(name.encode())
    if q == ffi.NULL:
        raise InputError("eval: unknown quantity '%s'; known quantities: %s" % (name, s(lib.gp_quantity_names())),
                         "invalid-input")
    return q


def _eval_c(q, p):
    """Evaluate quantity q on params p; returns a Result (raises on failure)."""
    r = ffi.new("gp_result *")
    lib.gp_result_init(r, q.name)
    try:
        if q.flags & lib.GP_QUANTITY_SERIAL:
            with ARPACK_LOCK:
                st = lib.gpy_quantity_eval(q, p, r)
        else:
            st = lib.gpy_quantity_eval(q, p, r)
        check(st)
        return Result("eval", r, p)
    finally:
        lib.gp_result_clear(r)


def eval(quantity, params=None, **kw):
    """Evaluate a quantity of the library's table (``growphase eval QUANTITY name=value ...``).

    Parameters
    ----------
    quantity : str
        One of `gp.quantities()`: regime, steady, velocity, growth_rate, growing_length, midpoint,
        two_part, fractions, mixed, green, relaxation, active_modes, simulation, regulation,
        seth_hill, spectrum.
    params : dict, optional
        Parameters by name (for names that are Python keywords: ``{"lambda": 2}``, or ``lambda_=2``).
    **kw
        Parameters as keywords, with the CLI's names and defaults (`growphase eval --list`), validated
        by the library exactly as the CLI's ``name=value`` (floats are passed with repr, so they read
        back to the same double).

    Returns
    -------
    Result
        Every output an attribute; ``.as_dict()`` is the CLI's ``--json`` object.

    Raises
    ------
    InputError
        A bad, missing or unknown parameter, or a request outside the model's domain.
    NumericalError
        A numerical failure (for example the `spectrum` quantity's ARPACK not converging).

    Example
    -------
    >>> import growphase as gp
    >>> gp.eval("steady", sigma_b=0.5).length_ratio
    2.0
    >>> gp.eval("seth_hill", lambda_=2, m=0).strain  # ln 2
    0.6931471805599453
    """
    q = _quantity(quantity)
    p = _core.new_params()
    allp = dict(params or {})
    allp.update(kw)
    _core.assign(p, allp)
    r = _eval_c(q, p)
    _note_unused(p, s(q.name))
    return r


# ---- spectrum ------------------------------------------------------------------


class SpectrumResult:
    """Eigenvalues of the linearisation about the steady state, least stable first.

    Attributes: eigenvalues (complex array), residual, drift (NaN where not computed), err (bound on
    the relative error of each eigenvalue, NaN where not bounded), resolved (bool array; None if the
    2N check did not run), mode_index (int array, 0 where not determined), stable, oscillatory,
    neutral_modes, unresolved, solver, method ("closed_form", "dispersion", "galerkin"), tol, tried,
    basis (N asked for), basis_family, N (N of the values reported), dim, drift_tol (Galerkin only,
    else None), roots_counted (non-Galerkin), arpack_sigma, arpack_nev, arpack_nconv, arpack_iters
    (ARPACK), eigenfunctions (None, or a dict of arrays X_over_L0 (101,), du, drho (complex, K x 101)),
    seconds, inputs; ``.as_dict()`` is the CLI's ``spectrum --json`` object.
    """

    def __init__(self, r, o, p):
        n = r.n
        self.eigenvalues = np.array([complex(r.eig[j].re, r.eig[j].im) for j in range(n)], dtype=complex)
        self.residual = np.array([r.eig[j].residual for j in range(n)])
        self.drift = np.array([r.eig[j].drift for j in range(n)])
        self.err = np.array([r.eig[j].err for j in range(n)])
        self.checked = bool(r.checked)
        self.resolved = np.array([bool(r.eig[j].resolved) for j in range(n)]) if r.checked else None
        self.mode_index = np.array([r.eig[j].mode for j in range(n)], dtype=int)
        self.stable = None if r.stable < 0 else bool(r.stable)  # None: cannot tell (see tried)
        self.oscillatory = bool(r.oscillatory)
        self.neutral_modes = r.neutral_modes
        self.unresolved = r.unresolved
        self.solver = s(lib.gp_spectrum_solver_name(r.solver))
        self.method = s(lib.gp_spectrum_method_name(r.method))
        self.tol = r.tol
        self.tried = s(r.tried)
        gal = r.method == lib.GP_METHOD_GALERKIN
        self.basis = o.nbasis if gal else None
        self.basis_family = s(lib.gp_spectrum_basis_name(r.family)) if gal else None
        self.N = r.nbasis if gal else None
        self.dim = r.dim if gal else None
        self.drift_tol = o.drift_tol if gal else None
        self.roots_counted = None if gal else r.roots_counted
        arp = gal and r.solver == lib.GP_SOLVER_ARPACK
        self.arpack_sigma = r.sigma if arp else None
        self.arpack_nev = r.nev if arp else None
        self.arpack_nconv = r.arpack.nconv if arp else None
        self.arpack_iters = r.arpack.iters if arp else None
        self.eigenfunctions = None
        if r.ef_u_re != ffi.NULL:
            P = lib.GP_SPECTRUM_EF_POINTS

            def arr(ptr):
                return np.frombuffer(ffi.buffer(ptr, n * P * 8), dtype=np.float64).reshape(n, P).copy()

            self.eigenfunctions = {"X_over_L0": np.array([i / float(P - 1) for i in range(P)]),
                                   "du": arr(r.ef_u_re) + 1j * arr(r.ef_u_im),
                                   "drho": arr(r.ef_r_re) + 1j * arr(r.ef_r_im)}
        self.seconds = r.seconds
        self.inputs = inputs_dict(p)

    def as_dict(self):
        """The object ``growphase spectrum ... --json`` prints (with its `seconds`)."""

        def num_or_null(v):
            return _core._num(v) if math.isfinite(v) else None

        ev = []
        for j, mu in enumerate(self.eigenvalues):
            x = {"re": _core._num(mu.real), "im": _core._num(mu.imag), "residual": _core._num(self.residual[j]),
                 "drift": num_or_null(self.drift[j]), "err": num_or_null(self.err[j]),
                 "resolved": bool(self.resolved[j]) if self.checked else None,
                 "mode_index": int(self.mode_index[j]) if self.mode_index[j] > 0 else None}
            if self.eigenfunctions is not None:
                f = self.eigenfunctions
                x["eigenfunction"] = {"X_over_L0": [_core._num(v) for v in f["X_over_L0"]],
                                      "du_re": [_core._num(v) for v in f["du"][j].real],
                                      "du_im": [_core._num(v) for v in f["du"][j].imag],
                                      "drho_re": [_core._num(v) for v in f["drho"][j].real],
                                      "drho_im": [_core._num(v) for v in f["drho"][j].imag],
                                      "normalisation": "max |du| = 1, du real and positive there"}
            ev.append(x)
        b = {"inputs": dict(self.inputs), "eigenvalues": ev, "neutral_modes": self.neutral_modes,
             "stable": self.stable, "oscillatory": self.oscillatory, "unresolved": self.unresolved,
             "solver": self.solver, "method": self.method, "tol": _core._num(self.tol), "tried": self.tried}
        if self.method != "galerkin":
            b["basis"] = None
            b["roots_counted"] = self.roots_counted
        else:
            b.update(basis=self.basis, basis_family=self.basis_family, N=self.N, dim=self.dim,
                     drift_tol=_core._num(self.drift_tol))
            if self.solver == "arpack":
                b.update(arpack_sigma=_core._num(self.arpack_sigma), arpack_nev=self.arpack_nev,
                         arpack_nconv=self.arpack_nconv, arpack_iters=self.arpack_iters)
        b["seconds"] = self.seconds
        return _envelope("spectrum", b)

    def __repr__(self):
        return "SpectrumResult(method=%r, stable=%r, eigenvalues=%r)" % (self.method, self.stable, self.eigenvalues)


def _int_opt(who, name, v, lo, hi):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not lo <= v <= hi:
        raise InputError("%s: %s=%r must be an integer from %d to %d" % (who, name, v, lo, hi), "invalid-input")
    return int(v)


def _word_opt(who, name, v, parse, allowed):
    k = parse(v.encode()) if isinstance(v, str) else -1
    if k < 0:
        raise InputError("%s: %s=%r must be one of %s" % (who, name, v, allowed), "invalid-input")
    return k


def _pos_opt(who, name, v):
    try:
        x = float(v)
    except (TypeError, ValueError):
        x = float("nan")
    if isinstance(v, bool) or not (math.isfinite(x) and x > 0):
        raise InputError("%s: %s=%r must be a finite number > 0" % (who, name, v), "invalid-input")
    return x


def spectrum(params=None, *, modes=None, basis=None, solver="auto", family=None, drift_tol=None, check=True,
             tol=None, eigenfunctions=False, **kw):
    """Growth rates of the linearisation about the steady state (``growphase spectrum``).

    Parameters
    ----------
    **kw / params
        Model parameters with the CLI's names (sigma_b or zeta, E, eta, gamma, L0, kappa, D, rho_bc,
        the part parameters E_l ... L_r0), validated by the library.
    modes : int
        K least-stable eigenvalues (default 6, at most 64) (``--modes``).
    basis : int
        Galerkin basis size N, forced: no exact solver, no escalation (default: the least costly
        method that certifies `tol`) (``--basis``).
    solver : str
        "auto" (default), "dense", "arpack" or "exact" (``--solver``).
    family : str
        "cosine" or "poly", forced: no exact solver (default: poly where no exact relation exists)
        (``--family``).
    drift_tol : float
        A forced Galerkin eigenvalue is resolved when it moves by at most this between N and 2N
        (default 0: `tol` decides) (``--drift-tol``).
    check : bool
        Solve again at 2N for the drift (default True; ``--no-check`` is False).
    tol : float
        Target relative accuracy of every requested eigenvalue, in (0, 1) (default 1e-10) (``--tol``).
    eigenfunctions : bool
        Also return each eigenfunction (delta u, delta rho on a grid of X) (``--eigenfunctions``).

    Returns
    -------
    SpectrumResult

    Calls that may reach ARPACK (solver "auto" or "arpack") are serialised by a lock: ARPACK is not
    reentrant.

    Example
    -------
    >>> r = gp.spectrum(zeta=2, kappa=0.1, modes=4)
    >>> r.stable, r.oscillatory
    (False, True)
    >>> r.eigenvalues[0].real > 0
    True
    """
    o = ffi.new("gp_spectrum_opts *")
    lib.gp_spectrum_opts_defaults(o)
    if modes is not None:
        o.nmodes = _int_opt("spectrum", "modes", modes, 1, lib.GP_SPECTRUM_MODES_MAX)
    o.solver = _word_opt("spectrum", "solver", solver, lib.gp_spectrum_solver_parse, "dense, arpack, exact, auto")
    if o.solver == lib.GP_SOLVER_EXACT:
        for name, v in (("basis", basis), ("family", family), ("drift_tol", drift_tol)):
            if v is not None:
                raise InputError("spectrum: %s= is not allowed with solver='exact' (the exact solver has no basis)"
                                 % name, "invalid-input")
        if not check:
            raise InputError("spectrum: check=False is not allowed with solver='exact' (the exact solver has no "
                             "basis to double)", "invalid-input")
    if basis is not None:
        o.nbasis = _int_opt("spectrum", "basis", basis, 2, lib.GP_SPECTRUM_NBASIS_MAX)
        o.fixed_basis = 1
    if family is not None:
        o.basis = _word_opt("spectrum", "family", family, lib.gp_spectrum_basis_parse, "cosine, poly")
        o.fixed_family = 1
    if drift_tol is not None:
        o.drift_tol = _pos_opt("spectrum", "drift_tol", drift_tol)
    if tol is not None:
        o.tol = _pos_opt("spectrum", "tol", tol)
        if not o.tol < 1:
            raise InputError("spectrum: tol=%r must be a number in (0, 1)" % (tol,), "invalid-input")
    o.check = 1 if check else 0
    o.eigenfunctions = 1 if eigenfunctions else 0
    p = _core.new_params()
    allp = dict(params or {})
    allp.update(kw)
    _core.assign(p, allp)
    m = ffi.new("gp_model *")
    _core.check(lib.gp_model_from_params(p, m, 1, 0))
    if m.drive == lib.GP_DRIVE_ACTIVE:
        for name in ("kappa", "D", "rho_bc"):
            lib.gp_par(p, lib.gp_param_lookup(name.encode()))
    if o.nbasis < o.nmodes + 1:
        raise InputError("spectrum: basis N = %d must exceed modes K = %d" % (o.nbasis, o.nmodes), "invalid-input")
    r = ffi.new("gp_spectrum_result *")
    try:
        if o.solver in (lib.GP_SOLVER_DENSE, lib.GP_SOLVER_EXACT):
            st = lib.gp_spectrum_compute(m, o, r)
        else:
            with ARPACK_LOCK:
                st = lib.gp_spectrum_compute(m, o, r)
        _core.check(st)
        _note_unused(p, "spectrum")
        if r.unresolved:
            warnings.warn("%d of %d eigenvalues are not certified to tol = %g; they are flagged unresolved "
                          "(tried: %s)%s" % (r.unresolved, r.n, r.tol, s(r.tried),
                     "; a method was forced: without solver/family/basis, spectrum uses the exact relation where "
                     "one exists, else the poly family raised until it certifies"
                     if o.solver != lib.GP_SOLVER_AUTO or o.fixed_basis or o.fixed_family else ""), stacklevel=2)
        return SpectrumResult(r, o, p)
    finally:
        lib.gp_spectrum_result_free(r)


# ---- simulate ------------------------------------------------------------------


class _Snapshots:
    def __init__(self):
        self.rows = []
        self.error = None
        self.cap = 0
        self.buf = None

    def take(self, stepper, t):
        if stepper == ffi.NULL:  # a new mesh level of the accurate scheme: start again
            self.rows = []
            return
        st = ffi.new("gp_stepper_state *")
        check(lib.gp_stepper_get(stepper, st))
        n = st.nodes
        if n > self.cap:
            self.cap = 2 * n
            self.buf = [ffi.new("double[]", self.cap) for _ in range(4)]
        nn = ffi.new("int *")
        check(lib.gp_stepper_fields(stepper, self.buf[0], self.buf[1], self.buf[2], self.buf[3], nn))
        n = nn[0]
        arrs = [np.frombuffer(ffi.buffer(b, n * 8), dtype=np.float64).copy() for b in self.buf]
        self.rows.append((t, *arrs))


@ffi.def_extern()
def gpy_snapshot(stepper, t, user_data):
    snaps = ffi.from_handle(user_data)
    try:
        snaps.take(stepper, t)
        return 0
    except BaseException as e:  # stop the run; re-raised once gp_stepper_run returns
        snaps.error = e
        return 1


def _fields_arrays(rows):
    """The snapshots on the material grid of the first one, as src/cli/ncout.c writes them."""
    t0, x0, u0, v0, r0 = rows[0]
    X = x0 - u0
    nX = X.size
    out = {k: np.empty((len(rows), nX)) for k in ("x", "u", "v", "rho", "lambda")}
    has_rho = not math.isnan(r0[0])
    tt, L, dLdt = np.empty(len(rows)), np.empty(len(rows)), np.empty(len(rows))
    for k, (t, x, u, v, rho) in enumerate(rows):
        Xs = x - u
        same = Xs.size == nX and np.array_equal(Xs, X)
        if not same:  # interp() of src/cli/ncout.c, operation for operation
            n = Xs.size
            j = np.clip(np.searchsorted(Xs, X, side="left") - 1, 0, n - 2)
            h = Xs[j + 1] - Xs[j]
            sx = np.clip(np.where(h > 0, (X - Xs[j]) / np.where(h > 0, h, 1), 0.0), 0.0, 1.0)
        for name, f in (("x", x), ("u", u), ("v", v), ("rho", rho)):
            out[name][k] = f if same else f[j] + sx * (f[j + 1] - f[j])
        h = np.diff(Xs)
        lam_e = np.where(h > 0, np.diff(x) / np.where(h > 0, h, 1), np.nan)
        n = Xs.size
        e = np.clip(np.searchsorted(Xs, X, side="left") - 1, 0, n - 2)
        tolX = 1e-12 * (np.abs(X) + 1)
        at_l = np.abs(X - Xs[e]) <= tolX
        at_r = ~at_l & (np.abs(X - Xs[e + 1]) <= tolX)
        lam = lam_e[e].copy()
        il = at_l & (e > 0)
        lam[il] = 0.5 * (lam_e[e[il] - 1] + lam_e[e[il]])
        ir = at_r & (e + 1 < n - 1)
        lam[ir] = 0.5 * (lam_e[e[ir]] + lam_e[e[ir] + 1])
        out["lambda"][k] = lam
        tt[k], L[k], dLdt[k] = t, x[-1] - x[0], v[-1] - v[0]
    if not has_rho:
        del out["rho"]
    return tt, X, out, L, dLdt


_FIELD_META = {"x": ("current position", "ell"), "u": ("displacement x - X", "ell"),
               "v": ("velocity dx/dt at fixed X", "ell/tau"), "rho": ("cell density", "rho0"),
               "lambda": ("stretch dx/dX", "1")}


def _fields_dataset(rows, attrs):
    tt, X, out, L, dLdt = _fields_arrays(rows)
    try:
        import xarray as xr
    except ImportError:
        d = dict(out, time=tt, X=X, L=L, dLdt=dLdt)
        d["attrs"] = attrs
        return d
    dv = {k: (("time", "X"), a, {"long_name": _FIELD_META[k][0], "units": _FIELD_META[k][1]}) for k, a in out.items()}
    dv["L"] = (("time",), L, {"long_name": "tissue length x_r - x_l", "units": "ell"})
    dv["dLdt"] = (("time",), dLdt, {"long_name": "rate of change of the length v_r - v_l", "units": "ell/tau"})
    coords = {"time": ("time", tt, {"standard_name": "time", "units": "tau", "axis": "T"}),
              "X": ("X", X, {"long_name": "material coordinate (initial position)", "units": "ell", "axis": "X"})}
    return xr.Dataset(dv, coords=coords, attrs=attrs)


class SimulateResult(Result):
    """A time-stepper run: arrays t, L, dLdt (L_l, L_r for two parts; L_err for the accurate scheme), the
    summary outputs as attributes (regime, evidence, L_final, relaxation_rate, relaxation_rate_slowest,
    growth_rate, oscillation_period, L_star, ... exactly the outputs of ``growphase simulate --json``,
    assembled by the same library function, gp_simulate_result), `inputs`, `method`, `reason` (the
    verdict's reason, with its numbers), `assumptions`, `errors`, `fields` (an xarray.Dataset with dims
    time and X, when asked for and xarray is installed; else a dict of numpy arrays) and ``as_dict()``
    (the CLI's ``--json`` object)."""

    def __repr__(self):
        return "SimulateResult(regime=%r, t_end=%r, L_final=%r)" % (
            self.outputs.get("regime"), self.outputs.get("t_end"), self.outputs.get("L_final"))


def _arr(ptr, n):
    return np.frombuffer(ffi.buffer(ptr, n * 8), dtype=np.float64).copy()


def _iarr(ptr, n):
    return np.frombuffer(ffi.buffer(ptr, n * ffi.sizeof("int")), dtype=np.intc).astype(int)


def simulate(scene=None, params=None, *, t_end=None, scheme="paper", dt=None, dx=None, tol=None, every=None,
             integrator="auto", force=False, fields=False, progress=None, **kw):
    """Integrate the full nonlinear model in time (``growphase simulate``).

    Parameters
    ----------
    scene : str, path or Scene, optional
        Starting parameters (and t_end) from a scene (`gp.scene`); keywords override them.
    **kw / params
        Model parameters with the CLI's names (sigma_b or zeta, E, eta, gamma, L0, kappa, D, rho_bc,
        part parameters), validated by the library.
    t_end : float
        End time (> 0); default the scene's [questions] t_end (``--t-end``).
    scheme : str
        "paper" (forward Euler, the paper's dt and dx; default) or "accurate" (adaptive in time, the mesh
        halved until the estimated error of L meets tol) (``--scheme``).
    dt, dx, tol, every : float, optional
        Time step (paper), largest element length, target error of L (accurate; default 1e-6 L0),
        output interval (default t_end/1000) (``--dt --dx --tol --every``).
    integrator : str
        Accurate scheme: "auto" (ark4), "ark4", "rk8pd" or "arkode" (SUNDIALS ARKStep, when built with it;
        ``--integrator``).
    force : bool
        Run even beyond the forward-Euler stability limit (``--force``).
    fields : bool
        Also return the fields x, u, v, rho, lambda at every output time on the material grid
        (``--fields FILE.nc``): `.fields` is an xarray.Dataset (dims time, X).  As in the CLI, asking for
        fields makes the accurate scheme end a step at every output time instead of interpolating, so
        its numbers differ slightly from a run without fields.
    progress : callable, optional
        Called with a `growphase.Progress` (stage, level, t, t_end, fraction, dx, nodes) at every output
        time of every mesh level, on the calling thread; returning True cancels (`growphase.Cancelled`), and
        an exception it raises stops the run and is raised again.

    Returns
    -------
    SimulateResult

    Raises
    ------
    InputError, NumericalError (a blow-up: GP_EUNSTABLE with the last good time)

    Ctrl-C: with fields=True the run stops at the next output time and KeyboardInterrupt is raised; without
    fields the C call returns only when the run ends.

    The summary outputs are the library's (gp_simulate_result, the function behind the CLI's summary):
    the verdict of gp_stepper_classify against the model's references (gp_trajectory_expect).

    Example
    -------
    >>> r = gp.simulate(sigma_b=0.5, t_end=20)
    >>> r.t[-1], round(r.L[-1], 3) > 10
    (20.0, True)
    >>> r = gp.simulate("S1", t_end=10, fields=True)
    >>> r.fields.rho.dims
    ('time', 'X')
    """
    sc = _core.as_scene(scene)
    p = sc.c_params() if sc is not None else _core.new_params()
    allp = dict(params or {})
    allp.update(kw)
    _core.assign(p, allp)
    o = ffi.new("gp_stepper_opts *")
    lib.gp_stepper_opts_init(o)
    if t_end is not None:
        o.t_end = _pos_opt("simulate", "t_end", t_end)
    elif sc is not None and sc.t_end is not None:
        o.t_end = sc.t_end
    else:
        raise InputError("simulate: give t_end (the end time, > 0)%s"
                         % ("; the scene gives no [questions] t_end" if sc is not None else ""), "invalid-input")
    for name, v in (("dt", dt), ("dx", dx), ("tol", tol), ("every", every)):
        if v is not None:
            setattr(o, name, _pos_opt("simulate", name, v))
    if scheme not in ("paper", "accurate"):
        raise InputError("simulate: scheme=%r: one of paper, accurate" % (scheme,), "invalid-input")
    o.scheme = lib.GP_SCHEME_ACCURATE if scheme == "accurate" else lib.GP_SCHEME_PAPER
    o.integrator = _word_opt("simulate", "integrator", integrator, lib.gp_integrator_parse, "auto, rk8pd, ark4, arkode")
    o.force = 1 if force else 0
    m = ffi.new("gp_model *")
    check(lib.gp_model_from_params(p, m, 1, 0))
    if m.d != 1:
        raise InputError("simulate: the time-stepper is one-dimensional; d = %d is not supported" % m.d,
                         "invalid-input")
    if m.drive == lib.GP_DRIVE_ACTIVE:
        lib.gp_par(p, lib.gp_param_lookup(b"kappa"))
        lib.gp_par(p, lib.gp_param_lookup(b"D"))
        if m.D > 0:
            lib.gp_par(p, lib.gp_param_lookup(b"rho_bc"))
    tr = ffi.new("gp_stepper_traj *")
    lib.gp_stepper_traj_init(tr)
    snaps = _Snapshots() if fields else None
    hook = _Hook(progress, "simulate")
    o.progress = hook.c
    try:
        if fields:
            h = ffi.new_handle(snaps)
            st = lib.gp_stepper_run(m, o, tr, lib.gpy_snapshot, h)
        else:
            st = lib.gp_stepper_run(m, o, tr, ffi.NULL, ffi.NULL)
        o.progress = ffi.NULL
        hook.raise_pending()
        if snaps is not None and snaps.error is not None:
            lib.gp_clear_error()
            raise snaps.error
        check(st)
        ex = ffi.new("gp_stepper_expect *")
        check(lib.gp_trajectory_expect(m, ex))
        sm = ffi.new("gp_stepper_summary *")
        check(lib.gp_stepper_classify(tr, ex, sm))
        res = _simulate_result(sc, scene, p, m, o, tr, sm, ex)
    finally:
        lib.gp_stepper_traj_free(tr)
    if fields:
        acc = o.scheme == lib.GP_SCHEME_ACCURATE
        attrs = {"Conventions": "CF-1.8", "title": "growphase simulate: field snapshots", "source": "growphase",
                 "growphase_version": _core.version()}
        if sc is not None:
            attrs["scene"] = sc.name or str(scene)
        attrs["scheme"] = "accurate" if acc else "paper"
        if acc:
            attrs["integrator"] = res.outputs["integrator"]
            attrs["tolerance"] = res.outputs["tol"]
        else:
            attrs["dt"] = res.outputs["dt"]
        attrs["dx"] = res.outputs["dx"]
        for k, v in res.inputs.items():
            attrs["param_" + k] = v if isinstance(v, str) else float(v)
        if acc:
            attrs["L_error_estimate"] = res.outputs["L_err_max"]
        res.fields = _fields_dataset(snaps.rows, attrs) if snaps.rows else None
    else:
        res.fields = None
    _note_unused(p, "simulate", set(sc.params) if sc is not None else None)
    return res


def _simulate_result(sc, scene, p, m, o, tr, sm, ex):
    n = tr.n
    two = m.nparts == 2
    accurate = o.scheme == lib.GP_SCHEME_ACCURATE
    r = ffi.new("gp_result *")
    lib.gp_result_init(r, b"simulate")
    try:
        name = ffi.NULL if sc is None else (sc.name or str(scene)).encode()
        check(lib.gp_simulate_result(r, m, o, tr, sm, ex, name))
        R = SimulateResult("simulate", r, p)
    finally:
        lib.gp_result_clear(r)
    R.t, R.L, R.dLdt = _arr(tr.t, n), _arr(tr.L, n), _arr(tr.dLdt, n)
    R.L_l = _arr(tr.L_l, n) if two else None
    R.L_r = _arr(tr.L_r, n) if two else None
    R.L_err = _arr(tr.L_err, n) if accurate else None
    return R


# ---- scaling, track --------------------------------------------------------------


def scaling(params=None, *, eps=(0.5, 1e-8, 31), solver="all", basis=None, family="cosine", check=True, **kw):
    """The slowest rate mu_1 as eps = 1 - s/E_c -> 0 (``growphase scaling``), imposed stress.

    Parameters
    ----------
    **kw / params
        Material parameters (E, eta, gamma, L0, or the part parameters); sigma_b is replaced at each eps.
    eps : (FROM, TO, COUNT)
        Log-spaced grid, 1 >= FROM > TO > 0, COUNT from 2 to 10000 (``--eps FROM:TO:COUNT``).
    solver : str
        "all" (default), "dense" (inverted and direct), "arpack" or "exact" (the exact rate always runs).
    basis : int, family : str, check : bool
        Galerkin basis size (default 64), "cosine" or "poly", the 2N drift in the error estimate.

    Returns
    -------
    dict
        coefficient (mu_1 ~ -coefficient eps^3), eps_c, critical, eps, asymptote, exponent_analytic,
        naive_rel_err (arrays), and per solver ("dense", "dense_direct", "arpack", "exact") a dict of arrays
        mu1, est_rel_err, rel_err, exponent (NaN where not run) and its limits.

    Serialised by the ARPACK lock.

    Example
    -------
    >>> r = gp.scaling(eps=(0.5, 1e-4, 5), solver="exact")
    >>> abs(r["exact"]["exponent"][-1] - 3) < 1e-3
    True
    """
    o = ffi.new("gp_scaling_opts *")
    lib.gp_scaling_opts_defaults(o)
    try:
        frm, to, count = eps
        frm, to = float(frm), float(to)
        ok = isinstance(count, (int, np.integer)) and 2 <= count <= 10000 and 0 < to < frm <= 1
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise InputError("scaling: eps=%r must be (FROM, TO, COUNT) with 1 >= FROM > TO > 0 and COUNT an integer "
                         "from 2 to 10000" % (eps,), "invalid-input")
    if basis is not None:
        o.nbasis = _int_opt("scaling", "basis", basis, 3, lib.GP_SPECTRUM_NBASIS_MAX // 2)
    o.basis = _word_opt("scaling", "family", family, lib.gp_spectrum_basis_parse, "cosine, poly")
    o.check = 1 if check else 0
    bits = {"all": (1 << lib.GP_SCALING_NSOLVERS) - 1,
            "dense": (1 << lib.GP_SCALING_DENSE) | (1 << lib.GP_SCALING_DENSE_DIRECT),
            "arpack": 1 << lib.GP_SCALING_ARPACK, "exact": 0}
    if solver not in bits:
        raise InputError("scaling: solver=%r must be one of dense, arpack, exact, all" % (solver,), "invalid-input")
    o.solvers = bits[solver]
    p = _core.new_params()
    allp = dict(params or {})
    allp.update(kw)
    _core.assign(p, allp)
    if p.given[lib.gp_param_lookup(b"zeta")]:
        raise InputError("scaling: the threshold scaling is for the imposed-stress model; zeta (active model) is "
                         "not supported: give the materials (E, eta, gamma, L0 or the part parameters)",
                         "invalid-input")
    if not p.given[lib.gp_param_lookup(b"sigma_b")]:
        lib.gp_params_set_value(p, lib.gp_param_lookup(b"sigma_b"), 0.0)
    m = ffi.new("gp_model *")
    _core.check(lib.gp_model_from_params(p, m, 1, 0))
    n = int(count)
    e = ffi.new("double[]", n)
    for i in range(n):  # the CLI's grid, point for point
        e[i] = frm if i == 0 else to if i == n - 1 else math.exp(math.log(frm) + (math.log(to) - math.log(frm)) * i / (n - 1))
    pts = ffi.new("gp_scaling_point[]", n)
    sm = ffi.new("gp_scaling_summary *")
    with ARPACK_LOCK:
        _core.check(lib.gp_spectrum_scaling(m, e, n, o, pts, sm))
    crit = ("the tissue" if m.nparts == 1 else ["left part", "right part", "both parts"][sm.critical])
    out = {"parts": m.nparts, "critical": crit, "coefficient": sm.coefficient, "eps_c": sm.eps_c,
           "basis": o.nbasis, "basis_family": s(lib.gp_spectrum_basis_name(o.basis)),
           "eps": np.array([pts[i].eps for i in range(n)]),
           "asymptote": np.array([pts[i].asymptote for i in range(n)]),
           "exponent_analytic": np.array([pts[i].exponent_analytic for i in range(n)]),
           "naive_rel_err": np.array([pts[i].naive_err for i in range(n)])}
    for k in range(lib.GP_SCALING_NSOLVERS):
        name = s(lib.gp_scaling_solver_name(k))
        out[name] = {"mu1": np.array([pts[i].mu[k] for i in range(n)]),
                     "est_rel_err": np.array([pts[i].est[k] for i in range(n)]),
                     "rel_err": np.array([pts[i].err[k] for i in range(n)]),
                     "exponent": np.array([pts[i].exponent[k] for i in range(n)]),
                     "claimed_1e-8_down_to": sm.claimed[k][0], "lost_1e-8_at": sm.lost[k][0],
                     "claimed_1e-3_down_to": sm.claimed[k][1], "lost_1e-3_at": sm.lost[k][1]}
    return out


def _grid(who, spec):
    """(FROM, TO, COUNT) or (FROM, TO, COUNT, "log") as the CLI's --vary NAME=FROM:TO:COUNT[:log]."""
    try:
        frm, to, count = float(spec[0]), float(spec[1]), spec[2]
        log = len(spec) == 4 and spec[3] == "log"
        ok = (len(spec) == 3 or log) and isinstance(count, (int, np.integer)) and count >= 1 and \
            math.isfinite(frm) and math.isfinite(to) and (not log or (frm > 0 and to > 0))
    except (TypeError, ValueError, IndexError):
        ok = False
    if not ok:
        raise InputError("%s: %r must be (FROM, TO, COUNT) or (FROM, TO, COUNT, 'log') with finite numbers, "
                         "COUNT >= 1 and FROM, TO > 0 on a log axis" % (who, spec), "invalid-input")
    return frm, to, int(count), log


def track(params=None, *, vary, modes=None, basis=None, family="cosine", xtol=None, **kw):
    """Follow the least-stable eigenvalues along a parameter (``growphase track``): dense solves with
    eigenvector matching, merges (onset of oscillation) and zero crossings located by Brent.

    Parameters
    ----------
    vary : dict
        One parameter and its grid: ``{"kappa": (1, 0.01, 30, "log")}`` (``--vary NAME=FROM:TO:COUNT[:log]``).
    modes, basis, family, xtol
        K tracked modes (default 6), basis N (default 48), "cosine"/"poly", parameter tolerance.
    **kw / params
        The other parameters.

    Returns
    -------
    dict
        parameter, values (array), eigenvalues (complex array nsteps x K'), overlap (nsteps x K'),
        where K' >= K: the K modes asked for plus the columns the library's events added;
        mode_index (int array nsteps x K': the mode index n of each tracked eigenvalue's eigenfunction, 0
        where not determined; the CLI's JSON has null there); over the whole resolved spectrum at each step
        unstable (int array: eigenvalues with re > 0), complex_pairs (int masked array: masked where the
        pairs were not followed, the JSON's null) and stable (bool array, unstable == 0); with the neumann
        dispersion relation also complex_pairs_near (int masked array: the pairs in the box about the real
        roots' accumulation point mu* that complex_pairs leaves out, counted at each value, their merges not
        located; masked where unknown), pairs_edge_crossings (pieces where a complex root crossed that box's
        edge, moving a pair between the two counts with no merge), pairs_complete (bool) and, when False, pairs_stop (the value from which
        the pairs are not followed) and pairs_stop_reason; events (list of dicts: type "merge"/"crossing", the parameter's name: its located
        value, bracket, mode (1-based column; None where the event's root joined no column), mu, to_complex, mode_index (None if not determined),
        frequency (|im| there), found_by ("whole-spectrum count" or "tracked mode"), located (False: the
        count changed because an eigenvalue's resolution changed at this basis, not a change of stability;
        raise basis)) - the members of ``growphase track --json``.

    Example
    -------
    >>> r = gp.track(zeta=2, vary={"kappa": (1, 0.05, 12, "log")}, modes=4)
    >>> r["eigenvalues"].shape[0], r["eigenvalues"].shape[1] >= 4
    (12, True)
    """
    if not isinstance(vary, dict) or len(vary) != 1:
        raise InputError("track: vary must be one {name: (FROM, TO, COUNT[, 'log'])}", "invalid-input")
    (name, spec), = vary.items()
    pid = lib.gp_param_lookup(name.encode())
    if pid < 0:
        raise InputError("track: vary: unknown parameter %s" % name, "invalid-input")
    frm, to, count, log = _grid("track", spec)
    if count < 2 or not frm != to:
        raise InputError("track: vary %s: COUNT must be at least 2 and FROM != TO" % name, "invalid-input")
    o = ffi.new("gp_track_opts *")
    lib.gp_track_opts_defaults(o)
    if modes is not None:
        o.nmodes = _int_opt("track", "modes", modes, 1, lib.GP_SPECTRUM_MODES_MAX)
    if basis is not None:
        o.nbasis = _int_opt("track", "basis", basis, 2, 2000)
    o.basis = _word_opt("track", "family", family, lib.gp_spectrum_basis_parse, "cosine, poly")
    o.fixed = 1 if basis is not None or family != "cosine" else 0  # as the CLI: a basis given forces the pencil
    if xtol is not None:
        o.xtol = float(xtol)
        if not 0 < o.xtol < 1e-2:
            raise InputError("track: xtol=%r must be a number in (0, 0.01)" % (xtol,), "invalid-input")
    p = _core.new_params()
    allp = dict(params or {})
    allp.update(kw)
    _core.assign(p, allp)
    v = ffi.new("double[]", count)
    for i in range(count):
        f = i / (count - 1)
        v[i] = (frm if i == 0 else to if i == count - 1 else
                math.exp(math.log(frm) + (math.log(to) - math.log(frm)) * f) if log else frm * (1 - f) + to * f)
    r = ffi.new("gp_track_result *")
    check(lib.gp_spectrum_track(p, pid, v, count, o, r))
    try:
        ns, K = r.nsteps, r.K
        re, im = _arr(r.re, ns * K).reshape(ns, K), _arr(r.im, ns * K).reshape(ns, K)
        ev = []
        for q in range(r.nevents):
            e = r.ev[q]
            ev.append({"type": "merge" if e.type == lib.GP_TRACK_MERGE else "crossing", name: e.param,
                       "bracket": e.bracket, "mode": e.mode + 1 if e.mode >= 0 else None, "mu": complex(e.re, e.im),
                       "to_complex": bool(e.to_complex), "mode_index": e.mode_index if e.mode_index > 0 else None,
                       "frequency": e.freq, "found_by": "whole-spectrum count" if e.counted else "tracked mode",
                       "located": bool(e.located)})
        unstable = _iarr(r.unstable, ns)
        pairs = _iarr(r.pairs, ns)
        out = {"parameter": name, "values": _arr(r.param, ns), "eigenvalues": re + 1j * im,
               "overlap": _arr(r.overlap, ns * K).reshape(ns, K),
               "mode_index": _iarr(r.mode_index, ns * K).reshape(ns, K), "unstable": unstable,
               # masked where the pairs were not followed (the JSON's null): never a count of -1
               "complex_pairs": np.ma.masked_array(pairs, mask=pairs < 0), "stable": unstable == 0, "events": ev}
        if r.method == lib.GP_METHOD_DISPERSION:
            near = _iarr(r.pairs_near, ns)
            out["complex_pairs_near"] = np.ma.masked_array(near, mask=near < 0)
            out["pairs_edge_crossings"] = r.pairs_edge
            out["pairs_complete"] = math.isnan(r.pairs_stop)
            if not out["pairs_complete"]:
                out["pairs_stop"] = r.pairs_stop
                out["pairs_stop_reason"] = ffi.string(r.pairs_why).decode()
        return out
    finally:
        lib.gp_track_result_free(r)


# ---- run, sweep, validate -----------------------------------------------------------


def run(scene, params=None, *, scheme="paper", t_end=None, quick=False, progress=None, **kw):
    """Answer every question of a scene with the least model that can (``growphase run SCENE``).

    Parameters
    ----------
    scene : str, path or Scene
    scheme : str
        "paper" (default) or "accurate" for the time-stepper answers.
    t_end : float, optional
        Overrides the scene's time horizon.
    quick : bool
        Shorter runs (``--quick``).
    progress : callable, optional
        Called with a `growphase.Progress` at every output time of the time-stepper runs (as in
        `simulate`); returning True cancels (`growphase.Cancelled`), an exception it raises is raised again.
    **kw / params
        Parameter overrides.

    Returns
    -------
    list of dict
        One per question: question, value (None for a word), err, text, method, reason, closed (the
        closed form beside a time-stepper answer, or None), note, seconds, status ("ok" or the failure).

    Serialised by the ARPACK lock (spectrum answers may call ARPACK).

    Example
    -------
    >>> [a["question"] for a in gp.run("imposed-determinate", quick=True)][:3]
    ['regime', 'steady_size', 'relaxation_rate']
    """
    sc = _core.scene(scene, **dict(params or {}, **kw))
    o = ffi.new("gp_answer_opts *")
    lib.gp_answer_opts_init(o)
    if scheme not in ("paper", "accurate"):
        raise InputError("run: scheme=%r must be paper or accurate" % (scheme,), "invalid-input")
    o.scheme = 1 if scheme == "accurate" else 0
    if t_end is not None:
        o.t_end = _pos_opt("run", "t_end", t_end)
    o.quick = 1 if quick else 0
    if sc._c.questions == 0:
        sc._c.questions = 1 << 5  # GP_Q_TRAJECTORY, as the CLI does
    ans = ffi.new("gp_answer[]", lib.GP_SCENE_MAX_ANSWERS)
    n = ffi.new("int *")
    hook = _Hook(progress, "run")
    o.progress = hook.c
    with ARPACK_LOCK:
        st = lib.gp_scene_answer(sc._c, o, ans, n)
    hook.raise_pending()  # a cancelled run leaves its answer "interrupted": the whole call is cancelled
    check(st)
    out = []
    for i in range(n[0]):
        a = ans[i]
        fin = lambda x: None if math.isnan(x) else x  # noqa: E731
        out.append({"question": s(a.question), "value": fin(a.value), "err": fin(a.err), "text": s(a.text),
                    "method": s(a.method), "reason": s(a.reason), "closed": fin(a.closed), "note": s(a.note),
                    "seconds": a.seconds, "status": s(lib.gp_status_name(a.status))})
    return out


def _axis_values(frm, to, n, log):
    """The CLI's sweep grid (src/cli/cmd_sweep.c axis_value), value for value."""
    out = []
    for k in range(n):
        if n == 1 or k == 0:
            out.append(frm)
        elif k == n - 1:
            out.append(to)
        elif log:
            f = k / (n - 1)
            out.append(float("%.15g" % math.exp(math.log(frm) + (math.log(to) - math.log(frm)) * f)))
        else:
            out.append((frm * (n - 1 - k) + to * k) / (n - 1))
    return out


def sweep(scene, *, vary, quantity, jobs=1, table="auto", params=None, progress=None, **kw):
    """Evaluate an `eval` quantity over a grid of one or two parameters (``growphase sweep``).

    Parameters
    ----------
    scene : str, path or Scene
        The starting parameters.
    vary : dict
        One or two ``{name: (FROM, TO, COUNT[, "log"])}`` axes (``--vary``); the first is the outer loop.
    quantity : str
        Any `eval` quantity ("two_part", "spectrum", "simulation", ...).
    jobs : int
        Threads (concurrent.futures; default 1).  Quantities flagged serial (ARPACK) hold the lock.
    table : str
        "auto" (a pandas DataFrame when pandas is installed, else a dict), "dict" or "pandas".
    progress : callable, optional
        Called with a `growphase.Progress` (stage "sweep", done, total, fraction) after each point, in grid
        order, on the calling thread; returning True cancels (`growphase.Cancelled`; the points not started
        are not run), an exception it raises is raised again.
    **kw / params
        Parameter overrides.

    Returns
    -------
    dict of numpy arrays (or pandas.DataFrame)
        Columns: the varied parameters, status ("ok"/"failed"), every non-array output of the quantity
        (NaN or None where a point failed), message (the failure's "status: message", else "").
        Rows in grid order, as the CLI's CSV.

    The grid and the row assembly mirror src/cli/cmd_sweep.c (resumable files, MPI and netCDF output are
    the CLI's; the lead is moving the sweep logic into the library).

    Example
    -------
    >>> t = gp.sweep("imposed-determinate", vary={"sigma_b": (0.1, 0.5, 5)}, quantity="steady", table="dict")
    >>> list(t["length_ratio"].round(6))
    [1.111111, 1.25, 1.428571, 1.666667, 2.0]
    """
    sc = _core.scene(scene, **dict(params or {}, **kw))
    q = _quantity(quantity)
    if not isinstance(vary, dict) or not 1 <= len(vary) <= 2:
        raise InputError("sweep: vary must be one or two {name: (FROM, TO, COUNT[, 'log'])}", "invalid-input")
    axes = []
    for name, spec in vary.items():
        pid = lib.gp_param_lookup(name.encode())
        if pid < 0:
            raise InputError("sweep: vary: unknown parameter '%s'" % name, "invalid-input")
        frm, to, count, log = _grid("sweep", spec)
        axes.append((name, pid, _axis_values(frm, to, count, log)))
    jobs = _int_opt("sweep", "jobs", jobs, 1, 1024)
    base = sc.c_params()
    points = [(a,) for a in axes[0][2]] if len(axes) == 1 else [(a, b) for a in axes[0][2] for b in axes[1][2]]

    def point(vals):
        p = _core.params_copy(base)
        try:
            for (name, pid, _), v in zip(axes, vals):
                check(lib.gp_params_set_value(p, pid, v))
            return _eval_c(q, p), None
        except (InputError, NumericalError) as e:
            return None, "%s: %s" % (e.status, e)

    hook = _Hook(progress, "sweep")
    total = len(points)

    def tick(k):
        hook.report(stage="sweep", done=k, total=total, fraction=k / total)

    if jobs == 1:
        res = []
        for v in points:
            res.append(point(v))
            tick(len(res))
    else:
        from concurrent.futures import ThreadPoolExecutor

        ex = ThreadPoolExecutor(jobs)
        try:
            futs = [ex.submit(point, v) for v in points]
            res = []
            for f in futs:
                res.append(f.result())
                tick(len(res))
        finally:  # on a cancellation or an exception of the callback: the points not started are dropped
            ex.shutdown(wait=True, cancel_futures=True)
    cols = []
    for r, _ in res:
        if r is not None:
            cols = [k for k, v in r.outputs.items() if not isinstance(v, np.ndarray)]
            break
    t = {name: np.array([v[i] for v in points]) for i, (name, _, _) in enumerate(axes)}
    t["status"] = np.array(["ok" if r is not None else "failed" for r, _ in res])
    for c in cols:
        vals = [r.outputs.get(c) if r is not None else None for r, _ in res]
        if all(isinstance(v, float) or v is None for v in vals):
            t[c] = np.array([np.nan if v is None else v for v in vals])
        else:
            t[c] = np.array(vals, dtype=object)
    t["message"] = np.array([m or "" for _, m in res])
    if table == "dict":
        return t
    try:
        import pandas as pd
    except ImportError:
        if table == "pandas":
            raise
        return t
    return pd.DataFrame(t)


class ValidationResult:
    """The claims of `validate`, each a dict (claim, expected, observed, relative_difference, tolerance,
    comparison_error, verdict, verdict_code, how), `valid` (no claim fails), `verdict` (HOLDS, FAILS or
    CANNOT_TELL), `rows`, `scene`, `trajectory`; ``.as_dict()`` is the CLI's ``validate --json`` object."""

    def __init__(self, v, scene, trajectory):
        words = {lib.GP_VERDICT_HOLDS: "holds", lib.GP_VERDICT_FAILS: "FAILS",
                 lib.GP_VERDICT_CANNOT_TELL: "cannot tell"}

        def num_or_null(x):
            return x if math.isfinite(x) else None

        self.scene = scene
        self.trajectory = trajectory
        self.rows = int(v.rows)
        self.t_first, self.t_last = v.t_first, v.t_last
        self.claims = []
        for i in range(v.n):
            c = v.check[i]
            self.claims.append({"claim": s(c.name), "expected": num_or_null(c.expected),
                                "observed": num_or_null(c.observed), "relative_difference": num_or_null(c.difference),
                                "tolerance": c.tolerance, "comparison_error": num_or_null(c.error),
                                "verdict": words.get(c.verdict, "info"),
                                "verdict_code": s(lib.gp_verdict_name(c.verdict)), "how": s(c.reason)})
        self.valid = v.fails == 0
        self.fails, self.untold = v.fails, v.untold
        self.verdict = s(lib.gp_verdict_name(v.verdict))

    def as_dict(self):
        """The object ``growphase validate SCENE --trajectory FILE --json`` prints."""
        claims = [{k: (_core._num(x) if isinstance(x, float) else x) for k, x in c.items()} for c in self.claims]
        return _envelope("validate", {"scene": self.scene, "trajectory": self.trajectory, "rows": self.rows,
                                      "claims": claims, "valid": self.valid, "verdict": self.verdict})

    def __repr__(self):
        return "ValidationResult(verdict=%r, valid=%r, claims=%d)" % (self.verdict, self.valid, len(self.claims))


def validate(t, L, scene, *, L_l=None, L_r=None, dLdt=None, trajectory=None, progress=None):
    """Check another solver's trajectory against a scene, claim by claim (``growphase validate``).

    The claims (trajectory against growphase's accurate time-stepper, steady size, approach rate, growth
    rate, fractions, each with its tolerance and verdict) are the library's (gp_validate_trajectory), the
    same as the CLI's.

    Parameters
    ----------
    t, L : array_like
        Times (increasing, at least 3) and lengths (> 0); L_l, L_r the part lengths of a two-part scene;
        dLdt optional (default: finite differences, second order inside, as the CLI does).
    scene : str, path or Scene
    trajectory : str, optional
        The name reported as "trajectory" in as_dict() (the CLI reports the CSV path).
    progress : callable, optional
        Called with a `growphase.Progress` at every output time of growphase's own run (the accurate scheme,
        level by level); returning True cancels (`growphase.Cancelled`), an exception it raises is raised again.

    Returns
    -------
    ValidationResult (its `valid` is False when a claim fails; the CLI then exits 1)

    Example
    -------
    >>> s = gp.simulate("imposed-determinate", t_end=20)
    >>> v = gp.validate(s.t, s.L, "imposed-determinate")
    >>> v.valid
    True
    """
    sc = _core.as_scene(scene)
    cols = {"t": t, "L": L, "dLdt": dLdt, "L_l": L_l, "L_r": L_r}
    arr = {}
    for k, x in cols.items():
        if x is None:
            continue
        try:
            a = np.asarray(x, dtype=np.float64).ravel()
        except (TypeError, ValueError):
            raise InputError("validate: %s must be an array of numbers" % k, "invalid-input") from None
        if not np.all(np.isfinite(a)):
            raise InputError("validate: %s must hold finite numbers" % k, "invalid-input")
        arr[k] = a
    n = arr["t"].size
    for k, a in arr.items():
        if a.size != n:
            raise InputError("validate: %s has %d values, t has %d" % (k, a.size, n), "invalid-input")
    if n < 3:
        raise InputError("validate: a trajectory needs at least 3 rows (has %d)" % n, "invalid-input")
    if not np.all(np.diff(arr["t"]) > 0):
        raise InputError("validate: times must increase", "invalid-input")
    if not np.all(arr["L"] > 0):
        raise InputError("validate: L must be > 0", "invalid-input")
    if (L_l is None) != (L_r is None):
        raise InputError("validate: give both L_l and L_r, or neither", "invalid-input")
    if "dLdt" not in arr:  # as the CLI: second-order differences inside, first order at the ends
        tt, LL = arr["t"], arr["L"]
        i = np.arange(n)
        a, b = np.maximum(i - 1, 0), np.minimum(i + 1, n - 1)
        arr["dLdt"] = (LL[b] - LL[a]) / (tt[b] - tt[a])
    nan = np.full(n, np.nan)
    keep = {k: ffi.new("double[]", arr.get(k, nan).tolist()) for k in ("t", "L", "dLdt", "L_l", "L_r")}
    keep["L_err"] = ffi.new("double[]", nan.tolist())
    tr = ffi.new("gp_stepper_traj *")
    lib.gp_stepper_traj_init(tr)
    tr.n = n
    tr.t, tr.L, tr.dLdt, tr.L_l, tr.L_r, tr.L_err = (keep[k] for k in ("t", "L", "dLdt", "L_l", "L_r", "L_err"))
    v = ffi.new("gp_validation *")
    hook = _Hook(progress, "validate")
    st = lib.gp_validate_trajectory_progress(sc._c, tr, hook.c, v)
    hook.raise_pending()
    if st == lib.GP_EINVAL and L_l is None:
        lib.gp_clear_error()
        raise InputError("validate: scene %s is a two-part tissue: give L_l and L_r" % s(sc._c.name), "invalid-input")
    check(st)
    return ValidationResult(v, s(sc._c.name), trajectory)

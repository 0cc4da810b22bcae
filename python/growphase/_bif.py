"""_bif.py - beyond linear stability from Python: periodic orbits (``growphase orbit``) and the stability
boundary as a curve (``growphase boundary``), over the library's bifurcation module (gp_bifurcation.h).

`orbit` does what src/cli/cmd_orbit.c does, step for step and in the same order (the Hopf point, the
first guess, Newton shooting, the mesh check, the natural continuation of a branch), so that its numbers
equal the CLI's JSON to the last digit; `boundary` is one call of gp_bif_boundary, as cmd_boundary.c.
"""
import math
import time

import numpy as np

from . import _core
from ._core import InputError, check, ffi, inputs_dict, lib, s

__all__ = ["orbit", "boundary", "OrbitResult", "BoundaryResult"]


def _num(v):
    """A double as the CLI's JSON gives it back: integral values as int, non-finite as null."""
    v = float(v)
    return _core._num(v) if math.isfinite(v) else None


def _json(x):
    if isinstance(x, dict):
        return {k: _json(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_json(v) for v in x]
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (float, np.floating)):
        return _num(x)
    if isinstance(x, np.integer):
        return int(x)
    return x


def _envelope(command, body):
    env = {"growphase": _core.version(), "command": command, "status": "ok"}
    env.update(body)
    return env


def _arr(ptr, n):
    return np.frombuffer(ffi.buffer(ptr, n * 8), dtype=np.float64).copy()


def _criticality(l1, l1_err):
    return "undecided" if abs(l1) <= 10 * l1_err else ("supercritical" if l1 < 0 else "subcritical")


# ---- option checks, as the CLI's option table (src/cli/opts.c) -------------------------------------


def _int_opt(who, name, v, lo, hi):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not lo <= v <= hi:
        raise InputError("%s: %s=%r must be an integer from %d to %d" % (who, name, v, lo, hi), "invalid-input")
    return int(v)


def _float_opt(who, name, v, lo, hi):
    try:
        x = float(v)
    except (TypeError, ValueError):
        x = float("nan")
    if isinstance(v, (bool, str)) or not (math.isfinite(x) and lo <= x <= hi):
        raise InputError("%s: %s=%r must be a number from %g to %g" % (who, name, v, lo, hi), "invalid-input")
    return x


def _param_id(who, what, name):
    pid = lib.gp_param_lookup(name.encode()) if isinstance(name, str) else -1
    if pid < 0:
        raise InputError("%s: %s: unknown parameter %r (known: %s)" % (who, what, name, _param_names()),
                         "invalid-input")
    return pid


def _param_names():
    return ", ".join(s(lib.gp_param_info_of(i).name) for i in range(lib.GP_NPARAMS))


def _vary(who, vary, min_count, max_count):
    """(param id, name, gp_grid *) from {"NAME": (FROM, TO, COUNT[, "log"|"lin"])} or "NAME=FROM:TO:COUNT[:log]",
    parsed by the library's grid parser with the CLI's limits (so the grid points are the CLI's, bit for bit)."""
    if isinstance(vary, str):
        name, eq, spec = vary.partition("=")
        if not eq or not name:
            raise InputError("%s: vary=%r: expected NAME=FROM:TO:COUNT[:log|:lin]" % (who, vary), "invalid-input")
    elif isinstance(vary, dict) and len(vary) == 1:
        (name, g), = vary.items()
        if not isinstance(g, (tuple, list)) or len(g) not in (3, 4):
            raise InputError("%s: vary=%r: expected {NAME: (FROM, TO, COUNT[, 'log'])}" % (who, vary), "invalid-input")
        parts = [_core._text(x) for x in g[:3]] + ([str(g[3])] if len(g) == 4 else [])
        spec = ":".join(parts)
    else:
        raise InputError("%s: vary must be {NAME: (FROM, TO, COUNT[, 'log'])} or 'NAME=FROM:TO:COUNT', not %r"
                         % (who, vary), "invalid-input")
    pid = _param_id(who, "vary", name)
    lim = ffi.new("gp_grid_limits *")
    lib.gp_grid_limits_init(lim)
    lim.min_count, lim.max_count, lim.distinct = min_count, max_count, 1
    g = ffi.new("gp_grid *")
    check(lib.gp_grid_parse(spec.encode(), ("%s: --vary %s" % (who, name)).encode(), lim, g))
    return pid, s(lib.gp_param_info_of(pid).name), g


def _start_params(scene, params, kw):
    sc = _core.as_scene(scene)
    p = sc.c_params() if sc is not None else _core.new_params()
    allp = dict(params or {})
    allp.update(kw)
    _core.assign(p, allp)
    return p


# ---- orbit ------------------------------------------------------------------------------------------


def _orbit_dict(o):
    """The members orbit_json() of cmd_orbit.c writes, as Python values (multipliers complex)."""
    m = np.array([complex(o.mre[i], o.mim[i]) for i in range(o.nmult)], dtype=complex)
    return {"period": o.period, "L_min": o.L_min, "L_mean": o.L_mean, "L_max": o.L_max, "floquet_multipliers": m,
            "trivial_multiplier_distance": o.trivial_dist, "largest_nontrivial_multiplier": o.max_nontrivial,
            "stable": None if o.stable < 0 else bool(o.stable), "newton_iterations": o.newton_iters,
            "monodromy_evaluations": o.monodromies, "residual": o.residual}


def _orbit_json(d):
    out = {}
    for k, v in d.items():
        if k == "floquet_multipliers":
            out[k] = [{"re": _num(z.real), "im": _num(z.imag)} for z in v]
        else:
            out[k] = _json(v)
    return out


_ORBIT_KEYS = ("period", "L_min", "L_mean", "L_max", "floquet_multipliers", "trivial_multiplier_distance",
               "largest_nontrivial_multiplier", "stable", "newton_iterations", "monodromy_evaluations", "residual")

_ORBIT_METHOD = ("Chebyshev collocation in X (N intervals), Newton shooting on rk8pd, monodromy by the variational "
                 "equations")


class OrbitResult:
    """A periodic orbit of the semi-discrete model (``growphase orbit``), or a branch of them (``vary=``).

    One orbit (no ``vary``): period, L_min, L_mean, L_max, floquet_multipliers (complex array, largest
    modulus first), trivial_multiplier_distance (|m - 1| of the multiplier nearest 1),
    largest_nontrivial_multiplier, stable (True, False, or None: a multiplier within 1e-6 of the unit
    circle), newton_iterations, monodromy_evaluations, residual, start ("run" or "hopf"), y0 (a point on
    the orbit: the state vector of the semi-discrete model, stretches then interior densities, as
    gp_bifurcation.h lays it out), X (the N + 1 Chebyshev nodes in the material coordinate), mesh_check
    (dict, with check_mesh=), run_period, run_L_amplitude, t_skip (start "run").

    A branch (``vary=``): parameter (its name), and arrays over the orbits found, nearest the Hopf point
    first: values, period, L_min, L_mean, L_max, L_amplitude ((L_max - L_min)/2), sqrt_law_L_amplitude
    (the square-root law of the first Lyapunov coefficient), stable (object array of True/False/None);
    branch (the list of per-orbit dicts, as the JSON) and events ("branch_end", "stability_change").

    Both: hopf (dict: parameter, its value, omega, mode_index, lyapunov, lyapunov_err, criticality,
    dmu_dparam, L_amplitude_coefficient; None when not started from a Hopf point), mesh, inputs,
    seconds, method, and ``as_dict()``: the CLI's ``orbit --json`` object.
    """

    def __init__(self):
        self.hopf = None
        self.mesh_check = None
        self.branch = None
        self.events = None
        self.parameter = None
        self.y0 = None
        self.X = None
        self.start = None
        self.run_period = self.run_L_amplitude = self.t_skip = None

    def as_dict(self):
        """The object ``growphase orbit ... --json`` prints (json.loads of it compares equal, `seconds` aside)."""
        b = {"mesh": self.mesh}
        if self.hopf is not None:
            b["hopf"] = _json(self.hopf)
        if self.branch is None:
            b.update(_orbit_json({k: getattr(self, k) for k in _ORBIT_KEYS}))
            b["start"] = self.start
            if self.mesh_check is not None:
                mc = {"mesh": self.mesh_check["mesh"]}
                mc.update(_orbit_json({k: self.mesh_check[k] for k in _ORBIT_KEYS}))
                for k in ("period_difference", "L_min_difference", "L_max_difference"):
                    mc[k] = _num(self.mesh_check[k])
                b["mesh_check"] = mc
            if self.start == "run":
                b.update(run_period=_num(self.run_period), run_L_amplitude=_num(self.run_L_amplitude),
                         t_skip=_num(self.t_skip))
        else:
            b["branch"] = [_orbit_json(x) for x in self.branch]
            b["events"] = _json(self.events)
        b["seconds"] = self.seconds
        b["method"] = self.method
        b["inputs"] = dict(self.inputs)
        return _envelope("orbit", b)

    def __repr__(self):
        if self.branch is not None:
            return "OrbitResult(branch in %s: %d orbits, %d events)" % (self.parameter, len(self.branch),
                                                                        len(self.events))
        return "OrbitResult(period=%r, L_min=%r, L_max=%r, stable=%r)" % (self.period, self.L_min, self.L_max,
                                                                          self.stable)


def orbit(scene=None, params=None, *, mesh=32, start=None, hopf_param=None, t_skip=3000, tol=1e-10,
          check_mesh=None, vary=None, **kw):
    """The periodic orbit an unstable uniform state settles onto (``growphase orbit``): period, L range,
    Floquet multipliers and stability, by Newton shooting (the period an unknown, a phase condition) on
    the semi-discrete model (Chebyshev collocation in the material coordinate, gp_bifurcation.h).

    Parameters
    ----------
    scene : str, path or Scene, optional
        Starting parameters from a scene (`gp.scene`); keywords override them.
    **kw / params
        Model parameters with the CLI's names: the active model, one part (zeta, kappa, D, rho_bc
        "rho0" or "neumann", E, eta, gamma, L0), validated by the library.
    mesh : int
        Chebyshev intervals N of the semi-discrete model, 8 to 256 (default 32) (``--mesh``).
    start : str
        "run" (a run's late state starts the shooting; the default) or "hopf" (the Hopf point's
        eigenvector scaled by the square-root law; the default with `vary`) (``--start``).
    hopf_param : str
        The parameter along which the Hopf point is located (default kappa; with `vary`, its
        parameter) (``--hopf-param``).
    t_skip : float
        Length of the run whose late state starts the shooting, 0 to 1e6 (default 3000; start "run")
        (``--t-skip``).
    tol : float
        Newton tolerance of the shooting, 1e-13 to 1e-4 (default 1e-10) (``--tol``).
    check_mesh : int
        Shoot the orbit again on a second mesh N2 (8 to 256) from the first one interpolated and report
        the differences in `mesh_check` (``--check-mesh``; not with `vary`).
    vary : dict or str
        Continue the branch from its Hopf point over a grid, ``{"kappa": (0.13, 0.16, 4)}`` or
        ``"kappa=0.13:0.16:4"`` (COUNT 2 to 1000, FROM != TO, ``:log`` allowed) (``--vary``): the
        Hopf point is located in [FROM, TO], the orbits computed at the grid values on the side where
        they exist, nearest the Hopf point first, by natural continuation with a secant predictor (a
        failed Newton solve ends the branch with a "branch_end" event: a fold cannot be passed).

    Returns
    -------
    OrbitResult

    Raises
    ------
    InputError
        A bad parameter or option, a model the semi-discrete system does not cover (imposed stress, two
        parts, rho_bc = zero), or no Hopf point (a real eigenvalue crosses) where one is asked for.
    NumericalError
        No Hopf point bracketed, the shooting not converging, the run coming to rest.

    Example
    -------
    >>> import growphase as gp
    >>> r = gp.orbit(zeta=2, kappa=0.1478, start="hopf", mesh=24)
    >>> round(r.period, 4), r.stable, r.hopf["criticality"]
    (23.2282, True, 'supercritical')
    >>> r.floquet_multipliers.dtype
    dtype('complex128')
    """
    who = "orbit"
    N = _int_opt(who, "mesh", mesh, 8, lib.GP_BIF_NMAX)
    if start is not None and start not in ("run", "hopf"):
        raise InputError("orbit: start=%r must be one of run, hopf" % (start,), "invalid-input")
    t_skip = _float_opt(who, "t_skip", t_skip, 0, 1e6)
    tol = _float_opt(who, "tol", tol, 1e-13, 1e-4)
    N2 = 0 if check_mesh is None else _int_opt(who, "check_mesh", check_mesh, 8, lib.GP_BIF_NMAX)
    hid = lib.gp_param_lookup(b"kappa")
    if hopf_param is not None:
        hid = _param_id(who, "hopf_param", hopf_param)
    vid, vg = -1, None
    if vary is not None:
        vid, _, vg = _vary(who, vary, 2, 1000)
        hid = vid
    start_hopf = (start == "hopf") if start is not None else vid >= 0
    p = _start_params(scene, params, kw)

    t0 = time.monotonic()
    tp = ffi.new("gp_bif_tissue **")
    check(lib.gp_bif_tissue_alloc(p, N, hid, tp))
    t = tp[0]
    h = ffi.new("gp_bif_hopf *")
    o = ffi.new("gp_bif_orbit *")
    R = OrbitResult()
    R.mesh = N
    try:
        ode = ffi.new("gp_bif_ode *")
        lib.gp_bif_tissue_ode(t, ode)
        hname = s(lib.gp_param_info_of(hid).name)
        hval = lib.gp_par(p, hid)
        st = lib.GP_OK
        if vid >= 0:
            st = lib.gp_bif_hopf_locate(ode, getattr(vg, "from"), vg.to, 1e-12 * max(1.0, abs(hval)), h)
        elif start_hopf:
            st = lib.gp_bif_hopf_near(ode, hval, 1.1, 40, 1e-12 * max(1.0, abs(hval)), h)
        check(st)
        if (vid >= 0 or start_hopf) and not h.hopf:
            raise InputError("orbit: the steady state loses stability at %s = %.10g through a real eigenvalue: no "
                             "Hopf point, no orbit born there" % (hname, h.param), s(lib.gp_status_name(lib.GP_EDOM)))
        if vid >= 0 or start_hopf:
            R.hopf = {"parameter": hname, hname: h.param, "omega": h.omega,
                      "mode_index": lib.gp_bif_tissue_mode_index(t, h.qre, h.qim), "lyapunov": h.l1,
                      "lyapunov_err": h.l1_err, "criticality": _criticality(h.l1, h.l1_err), "dmu_dparam": h.dmu,
                      "L_amplitude_coefficient": h.L_coef}
        n = ode.n
        if vid < 0:
            check(ode.set_param(ode.ctx, hval))
            if start_hopf:
                y = ffi.new("double[]", n)
                T = ffi.new("double *")
                check(lib.gp_bif_orbit_guess_hopf(ode, h, hval, y, T))
                check(lib.gp_bif_orbit_shoot(ode, y, T[0], tol, o))
            else:
                rT, rA = ffi.new("double *", math.nan), ffi.new("double *", math.nan)
                check(lib.gp_bif_orbit_from_run(ode, t_skip, tol, o, rT, rA))
            for k, v in _orbit_dict(o).items():
                setattr(R, k, v)
            R.y0 = _arr(o.y0, n)
            R.X = _arr(lib.gp_bif_tissue_nodes(t), lib.gp_bif_tissue_N(t) + 1)
            R.start = "hopf" if start_hopf else "run"
            if N2 > 0:
                R.mesh_check = _mesh_check(p, N2, hid, t, o, tol)
            if not start_hopf:
                R.run_period, R.run_L_amplitude, R.t_skip = rT[0], rA[0], t_skip
        else:
            _branch(R, ode, h, vg, hname, n, tol)
        R.seconds = time.monotonic() - t0
        R.method = _ORBIT_METHOD
        R.inputs = inputs_dict(p)
        return R
    finally:
        lib.gp_bif_hopf_clear(h)
        lib.gp_bif_orbit_clear(o)
        lib.gp_bif_tissue_free(t)


def _mesh_check(p, N2, hid, t, o, tol):
    """The same orbit on a second mesh, shot from the first one interpolated (cmd_orbit.c, --check-mesh)."""
    tp = ffi.new("gp_bif_tissue **")
    o2 = ffi.new("gp_bif_orbit *")
    check(lib.gp_bif_tissue_alloc(p, N2, hid, tp))
    try:
        ode2 = ffi.new("gp_bif_ode *")
        lib.gp_bif_tissue_ode(tp[0], ode2)
        y2 = ffi.new("double[]", ode2.n)
        check(lib.gp_bif_tissue_interpolate(t, o.y0, tp[0], y2))
        check(lib.gp_bif_orbit_shoot(ode2, y2, o.period, tol, o2))
        mc = {"mesh": N2}
        mc.update(_orbit_dict(o2))
        mc.update(period_difference=o2.period - o.period, L_min_difference=o2.L_min - o.L_min,
                  L_max_difference=o2.L_max - o.L_max)
        return mc
    finally:
        lib.gp_bif_orbit_clear(o2)
        lib.gp_bif_tissue_free(tp[0])


def _branch(R, ode, h, vg, hname, n, tol):
    """The branch from the Hopf point over the grid values where the orbit exists (cmd_orbit.c, --vary)."""
    grid = [lib.gp_grid_point(vg, i) for i in range(vg.count)]
    grid = [v for v in grid if h.dmu * (v - h.param) * h.l1 < 0]
    grid = sorted(grid, key=lambda v: abs(v - h.param))  # stable, as the CLI's insertion sort: nearest first
    branch, events = [], []
    prev_stable = -2
    y1, y2 = np.zeros(n), np.zeros(n)  # at the second point the secant's weight is 0: y = y1
    T1 = T2 = v1 = v2 = 0.0
    done = 0
    y = ffi.new("double[]", n)
    for v in grid:
        Tp = ffi.new("double *")
        if done == 0:
            gs = lib.gp_bif_orbit_guess_hopf(ode, h, v, y, Tp)
        else:
            gs = ode.set_param(ode.ctx, v)
            sc = (v - v1) / (v1 - v2) if done >= 2 else 0.0
            yy = y1 + sc * (y1 - y2)
            ffi.memmove(y, ffi.from_buffer(yy), n * 8)
            Tp[0] = T1 + sc * (T1 - T2)
        ob = ffi.new("gp_bif_orbit *")
        try:
            if not gs:
                gs = lib.gp_bif_orbit_shoot(ode, y, Tp[0], tol, ob)
            if gs:
                events.append({"type": "branch_end", hname: v,
                               "what": "Newton shooting failed here: a fold or the end of the branch between the "
                                       "last point and this one (natural continuation cannot pass a fold)",
                               "reason": s(lib.gp_last_error())})
                lib.gp_clear_error()
                break
            amp = 0.5 * (ob.L_max - ob.L_min)
            law = h.L_coef * math.sqrt(abs(v - h.param))
            x = _orbit_dict(ob)
            x[hname] = v
            x["L_amplitude"] = amp
            x["sqrt_law_L_amplitude"] = law
            branch.append(x)
            if prev_stable >= 0 and ob.stable >= 0 and ob.stable != prev_stable:
                events.append({"type": "stability_change", "between": v1, "and": v,
                               "what": "a Floquet multiplier crosses the unit circle (not located)"})
            if ob.stable >= 0:
                prev_stable = ob.stable
            y2 = y1
            y1 = _arr(ob.y0, n)
            T2, T1 = T1, ob.period
            v2, v1 = v1, v
            done += 1
        finally:
            lib.gp_bif_orbit_clear(ob)
    R.parameter = hname
    R.branch = branch
    R.events = events
    R.values = np.array([x[hname] for x in branch])
    for k in ("period", "L_min", "L_mean", "L_max", "L_amplitude", "sqrt_law_L_amplitude"):
        setattr(R, k, np.array([x[k] for x in branch]))
    R.stable = np.array([x["stable"] for x in branch], dtype=object)


# ---- boundary ---------------------------------------------------------------------------------------


_EVENT_WHAT = {"double_hopf": "double Hopf: two complex pairs on the imaginary axis at once (the critical mode "
                              "changes)",
               "hopf_meets_real": "a Hopf crossing meets a real crossing (the critical eigenvalue becomes real)"}
_BAUTIN = "generalized Hopf (Bautin): the first Lyapunov coefficient changes sign"


class BoundaryResult:
    """The stability boundary of the uniform state as a curve (``growphase boundary``).

    Attributes: vary and along (the two parameter names), along_from, along_to (the range searched),
    mesh, xtol; arrays over the points: values (NAME), along_values (NAME2 at the boundary), bracket,
    mode_index, omega, hopf (bool: a complex pair crosses; else a real eigenvalue), lyapunov and
    lyapunov_err (NaN at a real crossing), criticality (list of words); points (the list of dicts, as
    the JSON: {NAME, NAME2, "bracket", "mode_index", "omega", "lyapunov", ...}), events (codimension-2
    points: type "double_hopf", "hopf_meets_real" or "generalized_hopf", what, NAME, NAME2,
    mode_before, mode_after, bracket), stopped (the library's message if the curve ended early, else
    None), seconds, inputs, and ``as_dict()``: the CLI's ``boundary --json`` object.
    """

    def as_dict(self):
        """The object ``growphase boundary ... --json`` prints (json.loads of it compares equal, `seconds` aside)."""
        b = {"vary": self.vary, "along": self.along, "along_from": _num(self.along_from),
             "along_to": _num(self.along_to), "mesh": self.mesh, "xtol": _num(self.xtol),
             "points": _json(self.points), "events": _json(self.events)}
        if self.stopped is not None:
            b["stopped"] = self.stopped
        b["seconds"] = self.seconds
        b["inputs"] = dict(self.inputs)
        return _envelope("boundary", b)

    def __repr__(self):
        return "BoundaryResult(%s along %s: %d points, %d events)" % (self.along, self.vary, len(self.points),
                                                                     len(self.events))


def boundary(scene=None, params=None, *, vary, along, mesh=48, xtol=1e-12, **kw):
    """The stability boundary of the uniform state as a curve (``growphase boundary``): for each value of
    NAME on a grid, the value of NAME2 at which the steady state first loses stability (located by Brent
    to `xtol`, continued from point to point by the secant prediction), with the critical mode index,
    the frequency omega and the first Lyapunov coefficient there, and the codimension-2 points between
    grid points (double Hopf, Hopf meeting a real crossing, generalized Hopf), located by bisection.

    Parameters
    ----------
    scene : str, path or Scene, optional
        Starting parameters from a scene; keywords override them.
    **kw / params
        Model parameters with the CLI's names (the active model, one part), validated by the library.
    vary : dict or str
        NAME and its grid, ``{"zeta": (1.8, 2, 2)}`` or ``"zeta=1.8:2:2"`` (COUNT 1 to 10000, FROM != TO,
        ``:log`` allowed) (``--vary``).
    along : str or tuple
        NAME2, optionally with the range searched: ``"kappa"``, ``"kappa=10:0.001"`` or
        ``("kappa", 10, 0.001)`` (``--along NAME2[=FROM:TO]``).  Without a range, kappa scans 10 down
        to 1e-3, another parameter 100x its value down to 1/100 of it; the state must be stable at FROM.
    mesh : int
        Chebyshev intervals N, 8 to 256 (default 48; resolve the critical mode: 64 near zeta = 3)
        (``--mesh``).
    xtol : float
        Tolerance of each point in NAME2 (relative, absolute below 1), 1e-15 to 1e-3 (default 1e-12)
        (``--xtol``).

    Returns
    -------
    BoundaryResult

    Raises
    ------
    InputError
        A bad parameter or option.
    NumericalError
        No loss of stability in the range searched at the first point.  If the curve stops after some
        points, the error carries the points found so far as ``.result`` (a BoundaryResult with
        ``stopped`` set), as the CLI prints them before it fails.

    Example
    -------
    >>> import growphase as gp
    >>> b = gp.boundary(zeta=2, vary={"zeta": (1.9, 2, 2)}, along="kappa", mesh=32)
    >>> b.values.tolist(), b.mode_index.tolist()
    ([1.9, 2.0], [6, 7])
    >>> round(float(b.along_values[1]), 6)  # kappa_c at zeta = 2 (closed form 0.15275330216397)
    0.152753
    """
    who = "boundary"
    N = _int_opt(who, "mesh", mesh, 8, lib.GP_BIF_NMAX)
    xtol = _float_opt(who, "xtol", xtol, 1e-15, 1e-3)
    vid, vname, vg = _vary(who, vary, 1, 10000)
    rng = None
    if isinstance(along, str):
        name, eq, r = along.partition("=")
        if eq:
            a, colon, b = r.partition(":")
            try:
                rng = (float(a), float(b)) if colon else None
            except ValueError:
                rng = None
            if rng is None:
                raise InputError("boundary: along=%r must be NAME2=FROM:TO" % (along,), "invalid-input")
    elif isinstance(along, (tuple, list)) and len(along) == 3:
        name = along[0]
        try:
            rng = (float(along[1]), float(along[2]))
        except (TypeError, ValueError):
            raise InputError("boundary: along=%r must be (NAME2, FROM, TO) with numbers" % (along,),
                             "invalid-input") from None
    else:
        raise InputError("boundary: along=%r must be 'NAME2', 'NAME2=FROM:TO' or (NAME2, FROM, TO)" % (along,),
                         "invalid-input")
    aid = _param_id(who, "along", name)
    if rng is not None and not (math.isfinite(rng[0]) and math.isfinite(rng[1]) and rng[0] != rng[1]):
        raise InputError("boundary: along=%r must be NAME2=FROM:TO with FROM != TO" % (along,), "invalid-input")
    p = _start_params(scene, params, kw)
    aname = s(lib.gp_param_info_of(aid).name)
    if rng is None:
        if aname == "kappa":
            rng = (10.0, 1e-3)
        else:
            v = lib.gp_par(p, aid)
            if not v > 0:
                raise InputError("boundary: give along=\"%s=FROM:TO\" (no positive value to scan around)" % aname,
                                 "invalid-input")
            rng = (100 * v, v / 100)
    count = vg.count
    vals = ffi.new("double[]", count)
    for i in range(count):
        vals[i] = lib.gp_grid_point(vg, i)
    r = ffi.new("gp_bif_boundary_result *")
    t0 = time.monotonic()
    st = lib.gp_bif_boundary(p, N, vid, vals, count, aid, rng[0], rng[1], xtol, r)
    secs = time.monotonic() - t0
    try:
        if st and r.n == 0:
            check(st)
        B = BoundaryResult()
        B.vary, B.along, B.along_from, B.along_to, B.mesh, B.xtol = vname, aname, rng[0], rng[1], N, xtol
        pts = []
        for i in range(r.n):
            q = r.points[i]
            x = {vname: q.value, aname: q.along, "bracket": q.bracket, "mode_index": q.mode, "omega": q.omega}
            if q.hopf:
                x.update(lyapunov=q.l1, lyapunov_err=q.l1_err, criticality=_criticality(q.l1, q.l1_err))
            else:
                x.update(lyapunov=None, criticality="real crossing (no Hopf point)")
            pts.append(x)
        evs = []
        for i in range(r.nevents):
            e = r.ev[i]
            typ = s(e.type)
            evs.append({"type": typ, "what": _EVENT_WHAT.get(typ, _BAUTIN), vname: e.value, aname: e.along,
                        "mode_before": e.mode_a, "mode_after": e.mode_b, "bracket": e.bracket})
        B.points, B.events = pts, evs
        B.values = np.array([r.points[i].value for i in range(r.n)])
        B.along_values = np.array([r.points[i].along for i in range(r.n)])
        B.bracket = np.array([r.points[i].bracket for i in range(r.n)])
        B.mode_index = np.array([r.points[i].mode for i in range(r.n)], dtype=int)
        B.omega = np.array([r.points[i].omega for i in range(r.n)])
        B.hopf = np.array([bool(r.points[i].hopf) for i in range(r.n)], dtype=bool)
        B.lyapunov = np.where(B.hopf, [r.points[i].l1 for i in range(r.n)], np.nan) if r.n else np.array([])
        B.lyapunov_err = np.where(B.hopf, [r.points[i].l1_err for i in range(r.n)], np.nan) if r.n else np.array([])
        B.criticality = [x["criticality"] for x in pts]
        B.stopped = s(lib.gp_last_error()) if st else None
        B.seconds = secs
        B.inputs = inputs_dict(p)
        if st:
            try:
                check(st)
            except _core.GrowphaseError as err:
                err.result = B
                raise
        return B
    finally:
        lib.gp_bif_boundary_free(r)

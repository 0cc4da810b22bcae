"""_bif.py - beyond linear stability from Python: periodic orbits (``growphase orbit``) and the stability
boundary as a curve (``growphase boundary``), over the library's bifurcation module (gp_bifurcation.h).

`orbit` is one call of gp_bif_orbit_solve (src/bifurcation/driver.c: the Hopf point, the first guess,
Newton shooting, the mesh check, the pseudo-arclength branch), as src/cli/cmd_orbit.c, and only converts
its report, so that its numbers equal the CLI's JSON to the last digit; `boundary` is one call of
gp_bif_boundary, as cmd_boundary.c.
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
            "monodromy_evaluations": o.monodromies, "residual": o.residual, "newton_backtracks": o.backtracks,
            "flow_steps": o.flow_steps}


def _orbit_json(d):
    out = {}
    for k, v in d.items():
        if k == "floquet_multipliers":
            out[k] = [{"re": _num(z.real), "im": _num(z.imag)} for z in v]
        else:
            out[k] = _json(v)
    return out


_ORBIT_KEYS = ("period", "L_min", "L_mean", "L_max", "floquet_multipliers", "trivial_multiplier_distance",
               "largest_nontrivial_multiplier", "stable", "newton_iterations", "monodromy_evaluations", "residual",
               "newton_backtracks", "flow_steps")

class OrbitResult:
    """A periodic orbit of the semi-discrete model (``growphase orbit``), or a branch of them (``vary=``).

    One orbit (no ``vary``): period, L_min, L_mean, L_max, floquet_multipliers (complex array, largest
    modulus first), trivial_multiplier_distance (|m - 1| of the multiplier nearest 1),
    largest_nontrivial_multiplier, stable (True, False, or None: a multiplier within 1e-6 of the unit
    circle), newton_iterations, monodromy_evaluations, residual, newton_backtracks (halved Newton steps),
    flow_steps (iterations that moved by one period of the flow instead), start ("run" or "hopf"), y0 (a point on
    the orbit: the state vector of the semi-discrete model, stretches then interior densities, as
    gp_bifurcation.h lays it out), X (the N + 1 Chebyshev nodes in the material coordinate), mesh_check
    (dict, with check_mesh=), run_check (dict, with check_run=: the P1 time-stepper from the orbit's
    state), start_orbit (dict, with start_mesh=), run_period, run_L_amplitude, t_skip (start "run").

    A branch (``vary=``): parameter (its name), and arrays over the orbits found in the order of the
    continuation from the Hopf point: values, period, L_min, L_mean, L_max, L_amplitude
    ((L_max - L_min)/2), sqrt_law_L_amplitude (the square-root law of the first Lyapunov coefficient),
    sqrt_law_ratio, tangent_param (d parameter/ds of the unit tangent), stable (object array of
    True/False/None); branch (the list of per-orbit dicts, as the JSON), events ("fold",
    "period_doubling" and "torus" (with the crossing multiplier multiplier_re, multiplier_im and its
    angle), "stability_change", "branch_end"), branch_end (why the continuation stopped) and
    sqrt_law_ratio_first.

    Both: hopf (dict: parameter, its value, omega, mode_index, lyapunov, lyapunov_err, criticality,
    dmu_dparam, L_amplitude_coefficient; None when not started from a Hopf point), mesh, inputs,
    seconds, method, integrator ("bdf" or "rk8pd"), and ``as_dict()``: the CLI's ``orbit --json``
    object.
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
        self.integrator = None
        self.run_check = None
        self.start_orbit = None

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
            if self.run_check is not None:
                b["run_check"] = {k: (v if isinstance(v, str) else _num(v)) for k, v in self.run_check.items()}
            if self.start_orbit is not None:
                b["start_orbit"] = {k: _num(v) for k, v in self.start_orbit.items()}
            if self.start == "run":
                b.update(run_period=_num(self.run_period), run_L_amplitude=_num(self.run_L_amplitude),
                         t_skip=_num(self.t_skip))
        else:
            b["branch"] = [_orbit_json(x) for x in self.branch]
            b["events"] = _json(self.events)
            b["branch_end"] = self.branch_end
            if self.branch:
                b["sqrt_law_ratio_first"] = _num(self.sqrt_law_ratio_first)
        b["seconds"] = self.seconds
        b["method"] = self.method
        b["integrator"] = self.integrator
        b["inputs"] = dict(self.inputs)
        return _envelope("orbit", b)

    def __repr__(self):
        if self.branch is not None:
            return "OrbitResult(branch in %s: %d orbits, %d events)" % (self.parameter, len(self.branch),
                                                                        len(self.events))
        return "OrbitResult(period=%r, L_min=%r, L_max=%r, stable=%r)" % (self.period, self.L_min, self.L_max,
                                                                          self.stable)


def orbit(scene=None, params=None, *, mesh=32, start=None, hopf_param=None, t_skip=3000, tol=1e-10,
          check_mesh=None, vary=None, integrator=None, check_run=None, check_run_tol=None, start_mesh=None, **kw):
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
        Continue the branch from its Hopf point over a range, ``{"kappa": (0.13, 0.16, 4)}`` or
        ``"kappa=0.13:0.16:4"`` (COUNT 2 to 1000, FROM != TO) (``--vary``): the Hopf point is
        located in [FROM, TO] and the branch continued from it by pseudo-arclength continuation
        (gp_bif_orbit_continue: nominal step 1/COUNT of the scaled arclength), folds of cycles
        located, each orbit with the amplitude the square-root law predicts and its ratio to it.
    integrator : str
        "bdf" (CVODE BDF with the exact Jacobian; the default when growphase was built with SUNDIALS
        CVODE) or "rk8pd" (GSL's explicit rk8pd) (``--integrator``).
    check_run : float
        Run the P1 accurate time-stepper from the orbit's state for this many periods (3 to 1000) and
        compare its last period and L amplitude with the orbit's, in `run_check` (``--check-run``; not
        with `vary`).
    check_run_tol : float
        Absolute tolerance in L of that run, 1e-12 to 1 (default 1e-6 L0) (``--check-run-tol``).
    start_mesh : int
        The start run (and a first orbit) on this many intervals (8 to 256), then the orbit shot on
        `mesh` from it, in `start_orbit` (``--start-mesh``; start "run").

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
    o = ffi.new("gp_bif_orbit_opts *")
    lib.gp_bif_orbit_opts_init(o)
    o.mesh = _int_opt(who, "mesh", mesh, 8, lib.GP_BIF_NMAX)
    if start is not None and start not in ("run", "hopf"):
        raise InputError("orbit: start=%r must be one of run, hopf" % (start,), "invalid-input")
    if integrator is not None and integrator not in ("bdf", "rk8pd"):
        raise InputError("orbit: integrator=%r must be one of bdf, rk8pd" % (integrator,), "invalid-input")
    o.t_skip = _float_opt(who, "t_skip", t_skip, 0, 1e6)
    o.tol = _float_opt(who, "tol", tol, 1e-13, 1e-4)
    o.check_mesh = 0 if check_mesh is None else _int_opt(who, "check_mesh", check_mesh, 8, lib.GP_BIF_NMAX)
    if check_run is not None:
        o.check_run = _float_opt(who, "check_run", check_run, 3, 1000)
        if vary is not None:
            raise InputError("orbit: check_run is for one orbit, not with vary", "invalid-input")
    if check_run_tol is not None:
        o.check_run_tol = _float_opt(who, "check_run_tol", check_run_tol, 1e-12, 1)
    if start_mesh is not None:
        o.start_mesh = _int_opt(who, "start_mesh", start_mesh, 8, lib.GP_BIF_NMAX)
    if hopf_param is not None:
        o.hopf_param = _param_id(who, "hopf_param", hopf_param)
    if vary is not None:
        o.vary, _, vg = _vary(who, vary, 2, 1000)
        o.vary_from, o.vary_to, o.vary_count = getattr(vg, "from"), vg.to, vg.count
    if start is not None:
        o.start = lib.GP_BIF_START_HOPF if start == "hopf" else lib.GP_BIF_START_RUN
    if integrator is not None:
        o.integrator = lib.GP_BIF_BDF if integrator == "bdf" else lib.GP_BIF_RK8PD
    p = _start_params(scene, params, kw)
    r = ffi.new("gp_bif_orbit_report *")
    try:
        check(lib.gp_bif_orbit_solve(p, o, r))
        return _orbit_result(r)
    finally:
        lib.gp_bif_orbit_report_free(r)


def _orbit_result(r):
    """The report of gp_bif_orbit_solve as an OrbitResult (what cmd_orbit.c renders, member by member)."""
    R = OrbitResult()
    R.mesh = r.mesh
    hname = s(lib.gp_param_info_of(r.param_id).name) if r.param_id >= 0 else ""
    if r.have_hopf:
        h = r.hopf
        R.hopf = {"parameter": hname, hname: h.param, "omega": h.omega, "mode_index": r.hopf_mode,
                  "lyapunov": h.l1, "lyapunov_err": h.l1_err,
                  "criticality": s(lib.gp_bif_criticality_word(h.l1, h.l1_err)), "dmu_dparam": h.dmu,
                  "L_amplitude_coefficient": h.L_coef}
    if r.have_orbit:
        for k, v in _orbit_dict(r.orbit).items():
            setattr(R, k, v)
        R.y0 = _arr(r.orbit.y0, r.n)
        R.X = _arr(r.X, r.mesh + 1)
        R.start = "hopf" if r.start_hopf else "run"
        if r.check_mesh > 0:
            o, o2 = r.orbit, r.check
            R.mesh_check = {"mesh": r.check_mesh}
            R.mesh_check.update(_orbit_dict(o2))
            R.mesh_check.update(period_difference=o2.period - o.period, L_min_difference=o2.L_min - o.L_min,
                                L_max_difference=o2.L_max - o.L_max)
        if r.have_run_check:
            k, o = r.run_check, r.orbit
            R.run_check = {
                "method": "P1 accurate time-stepper (ark4, uniform meshes halved to tol) from the orbit's state "
                          "interpolated onto each mesh level",
                "periods": k.periods, "tol": k.tol, "period": k.period, "L_min": k.L_min, "L_max": k.L_max,
                "L_amplitude": k.amplitude, "orbit_L_amplitude": 0.5 * (o.L_max - o.L_min),
                "period_relative_difference": k.period_rel, "amplitude_relative_difference": k.amplitude_rel,
                "period_mean": k.period_mean, "period_drift": k.period_drift, "amplitude_drift": k.amplitude_drift,
                "L_error_estimate": k.L_err, "period_error_estimate": k.period_err,
                "amplitude_error_estimate": k.amplitude_err, "crossings": k.crossings, "levels": k.levels,
                "dx": k.dx, "seconds": k.seconds}
        if r.start_mesh > 0:
            R.start_orbit = {"mesh": r.start_mesh, "period": r.start_period, "L_min": r.start_L_min,
                             "L_max": r.start_L_max}
        if not r.start_hopf:
            R.run_period, R.run_L_amplitude, R.t_skip = r.run_period, r.run_amplitude, r.t_skip
    elif r.have_branch:
        _branch(R, r.branch, hname)
    R.seconds = r.seconds
    R.method = s(lib.gp_bif_orbit_method(r.method))
    R.integrator = s(lib.gp_bif_integrator_name(r.method))
    R.inputs = inputs_dict(r.inputs)
    return R


def _ratio(a, b):
    """a / b in IEEE arithmetic (inf or nan, then null in the JSON, where C gives them), as cmd_orbit.c."""
    with np.errstate(all="ignore"):
        return float(np.float64(a) / np.float64(b))


def _branch(R, b, hname):
    """The branch of the report (gp_bif_branch) as arrays and the JSON's per-orbit and event dicts."""
    branch, events = [], []
    for i in range(b.n):
        pt = b.pts[i]
        x = _orbit_dict(pt.orbit)
        x[hname] = pt.param
        x["L_amplitude"] = pt.amplitude
        x["sqrt_law_L_amplitude"] = pt.sqrt_law
        x["sqrt_law_ratio"] = _ratio(pt.amplitude, pt.sqrt_law)
        x["tangent_param"] = pt.tangent_param
        branch.append(x)
    for k in range(b.nevents):
        ev = b.ev[k]
        typ = s(ev.type)
        e = {"type": typ, hname: ev.param, "period": ev.period}
        if math.isfinite(ev.amplitude):
            e["L_amplitude"] = ev.amplitude
        if math.isfinite(ev.bracket):
            e["bracket"] = ev.bracket
        e["after_point"] = ev.index
        if math.isfinite(ev.angle):
            e.update(multiplier_re=ev.mult_re, multiplier_im=ev.mult_im, angle=ev.angle)
        e["what"] = s(lib.gp_bif_branch_event_what(ev.type))
        events.append(e)
    R.parameter = hname
    R.branch = branch
    R.events = events
    R.branch_end = s(b.end)
    R.sqrt_law_ratio_first = branch[0]["sqrt_law_ratio"] if branch else None
    R.values = np.array([x[hname] for x in branch])
    for k in ("period", "L_min", "L_mean", "L_max", "L_amplitude", "sqrt_law_L_amplitude", "sqrt_law_ratio",
              "tangent_param"):
        setattr(R, k, np.array([x[k] for x in branch]))
    R.stable = np.array([x["stable"] for x in branch], dtype=object)


# ---- boundary ---------------------------------------------------------------------------------------


class BoundaryResult:
    """The stability boundary of the uniform state as a curve (``growphase boundary``).

    Attributes: vary and along (the two parameter names), along_from, along_to (the range searched),
    mesh, xtol; arrays over the points: values (NAME), along_values (NAME2 at the boundary), bracket,
    mode_index, omega, hopf (bool: a complex pair crosses; else a real eigenvalue), lyapunov and
    lyapunov_err (NaN at a real crossing; from the meshes N1 = max(48, 4 n + 8) and N1 + 16 for mode n,
    the mesh difference in the error), criticality (list of words); points (the list of dicts, as
    the JSON: {NAME, NAME2, "bracket", "mode_index", "omega", "lyapunov", "lyapunov_meshes",
    "lyapunov_mesh_difference", "lyapunov_on_mesh" (l1 on `mesh`), ...}), events (codimension-2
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


def boundary(scene=None, params=None, *, vary, along, mesh=None, xtol=None, **kw):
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
        ``("kappa", 10, 0.001)`` (``--along NAME2[=FROM:TO]``).  Without a range, the library's default
        (gp_bif_boundary_defaults, as the CLI): kappa scans 10 down to 1e-3, another parameter 100x its
        value down to 1/100 of it; the state must be stable at FROM.
    mesh : int
        Chebyshev intervals N, 8 to 256 (default: the library's, 48; resolve the critical mode: 64 near
        zeta = 3) (``--mesh``).
    xtol : float
        Tolerance of each point in NAME2 (relative, absolute below 1), 1e-15 to 1e-3 (default: the
        library's, 1e-12) (``--xtol``).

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
    dflt = ffi.new("gp_bif_boundary_defaults_t *")
    check(lib.gp_bif_boundary_defaults(ffi.NULL, -1, dflt))  # mesh and xtol
    N = _int_opt(who, "mesh", dflt.mesh if mesh is None else mesh, 8, lib.GP_BIF_NMAX)
    xtol = _float_opt(who, "xtol", dflt.xtol if xtol is None else xtol, 1e-15, 1e-3)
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
        check(lib.gp_bif_boundary_defaults(p, aid, dflt))
        rng = (getattr(dflt, "from"), dflt.to)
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
                x.update(lyapunov=q.l1, lyapunov_err=q.l1_err)
                if q.N1 > 0:
                    x.update(lyapunov_meshes=[q.N1, q.N2], lyapunov_mesh_difference=q.l1_mesh_diff)
                else:
                    x["lyapunov_meshes"] = None
                x["lyapunov_on_mesh"] = q.l1_N
            else:
                x.update(lyapunov=None)
            x["criticality"] = s(lib.gp_bif_boundary_point_word(r.points + i))
            pts.append(x)
        evs = []
        for i in range(r.nevents):
            e = r.ev[i]
            typ = s(e.type)
            evs.append({"type": typ, "what": s(lib.gp_bif_boundary_event_what(e.type)), vname: e.value, aname: e.along,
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

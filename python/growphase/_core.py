"""_core.py - the extension, errors, parameters, scenes and the ARPACK lock."""
import math
import os
import threading

from . import _config
from ._gp import ffi, lib

__all__ = ["Cancelled", "GrowphaseError", "InputError", "NumericalError", "Scene", "scene", "version"]


class GrowphaseError(Exception):
    """Base of the package's errors: `.status` is the library's status name ("invalid-input")."""

    def __init__(self, message, status=None):
        super().__init__(message)
        self.status = status


class InputError(GrowphaseError, ValueError):
    """Bad input (the library's GP_EINVAL, GP_EDOM, GP_EPARSE; the CLI's exit status 2)."""


class NumericalError(GrowphaseError, RuntimeError):
    """A numerical method failed (LAPACK, ARPACK, no convergence, an unstable run...; the CLI's exit 3)."""


class Cancelled(GrowphaseError):
    """The ``progress=`` callable asked to stop (it returned True): the computation stopped there
    (the library's GP_EINTR).  An exception raised by the callable is raised itself, not this."""


_INPUT = (lib.GP_EINVAL, lib.GP_EDOM, lib.GP_EPARSE)

# ARPACK keeps Fortran SAVE state and is not reentrant: every call that may reach it
# (spectrum with solver auto or arpack, eval of a quantity flagged GP_QUANTITY_SERIAL,
# run, scaling, sweep of such a quantity) holds this lock.  Other calls run concurrently
# (cffi releases the GIL around each C call).
ARPACK_LOCK = threading.RLock()


def _raise(status):
    """Raise the exception for a library status, with this thread's gp_last_error()."""
    msg = ffi.string(lib.gp_last_error()).decode()
    name = ffi.string(lib.gp_status_name(status)).decode()
    if not msg:
        msg = name
    lib.gp_clear_error()
    if status in _INPUT:
        raise InputError(msg, name)
    raise NumericalError(msg, name)


def check(status):
    if status != lib.GP_OK:
        _raise(status)


def version():
    """The library's version, "MAJOR.MINOR.PATCH"."""
    return ffi.string(lib.gp_version()).decode()


def _text(v):
    """A keyword value as the CLI's name=value text: floats with repr (they read back exactly)."""
    if isinstance(v, bool):
        raise InputError("a parameter value must be a number or a word, not %r" % (v,), "invalid-input")
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return v
    try:  # numpy scalars
        import numpy as np

        if isinstance(v, np.integer):
            return str(int(v))
        if isinstance(v, np.floating):
            return repr(float(v))
    except ImportError:
        pass
    raise InputError("a parameter value must be a number or a word, not %r" % (v,), "invalid-input")


def param_name(key):
    """Keyword to parameter name: a trailing underscore is dropped (lambda_ for the keyword lambda)."""
    return key[:-1] if key.endswith("_") and lib.gp_param_lookup(key.encode()) < 0 else key


def new_params():
    p = ffi.new("gp_params *")
    lib.gp_params_init(p)
    return p


def assign(p, params):
    """Assign {name: value} through gp_params_assign("name=value"), as the CLI does (a scene's values may
    be overridden; keyword names cannot repeat)."""
    for key, val in params.items():
        if val is None:
            continue
        name = param_name(key)
        check(lib.gp_params_assign(p, ("%s=%s" % (name, _text(val))).encode()))


def inputs_dict(p):
    """{"name": value} of every parameter the computation used, defaults included (the JSON "inputs")."""
    out = {}
    for i in range(lib.GP_NPARAMS):
        if not p.used[i] or math.isnan(p.v[i]):
            continue
        info = lib.gp_param_info_of(i)
        name = ffi.string(info.name).decode()
        if info.range == lib.GP_R_ENUM:
            out[name] = ffi.string(lib.gp_rho_bc_name(int(p.v[i]))).decode()
        else:
            out[name] = _num(p.v[i])
    return out


def _num(v):
    """A double as the CLI's JSON shows it: cJSON prints integral values in int range as integers."""
    v = float(v)
    if v.is_integer() and abs(v) < 2**31:
        return int(v)
    return v


def params_copy(p):
    q = ffi.new("gp_params *")
    ffi.memmove(q, p, ffi.sizeof("gp_params"))
    return q


def s(cstr):
    return ffi.string(cstr).decode() if cstr != ffi.NULL else None


# ---- scenes ------------------------------------------------------------------


class Scene:
    """A scene: a tissue, a drive and the questions asked of it (data/scenes/NAME.ini or the built-in table).

    Attributes: name, file, model, paper (what the paper says), claim, value (the paper's number or None),
    t_end (None if not given), params (the parameters given, a dict).  Pass a Scene (or its name) as
    ``scene=`` to simulate, run, sweep and validate.
    """

    def __init__(self, cscene):
        self._c = cscene
        sc = cscene
        self.name = s(sc.name)
        self.file = s(sc.file) or None
        self.model = s(sc.model)
        self.paper = s(sc.paper)
        self.claim = s(lib.gp_claim_name(sc.claim))
        self.value = None if math.isnan(sc.value) else sc.value
        self.t_end = None if math.isnan(sc.t_end) or not sc.t_end > 0 else sc.t_end
        self.params = {}
        for i in range(lib.GP_NPARAMS):
            if sc.params.given[i]:
                info = lib.gp_param_info_of(i)
                name = s(info.name)
                if info.range == lib.GP_R_ENUM:
                    self.params[name] = s(lib.gp_rho_bc_name(int(sc.params.v[i])))
                else:
                    self.params[name] = sc.params.v[i]

    def c_params(self):
        """A copy of the scene's gp_params (given flags kept)."""
        return params_copy(ffi.addressof(self._c, "params"))

    def __repr__(self):
        return "Scene(%r, %s)" % (self.name, ", ".join("%s=%r" % kv for kv in self.params.items()))


def _load_scene(name):
    sc = ffi.new("gp_scene *")
    if "/" in name or (len(name) > 4 and name.endswith(".ini")):
        check(lib.gp_scene_load(name.encode(), sc))
        return sc
    for d in (os.environ.get("GROWPHASE_DATA"), _config.SOURCE_DATADIR, _config.DATADIR):
        if not d:
            continue
        path = os.path.join(d, "scenes", name + ".ini")
        if os.access(path, os.R_OK):
            check(lib.gp_scene_load(path.encode(), sc))
            return sc
    ref = lib.gp_ref_scene_lookup(name.encode())
    if ref != ffi.NULL:
        check(lib.gp_ref_scene_to_scene(ref, sc))
        return sc
    known = ", ".join(s(lib.gp_ref_scene_at(i).name) for i in range(lib.gp_ref_scene_count()))
    raise InputError("unknown scene '%s': give a path to a .ini file or one of %s" % (name, known), "invalid-input")


def scene(name, **overrides):
    """Load a scene by name or path, with parameter overrides.

    Parameters
    ----------
    name : str or os.PathLike
        A reference scene name ("S1", "imposed-determinate", ...) looked up as the CLI does
        ($GROWPHASE_DATA/scenes, the source tree's data/scenes, the installed data, then the
        built-in table), or a path to a .ini file (it contains "/" or ends in .ini).
    **overrides
        Any parameter as name=value (validated by the library): ``gp.scene("S1", kappa=0.1)``.

    Returns
    -------
    Scene

    Example
    -------
    >>> import growphase as gp
    >>> gp.scene("S1").params["zeta"]
    2.0
    """
    if isinstance(name, Scene):
        sc = ffi.new("gp_scene *")
        ffi.memmove(sc, name._c, ffi.sizeof("gp_scene"))
    else:
        sc = _load_scene(os.fspath(name))
    if overrides:
        assign(ffi.addressof(sc[0], "params"), overrides)
    return Scene(sc)


def as_scene(x):
    """A Scene from a Scene, a name or a path (None stays None)."""
    if x is None or isinstance(x, Scene):
        return x
    return scene(x)

"""_progress.py - the ``progress=`` callback of simulate, run, sweep and validate (the library's gp_progress.h).

The library calls a C function pointer at every output time of a time-stepper run; here that pointer is a
cffi callback (``ffi.def_extern``, API mode) that calls the user's Python callable with a `Progress`.
Nothing raised in the callable crosses into C: the exception is kept, the callback asks the library to
stop (a nonzero return, honoured with GP_EINTR), and the exception is raised again once the C call has
returned.  Returning ``True`` from the callable cancels too, raising `Cancelled`.
"""
import math

from ._core import Cancelled, InputError, s
from ._gp import ffi, lib


class Progress:
    """How far a computation is, as given to a ``progress=`` callable.

    Attributes (None where a field does not apply):

    stage : str
        "paper scheme", "accurate scheme" (the time-stepper), "sweep" (points of a sweep).
    fraction : float
        Of the current pass, in [0, 1]: t/t_end for a time-stepper run (the accurate scheme runs again on a
        finer mesh at each level, so its fraction starts again from 0 at every level), done/total for a sweep.
    t, t_end : float
        Time reached and end time of a time-stepper run.
    level : int
        Mesh level of the accurate scheme (1, 2, ...; the mesh halved each level, 3 levels at least); 1 for the
        paper scheme.
    dx : float
        The pass's largest element length.
    nodes : int
        Nodes of the current mesh.
    done, total : int
        Points done of all (sweep).
    """

    __slots__ = ("stage", "item", "fraction", "t", "t_end", "level", "dx", "nodes", "done", "total")

    def __init__(self, stage, item=None, fraction=None, t=None, t_end=None, level=None, dx=None, nodes=None,
                 done=None, total=None):
        self.stage, self.item, self.fraction = stage, item, fraction
        self.t, self.t_end, self.level, self.dx, self.nodes = t, t_end, level, dx, nodes
        self.done, self.total = done, total

    def __repr__(self):
        parts = ["%s=%r" % (k, getattr(self, k)) for k in self.__slots__ if getattr(self, k) is not None]
        return "Progress(%s)" % ", ".join(parts)


def _num(x):
    return None if math.isnan(x) else x


@ffi.def_extern()
def gpy_progress(p, user):
    hook = ffi.from_handle(user)
    try:
        pr = Progress(s(p.stage), s(p.item), _num(p.fraction), _num(p.t), _num(p.t_end), p.level or None,
                      _num(p.dx), p.nodes or None, p.done if p.total > 0 else None, p.total if p.total > 0 else None)
        if hook.fn(pr) is True:
            hook.cancelled = True
            return 1
        return 0
    except BaseException as e:  # noqa: B036 - KeyboardInterrupt too: it must not unwind through C
        hook.error = e
        return 1


class Hook:
    """A gp_progress_hook calling `fn` (or none: `c` is then NULL).  Use one per C call."""

    def __init__(self, fn, who):
        if fn is not None and not callable(fn):
            raise InputError("%s: progress=%r must be a callable taking a growphase.Progress (or None)" % (who, fn),
                             "invalid-input")
        self.fn = fn
        self.who = who
        self.error = None
        self.cancelled = False
        if fn is None:
            self.c = ffi.NULL
            return
        self._handle = ffi.new_handle(self)  # kept alive as long as the hook
        self.c = ffi.new("gp_progress_hook *")
        lib.gp_progress_hook_init(self.c, lib.gpy_progress, self._handle)

    def report(self, **fields):
        """Call fn from Python (sweep points): raise at once what it raises; True cancels."""
        if self.fn is None:
            return
        if self.fn(Progress(**fields)) is True:
            raise Cancelled("%s: cancelled by the progress callback (%s)" % (
                self.who, ", ".join("%s %s" % (k, v) for k, v in fields.items() if k in ("done", "total"))),
                "interrupted")

    def raise_pending(self):
        """After the C call: raise what the callable raised, or Cancelled if it returned True."""
        if self.error is not None:
            e, self.error = self.error, None
            lib.gp_clear_error()
            raise e
        if self.cancelled:
            msg = s(lib.gp_last_error()) or "cancelled by the progress callback"
            lib.gp_clear_error()
            raise Cancelled("%s: %s" % (self.who, msg), "interrupted")

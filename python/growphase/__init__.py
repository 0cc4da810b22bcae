"""growphase - the continuum model of a growing active tissue, in-process from Python.

The functions mirror the commands of the `growphase` CLI, with its parameter names, defaults and
validation as keyword arguments (the library validates them, exactly as the CLI's name=value):

    eval(quantity, **params)      closed forms and the quantity table (`growphase eval`)
    spectrum(**params, modes=...) linear stability with certificates (`growphase spectrum`)
    simulate(scene, **params)     the time-stepper: t, L, dLdt arrays, summary, fields (`growphase simulate`)
    scaling, track, run, sweep    as the commands of the same names
    scene(name, **overrides)      a scene by name or path
    validate(t, L, scene)         claims about another solver's trajectory (`growphase validate`)
    orbit, boundary               periodic orbits, the stability boundary as a curve (growphase/_bif.py)

Errors: InputError (a ValueError) for bad input, NumericalError (a RuntimeError) for a numerical
failure, both carrying the library's message.  Nothing exits or aborts the interpreter.

Threads: cffi releases the GIL around every C call, so calls from several threads run at once;
calls that may reach ARPACK (not reentrant) are serialised by a lock (growphase.ARPACK_LOCK).

Example
-------
>>> import growphase as gp
>>> gp.eval("steady", sigma_b=0.5).length_ratio
2.0
"""
from ._core import (ARPACK_LOCK, GrowphaseError, InputError, NumericalError, Scene, scene, version)
from ._api import (Result, SimulateResult, SpectrumResult, eval, quantities, run, scaling, simulate, spectrum,
                   sweep, track, validate)

__version__ = version()
for _c in (GrowphaseError, InputError, NumericalError, Scene, Result, SpectrumResult, SimulateResult):
    _c.__module__ = "growphase"  # tracebacks name growphase.InputError
del _c
__all__ = ["ARPACK_LOCK", "GrowphaseError", "InputError", "NumericalError", "Scene", "scene", "version", "Result",
           "SimulateResult", "SpectrumResult", "eval", "quantities", "run", "scaling", "simulate", "spectrum", "sweep",
           "track", "validate"]

# progress= callbacks (simulate, run, sweep, validate): what they receive, and the cancellation
from ._core import Cancelled  # noqa: E402
from ._progress import Progress  # noqa: E402

Cancelled.__module__ = Progress.__module__ = "growphase"
__all__ += ["Cancelled", "Progress"]

# the bifurcation module: periodic orbits and the stability boundary (growphase/_bif.py)
from ._bif import BoundaryResult, OrbitResult, boundary, orbit  # noqa: E402

OrbitResult.__module__ = BoundaryResult.__module__ = "growphase"
__all__ += ["orbit", "boundary", "OrbitResult", "BoundaryResult"]

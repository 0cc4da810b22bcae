"""Every public function has a docstring with its parameters and an example; the examples run."""
import doctest

import pytest

FUNCS = ["eval", "spectrum", "simulate", "scene", "scaling", "track", "run", "sweep", "validate", "quantities"]


@pytest.mark.parametrize("name", FUNCS)
def test_docstring(gp, name):
    doc = getattr(gp, name).__doc__
    assert doc and ("Parameters" in doc or name == "quantities")
    assert "Example" in doc and ">>>" in doc


@pytest.mark.parametrize("name", FUNCS)
def test_examples_run(gp, name):
    f = getattr(gp, name)
    t = doctest.DocTestFinder().find(f, name, globs={"gp": gp})[0]
    r = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    r.run(t)
    assert r.failures == 0

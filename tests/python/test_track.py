"""track: every member of the package's result equals ``growphase track --json`` to the last digit - the
eigenvalues, overlaps and per-step mode indices, the whole-spectrum unstable and complex-pair counts, and
every event with its mode index, frequency, how it was found and whether it was located.  The CLI prints
round-trip digits (src/cli/output.c), so the doubles compare with ==; NaN in the package is null in the
JSON, and a mode index of 0 (not determined) is null there too."""
import math

import pytest

from conftest import cli_json

# zeta across the onset of oscillation and instability at kappa 0.1, on a basis small enough that some
# count changes are resolution changes (located = false) and some mode indices are not determined
CASE = ({"kappa": 0.1}, "zeta", (0.4, 3.9, 8), 4, 24)


def same(a, b):
    """Package value a against JSON value b: NaN/0-index against null, else exact equality."""
    if b is None:
        return a is None or (isinstance(a, float) and math.isnan(a))
    return a == b


@pytest.fixture(scope="module")
def both(gp):
    params, name, (frm, to, n), modes, basis = CASE
    want = cli_json("track", *("%s=%r" % kv for kv in params.items()), "--vary", "%s=%r:%r:%d" % (name, frm, to, n),
                    "--modes", str(modes), "--basis", str(basis))
    got = gp.track(vary={name: (frm, to, n)}, modes=modes, basis=basis, **params)
    return got, want


def test_case_exercises_the_new_fields(both):
    _, want = both
    ev = want["events"]
    assert any(not e["located"] for e in ev) and any(e["located"] for e in ev)
    assert any(e["mode_index"] is None for e in ev)
    assert {e["found_by"] for e in ev} == {"whole-spectrum count", "tracked mode"}
    assert len({s["unstable"] for s in want["steps"]}) > 1 and len({s["complex_pairs"] for s in want["steps"]}) > 1


def test_steps_equal_cli(both):
    got, want = both
    name = want["parameter"]
    assert got["parameter"] == name
    K = want["modes"]
    assert got["eigenvalues"].shape == (len(want["steps"]), K)
    for i, s in enumerate(want["steps"]):
        assert got["values"][i] == s[name]
        for j, x in enumerate(s["eigenvalues"]):
            mu = got["eigenvalues"][i, j]
            assert same(mu.real, x["re"]) and same(mu.imag, x["im"]), (i, j)
            assert same(got["overlap"][i, j], x["overlap"]), (i, j)
            mi = int(got["mode_index"][i, j])
            assert (mi if mi > 0 else None) == x["mode_index"], (i, j)
        assert int(got["unstable"][i]) == s["unstable"]
        assert int(got["complex_pairs"][i]) == s["complex_pairs"]
        assert bool(got["stable"][i]) is s["stable"]


def test_events_equal_cli(both):
    got, want = both
    name = want["parameter"]
    assert len(got["events"]) == len(want["events"])
    for e, w in zip(got["events"], want["events"]):
        assert e["type"] == w["type"]
        assert e[name] == w[name] and e["bracket"] == w["bracket"] and e["mode"] == w["mode"]
        assert e["mu"].real == w["re"] and e["mu"].imag == w["im"]
        assert e["mode_index"] == w["mode_index"]
        assert e["frequency"] == w["frequency"]
        assert e["found_by"] == w["found_by"]
        assert e["located"] is w["located"]


def test_neumann_pairs_unknown_are_masked(gp):
    """rho_bc = neumann: where track stops following the complex pairs (the JSON's null and pairs_complete
    false), the package masks them - never a count of -1 - and gives the same stop and reason."""
    args = ("zeta=3", "kappa=0.1", "rho_bc=neumann")
    want = cli_json("track", *args, "--vary", "kappa=0.02:1:8", "--hopf", "none")
    got = gp.track(vary={"kappa": (0.02, 1, 8)}, zeta=3, kappa=0.1, rho_bc="neumann")
    assert want["method"] == "dispersion" and want["pairs_complete"] is False
    assert any(s["complex_pairs"] is None for s in want["steps"])
    assert any(s["complex_pairs"] is not None for s in want["steps"])
    assert got["pairs_complete"] is False
    assert got["pairs_stop"] == want["pairs_stop"] and got["pairs_stop_reason"] == want["pairs_stop_reason"]
    for i, s in enumerate(want["steps"]):
        if s["complex_pairs"] is None:
            assert got["complex_pairs"].mask[i], i
        else:
            assert not got["complex_pairs"].mask[i] and int(got["complex_pairs"][i]) == s["complex_pairs"], i


def test_neumann_near_pairs(gp):
    """rho_bc = neumann: the pairs near the real roots' accumulation point mu* (complex_pairs_near, counted
    apart at each value) are the JSON's, masked where the JSON has null, and some are non-zero on this path
    (their values are checked against the refined pencil by spectrum.track_neumann_pairs)."""
    want = cli_json("track", "zeta=2", "rho_bc=neumann", "--vary", "kappa=0.05:1:8", "--hopf", "none")
    got = gp.track(vary={"kappa": (0.05, 1, 8)}, zeta=2, rho_bc="neumann")
    assert any(s["complex_pairs_near"] for s in want["steps"])
    assert got["pairs_edge_crossings"] == want["pairs_edge_crossings"]
    for i, s in enumerate(want["steps"]):
        if s["complex_pairs_near"] is None:
            assert got["complex_pairs_near"].mask[i], i
        else:
            assert not got["complex_pairs_near"].mask[i], i
            assert int(got["complex_pairs_near"][i]) == s["complex_pairs_near"], i


def test_neumann_event_columns(gp):
    """Every event names its 1-based column, or none (null / None) where its root joined no column - never
    column 0 (the JSON printed 0 for those before)."""
    args = ("zeta=2", "kappa=0.1", "rho_bc=neumann")
    want = cli_json("track", *args, "--vary", "zeta=0.4:2.3:8", "--hopf", "none")
    got = gp.track(vary={"zeta": (0.4, 2.3, 8)}, zeta=2, kappa=0.1, rho_bc="neumann")
    assert all(e["mode"] is None or 1 <= e["mode"] for e in want["events"])
    assert any(e["mode"] is None for e in want["events"])
    assert [e["mode"] for e in got["events"]] == [e["mode"] for e in want["events"]]

"""progress=: the callable is called through the library's gp_progress hook (a cffi callback) with the
run's own output times, level by level, and can cancel; what it raises never crosses into C but is
raised again after the call.  The references are independent of the progress code: the trajectory's
own times (r.t), its mesh-level count (the result's `levels`), the grid of the sweep."""
import threading

import numpy as np
import pytest


def test_simulate_accurate_reports_every_output_time_of_every_level(gp):
    seen = []
    r = gp.simulate("S1", t_end=20, scheme="accurate", tol=1e-4, progress=seen.append)
    nlev = int(r.mesh_levels)
    levels = [p.level for p in seen]
    assert levels == sorted(levels), "levels never go back"
    assert levels[0] == 1 and levels[-1] == nlev, (levels[-1], nlev)
    assert set(levels) == set(range(1, nlev + 1))
    for lev in set(levels):
        ts = np.array([p.t for p in seen if p.level == lev])
        assert np.all(np.diff(ts) > 0), "t increases within a level"
        # every output time after t = 0, exactly the rows of the run (the last level is the one returned)
        if lev == nlev:
            assert np.array_equal(ts, r.t[1:])
        assert ts[-1] == 20.0
    p = seen[-1]
    assert p.stage == "accurate scheme" and p.t_end == 20.0 and p.fraction == 1.0
    assert p.nodes >= 3 and p.dx > 0
    # each level's mesh is the last one's over a power of 2 (a halving, or a jump over levels that the
    # observed order says are not needed: src/stepper/run.c), and the last two levels are a plain halving
    # (the error estimate comes from it)
    dxs = [next(q.dx for q in seen if q.level == lev) for lev in range(1, nlev + 1)]
    ratios = [a / b for a, b in zip(dxs, dxs[1:])]
    assert all(q >= 2 and q == 2 ** round(np.log2(q)) for q in ratios), ratios
    assert ratios[-1] == 2 and dxs[-1] == r.dx, (ratios, dxs[-1], r.dx)


def test_paper_scheme_reports_the_rows(gp):
    seen = []
    r = gp.simulate("imposed-determinate", t_end=10, progress=lambda p: seen.append((p.stage, p.level, p.t)))
    assert {s for s, _, _ in seen} == {"paper scheme"} and {lv for _, lv, _ in seen} == {1}
    assert np.array_equal(np.array([t for _, _, t in seen]), r.t[1:])


def test_results_unchanged_by_a_callback(gp):
    a = gp.simulate("S1", t_end=20, scheme="accurate", tol=1e-4)
    b = gp.simulate("S1", t_end=20, scheme="accurate", tol=1e-4, progress=lambda p: None)
    assert np.array_equal(a.L, b.L) and np.array_equal(a.L_err, b.L_err)


def test_returning_true_cancels(gp):
    after = []

    def cb(p):
        if after or p.t >= 5:
            after.append(p.t)
            return True
        return None

    with pytest.raises(gp.Cancelled) as e:
        gp.simulate("S1", t_end=20, progress=cb)
    assert after == [after[0]], "no call after the cancellation"
    assert after[0] >= 5 and after[0] < 5.1
    assert e.value.status == "interrupted" and "cancelled by the progress callback" in str(e.value)
    # the library is usable afterwards, and its error record is clear
    assert gp.simulate("S1", t_end=1).t[-1] == 1.0


def test_truthy_but_not_true_does_not_cancel(gp):
    r = gp.simulate("imposed-determinate", t_end=2, progress=lambda p: 1)
    assert r.t[-1] == 2.0


def test_an_exception_stops_the_run_and_is_raised_again(gp):
    calls = []

    class Boom(Exception):
        pass

    def cb(p):
        calls.append(p.t)
        if p.level == 2:
            raise Boom("at level 2")

    with pytest.raises(Boom, match="at level 2"):
        gp.simulate("S1", t_end=20, scheme="accurate", tol=1e-4, progress=cb)
    assert len(calls) == 1001, "level 1's 1000 output times, then level 2 stopped at its first report"
    with pytest.raises(KeyboardInterrupt):  # BaseException too: nothing unwinds through C
        gp.simulate("S1", t_end=20, progress=lambda p: (_ for _ in ()).throw(KeyboardInterrupt()))
    assert gp.simulate("S1", t_end=1).t[-1] == 1.0


def test_not_callable(gp):
    with pytest.raises(gp.InputError, match="progress"):
        gp.simulate("S1", t_end=1, progress=3)


def test_validate_reports_growphase_own_run_and_cancels(gp):
    s = gp.simulate("imposed-determinate", t_end=20)
    seen = []
    v = gp.validate(s.t, s.L, "imposed-determinate", progress=seen.append)
    assert v.valid and seen and all(p.stage == "accurate scheme" for p in seen)
    assert max(p.level for p in seen) >= 3  # the accurate scheme runs 3 levels at least
    with pytest.raises(gp.Cancelled):
        gp.validate(s.t, s.L, "imposed-determinate", progress=lambda p: p.level == 2)


def test_run_reports_and_cancels_as_a_whole(gp):
    seen = []
    gp.run("S1", quick=True, progress=seen.append)
    assert seen and seen[-1].t == seen[-1].t_end
    with pytest.raises(gp.Cancelled):
        gp.run("S1", quick=True, progress=lambda p: True)


@pytest.mark.parametrize("jobs", [1, 2])
def test_sweep_points_done_of_n(gp, jobs):
    seen = []
    t = gp.sweep("imposed-determinate", vary={"sigma_b": (0.1, 0.5, 7)}, quantity="steady", table="dict", jobs=jobs,
                 progress=lambda p: seen.append((p.done, p.total, threading.current_thread() is threading.main_thread())))
    assert seen == [(k, 7, True) for k in range(1, 8)]
    assert len(t["sigma_b"]) == 7
    with pytest.raises(gp.Cancelled):
        gp.sweep("imposed-determinate", vary={"sigma_b": (0.1, 0.5, 40)}, quantity="steady", jobs=jobs,
                 progress=lambda p: p.done == 3)

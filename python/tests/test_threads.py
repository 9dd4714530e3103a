"""Models are immutable and thread-safe, and runs release the GIL: threads running one model or
several at once give, run for run, the bits of the same runs done one after another."""
from __future__ import annotations

import collections
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import csmp

THREADS = 4


@pytest.fixture(scope="module")
def models(msd_deck, fig4_01_deck, decks_dir, small_decks):
    return {
        "msd": csmp.load(msd_deck),
        "fig4_01": csmp.load(fig4_01_deck),
        "family": csmp.load(decks_dir / "analytic" / "family_param.csmp"),
        "decay": csmp.load(small_decks["decay"]),
    }


def outcome(model, sets):
    """Everything a run gives that must not depend on the threads: status, the CSV bytes, the
    listing, and every run's arrays."""
    r = model.run(set=sets)
    columns, data = r.table()
    return dict(status=r.status, csv=r.csv, listing=r.listing, columns=columns, data=data,
                runs=[(x.number, x.time, x.values, x.print_row, x.steps) for x in r.runs])


def assert_same(exact, got, want, what):
    assert got["status"] == want["status"], what
    assert got["csv"] == want["csv"], what
    assert got["listing"] == want["listing"], what
    assert got["columns"] == want["columns"], what
    exact.assert_bitwise(got["data"], want["data"], what)
    assert len(got["runs"]) == len(want["runs"]), what
    for (n1, t1, v1, p1, s1), (n2, t2, v2, p2, s2) in zip(got["runs"], want["runs"]):
        assert (n1, s1) == (n2, s2), what
        exact.assert_bitwise(t1, t2, f"{what} run {n1} TIME")
        exact.assert_bitwise(v1, v2, f"{what} run {n1} values")
        np.testing.assert_array_equal(p1, p2)


def test_threads_running_one_model(exact, models):
    m = models["fig4_01"]
    tasks = [{"QC": 200.0 + 25.0 * (k % 5)} for k in range(16)]
    serial = [outcome(m, s) for s in tasks]
    with ThreadPoolExecutor(THREADS) as pool:
        threaded = list(pool.map(lambda s: outcome(m, s), tasks))
    for k, (got, want) in enumerate(zip(threaded, serial)):
        assert_same(exact, got, want, f"fig4_01 task {k} {tasks[k]}")
    # The overrides did reach the runs: QC=200 and QC=300 differ.
    assert serial[0]["csv"] != serial[4]["csv"]
    # And the same override gives the same bytes each time.
    assert all(serial[k]["csv"] == serial[k % 5]["csv"] for k in range(16))


def test_threads_running_several_models_with_different_overrides(exact, models):
    tasks = []
    for k in range(6):
        tasks.append(("msd", {"K": 4.0 + k, "C": 0.5 + 0.1 * k}))
        tasks.append(("fig4_01", {"QC": 180.0 + 40.0 * k, "PS": 900.0 + 20.0 * k}))
        tasks.append(("family", {"FINTIM": 1.0 + 0.5 * k}))
        tasks.append(("decay", {"K": 0.5 * (k + 1), "X0": float(k)}))
    serial = [outcome(models[name], s) for name, s in tasks]
    with ThreadPoolExecutor(THREADS) as pool:
        futures = [pool.submit(outcome, models[name], s) for name, s in tasks]
        threaded = [f.result() for f in futures]
    for (name, s), got, want in zip(tasks, threaded, serial):
        assert_same(exact, got, want, f"{name} {s}")
    assert len({o["csv"] for o in serial}) == len(tasks)  # every task is a different run


def test_threads_translating_and_running_at_once(exact, msd_deck, fig4_01_deck, small_decks):
    paths = [msd_deck, fig4_01_deck, small_decks["decay"], small_decks["two_prints"]] * 3
    serial = [outcome(csmp.load(p), {}) for p in paths]
    with ThreadPoolExecutor(THREADS) as pool:
        threaded = list(pool.map(lambda p: outcome(csmp.load(p), {}), paths))
    for p, got, want in zip(paths, threaded, serial):
        assert_same(exact, got, want, p)


def test_sweeps_from_several_threads(exact, models):
    m = models["msd"]
    grid = {"K": "4:16:4", "C": [0.5, 1.2]}
    alone = csmp.sweep(m, grid=grid, jobs=2)
    with ThreadPoolExecutor(3) as pool:
        frames = list(pool.map(lambda _: csmp.sweep(m, grid=grid, jobs=2), range(3)))
    for df in frames:
        assert df.equals(alone)
        exact.assert_bitwise(exact.frame_numbers(df), exact.frame_numbers(alone), "sweep")
        assert df.attrs["summary"].equals(alone.attrs["summary"])


def test_the_gil_is_released_while_a_model_runs(fig4_01_deck):
    """A Python thread keeps running while another thread is inside Model.run.

    The ticker sleeps 1 ms at a time: each wake-up must take the GIL again. It counts the
    wake-ups that begin and end inside one and the same run (the runner's flag says which
    run is in progress). Were the GIL held through a run, no wake-up could complete inside it
    but at its edges (the moments between setting the flag and entering the run, or leaving
    it and clearing the flag): at most one per run. Released, a run of some hundredths of a
    second holds dozens. The runner repeats runs until one held 5 wake-ups (or gives up after 20):
    no threshold of time, only of counts."""
    m = csmp.load(fig4_01_deck)
    state = {"run": 0, "running": False}
    inside = collections.Counter()
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            run, running = state["run"], state["running"]
            time.sleep(0.001)
            if running and state["running"] and state["run"] == run:
                inside[run] += 1

    t = threading.Thread(target=ticker, daemon=True)
    t.start()
    runs = 0
    try:
        for k in range(1, 21):
            state["run"], state["running"] = k, True
            r = m.run(set={"FINTIM": 40.0}, listing=False)
            state["running"] = False
            runs = k
            assert r.ok and r.runs[0].end_time == 40.0
            if max(inside.values(), default=0) >= 5:
                break
    finally:
        stop.set()
        t.join()
    best = max(inside.values(), default=0)
    assert best >= 5, (f"the ticker completed at most {best} wake-ups inside one of {runs} "
                       f"runs: Model.run seems to hold the GIL ({dict(inside)})")


def test_two_threads_run_long_models_at_once(exact, fig4_01_deck):
    """Two long runs in two threads (the GIL released by both): the results are the serial
    ones. (No claim of speed: the machine may be busy.)"""
    m = csmp.load(fig4_01_deck)
    sets = [{"FINTIM": 20.0, "QC": 250.0}, {"FINTIM": 20.0, "QC": 350.0}]
    serial = [outcome(m, s) for s in sets]
    barrier = threading.Barrier(2)

    def go(s):
        barrier.wait()
        return outcome(m, s)

    with ThreadPoolExecutor(2) as pool:
        threaded = list(pool.map(go, sets))
    for s, got, want in zip(sets, threaded, serial):
        assert_same(exact, got, want, str(s))


def test_ctrl_c_stops_a_long_sweep_and_a_long_run(fig4_01_deck):
    """KeyboardInterrupt (Ctrl-C in a notebook) reaches a sweep and a run while they run
    without the GIL: no case is started after it, and it is raised to the caller."""
    import _thread
    import time

    m = csmp.load(fig4_01_deck)
    # 100,000 cases would take minutes; the interrupt comes after 0.3 s.
    timer = threading.Timer(0.3, _thread.interrupt_main)
    started = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        csmp.sweep(m, grid={"QC": "200:400:1000", "PS": "800:1000:100"}, jobs=2)
    assert time.monotonic() - started < 60
    timer.join()
    # A run of 4,000 simulated seconds (about 10 s of work) is stopped too.
    timer = threading.Timer(0.3, _thread.interrupt_main)
    started = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        m.run(set={"FINTIM": 4000.0}, listing=False)
    assert time.monotonic() - started < 60
    timer.join()
    # The model is still good afterwards.
    assert m.run(listing=False).ok

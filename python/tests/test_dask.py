"""csmp.sweep on a Dask cluster (two worker processes): models travel by pickle (translated
again on each worker), the chunks come back in order, and the frame is the threaded sweep's,
bit for bit."""
from __future__ import annotations

import pickle
import sys
import warnings

import numpy as np
import pytest

import csmp

distributed = pytest.importorskip("distributed")
cloudpickle = pytest.importorskip("cloudpickle")

# Tornado (under distributed 2022.12) warns of its own event-loop calls.
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


@pytest.fixture(scope="module")
def client():
    with warnings.catch_warnings():
        # The scheduler's HTTP routes fall back to another port when 8787 is taken.
        warnings.simplefilter("ignore", UserWarning)
        cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                           dashboard_address=None)
    c = distributed.Client(cluster)
    # The workers unpickle this module's functions by value (they cannot import it).
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    try:
        yield c
    finally:
        cloudpickle.unregister_pickle_by_value(sys.modules[__name__])
        c.close()
        cluster.close()


def assert_same_sweep(exact, got, want, what):
    assert got.equals(want), what
    assert list(got.columns) == list(want.columns)
    assert (got.dtypes == want.dtypes).all()
    exact.assert_bitwise(exact.frame_numbers(got), exact.frame_numbers(want), what)
    gs, ws = got.attrs["summary"], want.attrs["summary"]
    assert gs.equals(ws), f"{what}: summary"
    numeric = [c for c in ws.columns if c not in ("STATUS", "FINISH", "MESSAGE")]
    exact.assert_bitwise(exact.frame_numbers(gs, numeric), exact.frame_numbers(ws, numeric),
                         f"{what}: summary")
    for c in ("STATUS", "FINISH", "MESSAGE"):
        assert list(gs[c]) == list(ws[c])


def test_the_workers_are_processes(client):
    info = client.scheduler_info()["workers"]
    assert len(info) == 2
    assert all(w["nthreads"] == 1 for w in info.values())


def test_fa18_sweep_on_the_cluster_equals_the_threads(client, exact, fig4_01_deck):
    m = csmp.load(fig4_01_deck)
    grid = {"QC": "200:400:4", "PS": [900.0, 1000.0]}  # 8 cases
    threaded = csmp.sweep(m, grid=grid, jobs=2)
    on_dask = csmp.sweep(m, grid=grid, client=client)
    assert len(threaded.attrs["summary"]) == 8
    assert_same_sweep(exact, on_dask, threaded, "fig4_01")
    # Any chunking: one chunk, one per case.
    for chunks in (1, 8):
        assert_same_sweep(exact, csmp.sweep(m, grid=grid, client=client, chunks=chunks),
                          threaded, f"fig4_01 chunks={chunks}")


def test_mass_spring_damper_on_the_cluster(client, exact, msd_deck):
    m = csmp.load(msd_deck)
    grid = {"K": "4:16:5", "C": [0.5, 1.2]}
    assert_same_sweep(exact, csmp.sweep(m, grid=grid, client=client, chunks=3),
                      csmp.sweep(m, grid=grid, jobs=1), "msd grid")
    dists = {"K": "U(4,16)", "C": "N(1.2,0.2)"}
    assert_same_sweep(exact,
                      csmp.sweep(m, distributions=dists, samples=7, seed=3, client=client),
                      csmp.sweep(m, distributions=dists, samples=7, seed=3, jobs=2), "msd draws")


def test_failing_cases_on_the_cluster(client, exact, small_decks, msd_deck):
    # The loop budget travels with the model: cases 2 and 3 fail on the workers too.
    m = csmp.load(small_decks["loop"], loop_budget=10000)
    grid = {"N": [0, 1, 2, 0]}
    on_dask = csmp.sweep(m, grid=grid, client=client, chunks=4)
    assert list(on_dask.attrs["summary"].STATUS) == ["ok", "failed", "failed", "ok"]
    assert_same_sweep(exact, on_dask, csmp.sweep(m, grid=grid, jobs=2), "loop")
    # A case refused (DELT=0) has no run: its summary row's RUN is NA on both.
    msd = csmp.load(msd_deck)
    assert_same_sweep(exact, csmp.sweep(msd, grid={"DELT": [0.0, 0.01]}, client=client),
                      csmp.sweep(msd, grid={"DELT": [0.0, 0.01]}, jobs=2), "DELT=0")


def test_a_translated_model_with_its_files_on_the_cluster(client, exact):
    main = "INCLUDE sub/part.csmp\nTIMER FINTIM=1.0, PRDEL=0.25\nPRINT Y\nEND\nSTOP\n"
    part = "PARAMETER K=2.0\n      Y = INTGRL(1.0, -K*Y)\n"
    m = csmp.translate(main, "dir/main.csmp", files={"dir/sub/part.csmp": part})
    grid = {"K": "0.5:4:8"}
    assert_same_sweep(exact, csmp.sweep(m, grid=grid, client=client),
                      csmp.sweep(m, grid=grid, jobs=2), "translated")


def run_csv(model, sets):
    """On a worker: the model (unpickled there) run; its CSV and its file."""
    r = model.run(set=sets)
    return r.csv, model.file


def test_models_pickle(client, fig4_01_deck, msd_deck):
    for m, sets in ((csmp.load(fig4_01_deck), {"QC": 320.0}),
                    (csmp.load(msd_deck, set={"C": 0.3}), {"K": 5.0})):
        here = m.run(set=sets).csv
        back = pickle.loads(pickle.dumps(m))
        assert back.ok and back.file == m.file
        assert back.run(set=sets).csv == here
        assert back.parameters.keys() == m.parameters.keys()
        # In another process: the same bytes.
        csv_there, file_there = client.submit(run_csv, m, sets, pure=False).result()
        assert (csv_there, file_there) == (here, m.file)


def test_the_chunks_return_in_case_order(client, msd_deck):
    m = csmp.load(msd_deck)
    df = csmp.sweep(m, grid={"K": "1:20:20"}, client=client, chunks=7)
    cases = df.CASE.to_numpy()
    assert (np.diff(cases) >= 0).all() and set(cases) == set(range(1, 21))
    assert list(df.attrs["summary"].CASE) == [c for c in range(1, 21) for _ in (1, 2)]

"""csmp.CancelToken: a run or a sweep in another thread (which Ctrl-C does not reach) is
stopped from any thread; the run returns what it made so far with status 'interrupted'."""
from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor

import pytest

import csmp

# 1.28e8 RKSFX steps (DELT 2**-7 to FINTIM 1e6; about 16 s of work): still running when it is
# cancelled 0.3 s after its start. PRDEL 8 is a multiple of DELT, so every print time is a step
# and a run to an earlier FINTIM takes the very same steps.
LONG_DECK = """PARAMETER K=1.0E-3
      X = INTGRL(1.0, -K*X)
TIMER FINTIM=1.0E6, PRDEL=8.0, DELT=0.0078125
METHOD RKSFX
PRINT X
END
STOP
"""


@pytest.fixture(scope="module")
def long_model():
    return csmp.translate(LONG_DECK, "long.csmp")


def cancel_later(token, seconds=0.3):
    t = threading.Timer(seconds, token.cancel)
    t.start()
    return t


def test_a_run_in_another_thread_is_cancelled(exact, long_model):
    token = csmp.CancelToken()
    assert not token.cancelled
    with ThreadPoolExecutor(1) as pool:
        future = pool.submit(long_model.run, listing=False, cancel=token)
        cancel_later(token).join()
        r = future.result(timeout=120)
    assert token.cancelled
    assert r.status == "interrupted" and not r.ok
    run = r.runs[0]
    assert 0 < run.end_time < 1.0e6, run.end_time
    assert r.interrupted_at.startswith("run 1 stopped at TIME="), r.interrupted_at
    assert float(r.interrupted_at.split("TIME=")[1]) == run.end_time
    # The output so far is genuine: a run to its last print time, not cancelled, has the same
    # rows to the bit (the same fixed steps).
    last = float(run.time[-1])
    assert len(run.time) > 1 and last <= run.end_time
    whole = long_model.run(set={"FINTIM": last}, listing=False)
    assert whole.ok and whole.runs[0].end_time == last
    exact.assert_bitwise(run.time, whole.runs[0].time, "TIME")
    exact.assert_bitwise(run.values, whole.runs[0].values, "X")


def test_a_cancelled_run_is_returned_even_with_check(long_model):
    token = csmp.CancelToken()
    token.cancel()  # before the run: it stops before its first step
    r = long_model.run(listing=False, cancel=token)  # check=True: no RunError
    assert r.status == "interrupted"
    assert len(r.runs) == 0  # nothing ran


def test_a_token_stops_a_sweep_in_another_thread(exact, long_model):
    token = csmp.CancelToken()
    grid = {"K": "0.001:0.002:6"}
    with ThreadPoolExecutor(1) as pool:
        future = pool.submit(csmp.sweep, long_model, grid=grid, jobs=2, cancel=token)
        cancel_later(token).join()
        df = future.result(timeout=120)
    summary = df.attrs["summary"]
    assert list(summary["CASE"]) == list(range(1, 7))  # every case is in the summary
    # At most two cases were running (jobs=2): stopped before FINTIM; the others never
    # started (RUN is <NA>). Every case is 'cancelled'; none ran to its end.
    assert set(summary["STATUS"]) == {"cancelled"}, summary[["CASE", "STATUS"]]
    ran = summary[summary["RUN"].notna()]
    assert len(ran) <= 2
    assert ((ran["END_TIME"] > 0) & (ran["END_TIME"] < 1.0e6)).all(), ran
    assert set(df["CASE"]) <= set(ran["CASE"])  # rows only of the cases that ran


def test_a_token_that_is_not_cancelled_changes_nothing(exact, small_decks):
    m = csmp.load(small_decks["decay"])
    token = csmp.CancelToken()
    with_token = m.run(cancel=token)
    plain = m.run()
    assert with_token.ok and with_token.interrupted_at == ""
    assert with_token.csv == plain.csv and with_token.listing == plain.listing
    a = csmp.sweep(m, grid={"K": [0.5, 1.0]}, jobs=2, cancel=token)
    b = csmp.sweep(m, grid={"K": [0.5, 1.0]}, jobs=2)
    assert a.equals(b) and a.attrs["summary"].equals(b.attrs["summary"])


def test_cancel_must_be_a_token(small_decks):
    m = csmp.load(small_decks["decay"])
    with pytest.raises(TypeError, match="cancel must be a csmp.CancelToken"):
        m.run(cancel=True)
    with pytest.raises(TypeError, match="cancel must be a csmp.CancelToken"):
        csmp.sweep(m, grid={"K": [1.0]}, cancel=threading.Event())
    with pytest.raises(ValueError, match="cancel= stops a sweep on threads"):
        csmp.sweep(m, grid={"K": [1.0]}, cancel=csmp.CancelToken(), client=object())

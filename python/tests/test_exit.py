"""A run (or a sweep) in a daemon thread when the interpreter exits: Python ends such a thread
by unwinding it when it wants the GIL back, which used to destroy a joinable std::thread
(std::terminate: "terminate called without an active exception", exit status 134). Now csmp's
atexit hook cancels every running worker and waits for it, and the process exits normally.

Each case runs in a subprocess of its own; a deck that takes about 16 s to finish (1.28e8
RKSFX steps) makes sure the run is still going when the main thread ends."""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

# 1.28e8 steps of DELT 2**-7 to FINTIM 1e6: seconds of work, far more than the 0.3 s the
# scripts wait before exiting.
LONG_DECK = """PARAMETER K=1.0E-3
      X = INTGRL(1.0, -K*X)
TIMER FINTIM=1.0E6, PRDEL=8.0, DELT=0.0078125
METHOD RKSFX
PRINT X
END
STOP
"""

PRELUDE = textwrap.dedent(f"""
    import atexit, threading, time
    LONG_DECK = {LONG_DECK!r}
""")


def run_script(body: str) -> subprocess.CompletedProcess:
    code = PRELUDE + textwrap.dedent(body)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120, env=dict(os.environ))


def assert_clean_exit(p: subprocess.CompletedProcess) -> None:
    assert "terminate called" not in p.stderr, p.stderr
    assert p.returncode == 0, f"exit status {p.returncode}\nstdout:\n{p.stdout}\nstderr:\n{p.stderr}"


def test_a_daemon_thread_inside_model_run_at_exit():
    # The atexit function registered before `import csmp` runs after csmp's hook: it waits for
    # the daemon thread to report what its run returned. 'interrupted', with an end before
    # FINTIM, shows that the run was under way at exit and that the hook cancelled it.
    p = run_script("""
        seen = {}
        done = threading.Event()
        def report():
            done.wait(60)
            print("status", seen.get("status"), "ended before FINTIM", seen.get("early"))
        atexit.register(report)
        import csmp
        m = csmp.translate(LONG_DECK)
        started = threading.Event()
        def work():
            started.set()
            r = m.run(listing=False, check=False)
            seen["status"] = r.status
            seen["early"] = bool(r.runs) and r.runs[0].end_time < 1.0e6
            done.set()
        threading.Thread(target=work, daemon=True).start()
        started.wait()
        time.sleep(0.3)
    """)
    assert_clean_exit(p)
    assert "status interrupted ended before FINTIM True" in p.stdout, p.stdout + p.stderr


def test_a_daemon_thread_inside_a_sweep_at_exit():
    p = run_script("""
        import csmp
        m = csmp.translate(LONG_DECK)
        started = threading.Event()
        def work():
            started.set()
            csmp.sweep(m, grid={"K": "0.001:0.002:8"}, jobs=2)
        threading.Thread(target=work, daemon=True).start()
        started.wait()
        time.sleep(0.3)
        print("exiting")
    """)
    assert_clean_exit(p)
    assert "exiting" in p.stdout


def test_daemon_threads_running_short_runs_one_after_another_at_exit():
    # Four threads forever starting runs of a few microseconds: at exit some are between
    # runs, some inside one, some taking the GIL back after one (where Python unwinds them).
    # A run after the hook raises RuntimeError, which the threads end on.
    for attempt in range(5):
        p = run_script("""
            import csmp
            m = csmp.translate(LONG_DECK.replace("FINTIM=1.0E6", "FINTIM=1.0"))
            def loop():
                try:
                    while True:
                        m.run(listing=False)
                except RuntimeError:
                    pass
            for _ in range(4):
                threading.Thread(target=loop, daemon=True).start()
            time.sleep(0.2)
        """)
        assert_clean_exit(p)


def test_no_run_starts_once_the_exit_hook_ran():
    p = run_script("""
        import csmp
        m = csmp.translate(LONG_DECK.replace("FINTIM=1.0E6", "FINTIM=1.0"))
        assert m.run(listing=False).ok
        csmp._csmp._exit_hook()      # what atexit calls
        try:
            m.run(listing=False)
        except RuntimeError as e:
            print("refused:", e)
    """)
    assert_clean_exit(p)
    assert "refused: csmp: the Python interpreter is exiting" in p.stdout, p.stdout + p.stderr

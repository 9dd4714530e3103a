#!/usr/bin/env python3
"""Runs pytest; exits 77 (CTest: skipped) when no test ran and at least one was skipped.

    python3 python/tests/run_pytest.py [PYTEST ARGUMENTS...]

pytest exits 0 when every test of a file is skipped (test_mpi.py without mpirun), or 5 ("no
tests collected") when the whole module is (test_dask.py without python3-distributed), so CTest
would report Passed, or Failed, for a file that checked nothing.
tests/CMakeLists.txt runs each test file through this script with SKIP_RETURN_CODE 77. In
every other case the exit status is pytest's own: 0 when a test ran and none failed, 1 when
one failed, 5 when nothing was collected and nothing skipped, and so on.

A test "ran" when its call phase ran: passed, failed, xfailed or xpassed. A test skipped at
set-up or inside its body, and a module skipped while collected (pytest.importorskip at module
level), count as skipped.
"""
from __future__ import annotations

import sys

import pytest

SKIPPED = 77  # CTest's SKIP_RETURN_CODE for these tests (and Automake's convention)


class Outcomes:
    """A pytest plugin that counts the tests that ran and the ones that were skipped."""

    def __init__(self) -> None:
        self.ran = 0
        self.skipped = 0

    def pytest_collectreport(self, report) -> None:
        if report.skipped:
            self.skipped += 1

    def pytest_runtest_logreport(self, report) -> None:
        # An xfailed test is reported as skipped, with `wasxfail`: it ran.
        if report.skipped and not hasattr(report, "wasxfail"):
            self.skipped += 1
        elif report.when == "call":
            self.ran += 1


def main(argv: list[str]) -> int:
    outcomes = Outcomes()
    status = int(pytest.main(argv, plugins=[outcomes]))
    # A module skipped while collected leaves no test items: pytest then says 5 (no tests
    # collected) though it reports "1 skipped".
    finished = status in (int(pytest.ExitCode.OK), int(pytest.ExitCode.NO_TESTS_COLLECTED))
    if finished and outcomes.ran == 0 and outcomes.skipped > 0:
        print(f"run_pytest: no test ran, {outcomes.skipped} skipped: exit {SKIPPED} "
              f"(CTest: Skipped)")
        return SKIPPED
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

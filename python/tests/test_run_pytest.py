"""run_pytest.py, the wrapper CTest runs each test file with: exit 77 (Skipped) exactly when
no test ran and at least one was skipped; pytest's own exit status otherwise (0 passed,
1 a failure, 5 nothing collected: pytest.ExitCode)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

WRAPPER = Path(__file__).resolve().with_name("run_pytest.py")

# name -> (the test file's text, the exit status the wrapper must give)
CASES = {
    "module_skipped": (
        "import pytest\n"
        "pytest.importorskip('csmp_no_such_module')\n"
        "def test_a():\n    pass\n", 77),
    "all_skipped": (
        "import pytest\n"
        "@pytest.mark.skipif(True, reason='hidden dependency')\n"
        "def test_a():\n    pass\n"
        "def test_b():\n    pytest.skip('skipped in the body')\n", 77),
    "one_passed_one_skipped": (
        "import pytest\n"
        "def test_a():\n    pass\n"
        "@pytest.mark.skip(reason='hidden dependency')\n"
        "def test_b():\n    pass\n", 0),
    "one_failed_one_skipped": (
        "import pytest\n"
        "def test_a():\n    assert 1 == 2\n"
        "@pytest.mark.skip(reason='hidden dependency')\n"
        "def test_b():\n    pass\n", 1),
    # An expected failure ran: the file checked something, so it is not Skipped.
    "xfailed_and_skipped": (
        "import pytest\n"
        "@pytest.mark.xfail(reason='known')\n"
        "def test_a():\n    assert False\n"
        "@pytest.mark.skip(reason='hidden dependency')\n"
        "def test_b():\n    pass\n", 0),
    "nothing_collected": ("X = 1\n", 5),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_exit_status(name, tmp_path):
    text, expected = CASES[name]
    f = tmp_path / f"test_{name}.py"
    f.write_text(text)
    # In tmp_path, away from python/tests: its conftest.py does not apply.
    p = subprocess.run([sys.executable, str(WRAPPER), "-q", "-p", "no:cacheprovider", str(f)],
                       cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert p.returncode == expected, f"{name}: exit {p.returncode}\n{p.stdout}\n{p.stderr}"
    assert ("run_pytest: no test ran" in p.stdout) == (expected == 77), p.stdout

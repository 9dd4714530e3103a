"""Fixtures of csmp's Python tests (python/tests).

CTest runs each test_*.py with pytest from the build folder, with PYTHONPATH (the built
package), CSMP_EXE (the csmp CLI), CSMP_SOURCE_DIR (the repository), CSMP_CACHE_DIR and the
Open MPI variables in the environment. By hand:

    cd build && PYTHONPATH=$PWD/python python3 -m pytest -q -p no:cacheprovider ../python/tests

Without CSMP_EXE the CLI is <repo>/build/csmp; without CSMP_SOURCE_DIR the repository is the
folder two above this one. Every output goes to pytest's tmp_path.

The comparisons are exact: a number in a CSV file is written shortest round-trip, so float()
of its text is the very double the run computed, and the tests compare the bits (NaN where a
cell is empty).
"""
from __future__ import annotations

import csv
import io
import os
import subprocess
import sys
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
import pytest

REPO = Path(os.environ.get("CSMP_SOURCE_DIR") or Path(__file__).resolve().parents[2]).resolve()
EXE = Path(os.environ.get("CSMP_EXE") or REPO / "build" / "csmp").resolve()

# By hand, without PYTHONPATH: the package built next to the CLI (build/python).
try:
    import csmp  # noqa: F401
except ImportError:  # pragma: no cover - CTest sets PYTHONPATH
    _built = str(EXE.parent / "python")
    sys.path.insert(0, _built)
    # Subprocesses (Dask's workers, notebook kernels) find it too.
    os.environ["PYTHONPATH"] = os.pathsep.join(
        p for p in (_built, os.environ.get("PYTHONPATH", "")) if p)
    import csmp  # noqa: F401

# Open MPI refuses to run as root without these (containers); CTest sets them too.
MPI_ENV = {
    "OMPI_ALLOW_RUN_AS_ROOT": "1",
    "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
    "OMPI_MCA_btl_vader_single_copy_mechanism": "none",
}
for _k, _v in MPI_ENV.items():
    os.environ.setdefault(_k, _v)
os.environ.setdefault("MPLBACKEND", "Agg")


# Paths ------------------------------------------------------------------------------------

@pytest.fixture(scope="session")
def repo() -> Path:
    """The repository (CSMP_SOURCE_DIR)."""
    return REPO


@pytest.fixture(scope="session")
def exe() -> Path:
    """The csmp CLI (CSMP_EXE)."""
    if not EXE.exists():
        pytest.skip(f"the csmp CLI {EXE} is not built")
    return EXE


@pytest.fixture(scope="session")
def msd_deck(repo) -> str:
    """examples/mass_spring_damper.csmp: two runs (K=8, then K=18), PRINT F, X, XD, XC, ERR."""
    return str(repo / "examples" / "mass_spring_damper.csmp")


@pytest.fixture(scope="session")
def fig4_01_deck(repo) -> str:
    """examples/fa18/fig4_01.csmp: the F/A-18 lateral law (INCLUDEs models/fa18/fa18.csmp)."""
    return str(repo / "examples" / "fa18" / "fig4_01.csmp")


@pytest.fixture(scope="session")
def decks_dir(repo) -> Path:
    return repo / "tests" / "decks"


# The CLI ----------------------------------------------------------------------------------

def _run_cli(args: Sequence[str], cwd: Optional[os.PathLike] = None,
             env: Optional[Dict[str, str]] = None, check: Optional[int] = 0,
             prefix: Sequence[str] = ()) -> subprocess.CompletedProcess:
    full_env = dict(os.environ)
    full_env.update(MPI_ENV)
    full_env.update(env or {})
    cmd = [*prefix, str(EXE), *[str(a) for a in args]]
    p = subprocess.run(cmd, cwd=cwd, env=full_env, capture_output=True, text=True, timeout=300)
    if check is not None and p.returncode != check:
        raise AssertionError(f"{' '.join(cmd)}: exit {p.returncode} (expected {check})\n"
                             f"stdout:\n{p.stdout[-4000:]}\nstderr:\n{p.stderr[-4000:]}")
    return p


@pytest.fixture(scope="session")
def cli(exe):
    """cli(args, cwd=None, env=None, check=0, prefix=()): runs `csmp ARGS` (after `prefix`,
    e.g. mpirun -n 2); asserts its exit status is `check` (None: any) and returns the
    CompletedProcess (text stdout and stderr)."""
    return _run_cli


# Exact CSV comparison ---------------------------------------------------------------------

def read_csv_text(text: str) -> Tuple[List[str], List[List[str]]]:
    rows = list(csv.reader(io.StringIO(text, newline="")))
    return rows[0], rows[1:]


def read_csv(path: os.PathLike) -> Tuple[List[str], List[List[str]]]:
    """(header, rows of cells as text) of a CSV file csmp wrote."""
    with open(path, newline="") as f:
        return read_csv_text(f.read())


def numbers(rows: List[List[str]], columns: Optional[Sequence[int]] = None) -> np.ndarray:
    """The cells as doubles (float() of the text: exact for csmp's shortest round-trip
    numbers); an empty cell is NaN."""
    if not rows:
        return np.empty((0, len(columns) if columns is not None else 0))
    cols = range(len(rows[0])) if columns is None else columns
    return np.array([[float(r[c]) if r[c] != "" else np.nan for c in cols] for r in rows],
                    dtype=float)


def as_float(series) -> np.ndarray:
    """A DataFrame column (float64, int64 or pandas' nullable Int64) as doubles, NaN for NA."""
    return series.to_numpy(dtype=float, na_value=np.nan)


def frame_numbers(df, columns: Optional[Sequence[str]] = None) -> np.ndarray:
    cols = list(df.columns) if columns is None else list(columns)
    if not cols:
        return np.empty((len(df), 0))
    return np.column_stack([as_float(df[c]) for c in cols]) if len(df) else \
        np.empty((0, len(cols)))


def assert_bitwise(actual, expected, what: str = "") -> None:
    """The same shape, NaN in the same cells, and every other cell the same 64 bits (so
    -0.0 is not 0.0)."""
    a = np.ascontiguousarray(np.asarray(actual, dtype=np.float64))
    e = np.ascontiguousarray(np.asarray(expected, dtype=np.float64))
    assert a.shape == e.shape, f"{what}: shape {a.shape} != {e.shape}"
    an, en = np.isnan(a), np.isnan(e)
    if not np.array_equal(an, en):
        where = np.argwhere(an != en)[:5]
        raise AssertionError(f"{what}: NaN in different cells, e.g. {where.tolist()}")
    ab = np.where(an, np.uint64(0), a.view(np.uint64))
    eb = np.where(en, np.uint64(0), e.view(np.uint64))
    if not np.array_equal(ab, eb):
        where = np.argwhere(ab != eb)[:5]
        detail = ", ".join(f"{tuple(i)}: {a[tuple(i)]!r} != {e[tuple(i)]!r}" for i in where)
        raise AssertionError(f"{what}: {int((ab != eb).sum())} cells differ: {detail}")


def assert_frame_matches_csv(df, header: List[str], rows: List[List[str]],
                             text_columns: Sequence[str] = (), what: str = "") -> None:
    """A DataFrame (csmp.sweep's, Result.to_dataframe()'s, the summary) equals a CSV file of
    the CLI: the same columns in order, the numbers bit for bit (empty cell: NaN/NA), the
    text columns string for string."""
    assert list(df.columns) == header, f"{what}: columns {list(df.columns)} != {header}"
    assert len(df) == len(rows), f"{what}: {len(df)} rows != {len(rows)}"
    numeric = [c for c in header if c not in text_columns]
    idx = [header.index(c) for c in numeric]
    assert_bitwise(frame_numbers(df, numeric), numbers(rows, idx), what)
    for c in text_columns:
        j = header.index(c)
        assert list(df[c]) == [r[j] for r in rows], f"{what}: column {c} differs"


@pytest.fixture(scope="session")
def exact():
    """Helpers of exact comparison: read_csv, read_csv_text, numbers, frame_numbers,
    as_float, assert_bitwise, assert_frame_matches_csv."""
    class Exact:
        pass
    e = Exact()
    for f in (read_csv, read_csv_text, numbers, frame_numbers, as_float, assert_bitwise,
              assert_frame_matches_csv):
        setattr(e, f.__name__, staticmethod(f))
    return e


# Small decks written for the tests --------------------------------------------------------

# dX/dt = -K*X, X(0) = X0, two runs (the second to FINTIM 2), RANGE X: the summary has
# X_MIN/X_MAX (tests/unit/sweep_test.cpp's deck).
DECAY_DECK = """PARAMETER K=1.0, X0=1.0
      X = INTGRL(X0, -K*X)
TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.125
METHOD RKSFX
PRINT X
RANGE X
END
TIMER FINTIM=2.0
END
STOP
"""

# A FORTRAN loop that never ends for N > 0: with a small loop budget the run fails at TIME 0.
LOOP_DECK = """PARAMETER N=0.0
NOSORT
      I = 0.0
   10 I = I + 1.0
      IF (N .GT. 0.0 .AND. I .GT. 0.0) GO TO 10
      Y = I + N
TIMER FINTIM=1.0, PRDEL=0.5
PRINT Y
END
STOP
"""

# Two runs that PRINT different variables: the CSV has empty cells (NaN).
TWO_PRINTS_DECK = """PARAMETER K=1.0
      Y = INTGRL(1.0, -K*Y)
      Z = 2.0*Y
TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.125
METHOD RKSFX
PRINT Y
END
PARAMETER K=2.0
PRINT Z
END
STOP
"""


@pytest.fixture(scope="session")
def small_decks(tmp_path_factory) -> Dict[str, str]:
    """The decks above written to files: name ('decay', 'loop', 'two_prints') -> path."""
    d = tmp_path_factory.mktemp("decks")
    out = {}
    for name, text in (("decay", DECAY_DECK), ("loop", LOOP_DECK),
                       ("two_prints", TWO_PRINTS_DECK)):
        p = d / f"{name}.csmp"
        p.write_text(text)
        out[name] = str(p)
    return out

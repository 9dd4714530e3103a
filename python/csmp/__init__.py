"""csmp: IBM CSMP simulation decks, run from Python.

    import csmp
    m = csmp.load("examples/fa18/fig4_01.csmp")          # csmp.DeckError if it has errors
    r = m.run(set={"QC": 300.0})                          # csmp.RunError if a run fails
    r.runs[0].column("RSTDEF")                            # a NumPy array
    r.to_dataframe()                                      # RUN, TIME, PRINT variables
    df = csmp.sweep(m, grid={"QC": "200:400:5"}, jobs=2)  # one row per case and print time

Models are immutable and thread-safe; every translation and run releases the GIL. A sweep
runs on threads of this process, or on a Dask cluster (client=...). The CLI's
`csmp sweep` runs the same cases with the same numbers (and under MPI).
"""
from __future__ import annotations

import errno
import hashlib
import math
import numbers
import os
import threading
from typing import Any, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np

from . import _csmp
from ._csmp import CancelToken, DataValue, Message, RangeValue, Run  # noqa: F401  (re-exported)

__version__ = _csmp.__version__

__all__ = [
    "DeckError", "DeckFileNotFoundError", "RunError", "Model", "Result", "load", "translate", "sweep", "plan",
    "Message", "DataValue", "RangeValue", "Run", "CancelToken", "load_native_module",
]

try:  # pandas is optional: DataFrames when it is there
    import pandas as _pd
except ImportError:  # pragma: no cover - Debian's python3-pandas is installed by tools/setup
    _pd = None


class DeckError(Exception):
    """A deck that does not translate. `messages`: every diagnostic (csmp.Message: file,
    line, column, card, message); str(): them all as the CLI prints them."""

    def __init__(self, messages: List[Message], text: str):
        super().__init__(text)
        self.messages = messages
        errors = [m for m in messages if m.severity == "error"]
        first = errors[0] if errors else None
        self.file = first.file if first else ""
        self.line = first.line if first else 0
        self.column = first.column if first else 0
        self.card = first.card if first else ""


class DeckFileNotFoundError(DeckError, FileNotFoundError):
    """csmp.load of a file that is not there: a DeckError (with csmp's message) that is also
    the FileNotFoundError open() raises (`errno` ENOENT, `filename` the path)."""

    def __init__(self, messages: List[Message], text: str, path: str):
        super().__init__(messages, text)
        self.errno = errno.ENOENT
        self.strerror = os.strerror(errno.ENOENT)
        self.filename = path

    def __str__(self) -> str:  # csmp's message, as DeckError's (not OSError's "[Errno 2] ...")
        return str(self.args[0]) if self.args else ""


class RunError(Exception):
    """A run that failed at run time (a runaway loop, a bad subscript, a bad override).
    `result` holds the output so far; `message` the failure (csmp.Message)."""

    def __init__(self, result: "Result"):
        failure = result.failure or next(
            (m for m in result.messages if m.severity == "error"), None)
        super().__init__(failure.formatted if failure else f"the run failed ({result.status})")
        self.result = result
        self.message = failure


class Result:
    """What Model.run gives: `runs` (csmp.Run, with NumPy arrays), `listing` (the print
    tables and printer plots as the CLI prints them), `csv` (the text `csmp run --csv` writes,
    a str),
    `status`, `exit_code`, `messages`, `failure`, `interrupted_at` ('run 1 stopped at
    TIME=2.5' when a CancelToken stopped it, else '')."""

    def __init__(self, raw: "_csmp.Result", columns: List[str]):
        self._raw = raw
        self._columns = columns  # the CSV's PRINT columns: Model.print_variables
        self.status: str = raw.status
        self.exit_code: int = raw.exit_code
        self.runs: List[Run] = raw.runs
        self.messages: List[Message] = raw.messages
        self.failure: Optional[Message] = raw.failure
        self.listing: str = raw.listing
        self.csv: str = raw.csv
        self.interrupted_at: str = raw.interrupted_at

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def table(self) -> Tuple[List[str], np.ndarray]:
        """The rows `csmp run --csv` writes: columns RUN, TIME, the PRINT variables of every
        run (NaN where a run does not print one), one row per print time of every run."""
        names = self._columns
        blocks = []
        for r in self.runs:
            rows = r.print_row
            block = np.full((int(rows.sum()), 2 + len(names)), np.nan)
            block[:, 0] = r.number
            block[:, 1] = r.time[rows]
            values = r.values
            for i, n in enumerate(r.names[: r.printed]):
                block[:, 2 + names.index(n)] = values[rows, i]
            blocks.append(block)
        data = np.vstack(blocks) if blocks else np.empty((0, 2 + len(names)))
        return ["RUN", "TIME"] + names, data

    def to_dataframe(self):
        """The CSV's table as a pandas DataFrame (RUN an integer column)."""
        columns, data = self.table()
        df = _frame(data, columns)
        if len(df):
            df["RUN"] = df["RUN"].astype("int64")
        return df

    def __repr__(self) -> str:
        return f"<csmp.Result {self.status}: {len(self.runs)} run(s)>"


def _frame(data: np.ndarray, columns: List[str]):
    if _pd is None:
        raise ImportError("pandas is not installed (apt-get install python3-pandas)")
    return _pd.DataFrame(data, columns=columns)


class Model:
    """A translated deck. Make one with csmp.load(path) or csmp.translate(text).

    It is immutable: run() it as often as you like, from any number of threads, with other
    values (`set=`). It pickles by its texts (the deck's and its INCLUDEd files', as they were
    read) and options, translated again where it is unpickled without reading the disk, so it
    travels to Dask workers and processes."""

    def __init__(self, raw: "_csmp.Model", spec: Dict[str, Any]):
        self._m = raw
        self._spec = spec

    # What translation found
    @property
    def ok(self) -> bool:
        return self._m.ok

    @property
    def file(self) -> str:
        return self._m.file

    @property
    def messages(self) -> List[Message]:
        """Every diagnostic (warnings and notes too)."""
        return self._m.messages

    def messages_text(self, notes: bool = True) -> str:
        return self._m.messages_text(notes)

    @property
    def parameters(self) -> Dict[str, DataValue]:
        """Every PARAMETER, CONSTANT and INCON of the first run by name (the value that takes
        effect, with where it is written)."""
        return {v.name: v for v in self._m.parameters}

    @property
    def sort_listing(self) -> str:
        """The OUTPUT VARIABLE SEQUENCE (as `csmp sort` prints it)."""
        return self._m.sort_listing

    @property
    def run_count(self) -> int:
        return self._m.run_count

    @property
    def print_variables(self) -> List[str]:
        return self._m.print_variables

    @property
    def compiled(self) -> Dict[str, Any]:
        """Compile mode's report: compiled, cached, milliseconds, library, ..."""
        return self._m.compiled

    def run(self, set: Optional[Mapping[str, float]] = None, *, listing: bool = True,
            locate_finish: bool = False, loop_budget: Optional[int] = None,
            check: bool = True, cancel: Optional[CancelToken] = None) -> Result:
        """Runs every run of the deck with `set` (NAME -> value) overriding PARAMETER,
        CONSTANT, INCON, TABLE elements and TIMER values. Raises RunError when a run fails
        (`check=False`: returns the Result with its status instead). A model that did not
        translate raises DeckError (with its messages).

        cancel: a csmp.CancelToken; its cancel(), from any thread, stops the run at the end of
        its current step, and the Result so far is returned with status 'interrupted' (never
        a RunError: the stop was asked for)."""
        budget = _whole_budget("loop_budget", loop_budget)
        overrides = _values(set)
        _token(cancel)
        if check and not self._m.ok:
            raise DeckError(self._m.messages, self._m.messages_text(False))
        raw = self._m.run(overrides, listing, locate_finish, budget, cancel)
        result = Result(raw, self._m.print_variables)
        if check and not result.ok and result.status != "interrupted":
            raise RunError(result)
        return result

    def evaluate(self, name: str, *args: float) -> float:
        """A deck FUNCTION's (or a pure built-in's) value at the arguments (`csmp fn`)."""
        return self._m.evaluate(name, [float(a) for a in args])

    def __reduce__(self):
        return (_rebuild, (self._spec,))

    def __repr__(self) -> str:
        return f"<csmp.Model {self.file!r}: {'ok' if self.ok else 'errors'}, {self.run_count} run(s)>"


def _values(set: Optional[Mapping[str, float]]) -> Dict[str, float]:
    """The overrides with upper-case names; a value that is not a finite number is refused, as
    the CLI's --set refuses it (a NaN or infinite PARAMETER would only give NaN results)."""
    out = {}
    for k, v in (set or {}).items():
        try:
            x = float(v)
        except (TypeError, ValueError):
            raise TypeError(f"set={{{str(k)!r}: {v!r}}}: an override must be a number, "
                            f"not {type(v).__name__}") from None
        if not math.isfinite(x):
            raise ValueError(f"set={{{str(k)!r}: {v!r}}}: an override must be a finite number")
        out[str(k).upper()] = x
    return out


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, not {type(value).__name__} ({value!r})")
    return float(value)


def _positive_limit(name: str, value: Any) -> Optional[float]:
    """A limit that is a count (max_steps): None (the default), or a finite number > 0. Zero,
    a negative number, NaN or infinity would make every run refused, or no limit at all."""
    if value is None:
        return None
    x = _number(name, value)
    if not math.isfinite(x) or x <= 0:
        raise ValueError(f"{name} must be a finite number > 0, not {value!r}")
    return x


def _whole_budget(name: str, value: Any) -> Optional[int]:
    """loop_budget: None (the default), or a whole number of instructions in 1 .. 2**63-1 (an
    int64, csmp's counter)."""
    if value is None:
        return None
    x = _positive_limit(name, value)
    if isinstance(value, numbers.Integral):
        n = int(value)
    elif float(x).is_integer():
        n = int(x)
    else:
        raise ValueError(f"{name} must be a whole number of instructions, not {value!r}")
    if n > 2**63 - 1:
        raise ValueError(f"{name} must be at most 2**63-1, not {value!r}")
    return n


def _count(name: str, value: Any, least: int) -> int:
    """A whole-number option of a sweep (jobs, samples, seed, max_cases, chunks), >= least."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a whole number, not {type(value).__name__} "
                        f"({value!r})")
    if isinstance(value, numbers.Integral):
        n = int(value)
    elif math.isfinite(float(value)) and float(value).is_integer():
        n = int(value)
    else:
        raise ValueError(f"{name} must be a whole number, not {value!r}")
    if n < least:
        raise ValueError(f"{name} must be at least {least}, not {value!r}")
    return n


def _token(cancel: Any) -> None:
    if cancel is not None and not isinstance(cancel, CancelToken):
        raise TypeError(f"cancel must be a csmp.CancelToken, not {type(cancel).__name__}")


def _make(spec: Dict[str, Any], check: bool) -> Model:
    if spec["kind"] == "load":
        raw = _csmp.load(spec["path"], spec["fortran"], spec["set"], spec["compile"],
                         spec["compile_cache"], spec["max_steps"], spec["loop_budget"])
    else:
        raw = _csmp.translate(spec["text"], spec["file"], spec["files"], spec["read_disk"],
                              spec["fortran"], spec["set"], spec["compile"],
                              spec["compile_cache"], spec["max_steps"], spec["loop_budget"])
    m = Model(raw, spec)
    if check and not raw.ok:
        raise DeckError(raw.messages, raw.messages_text(False))
    return m


_rebuilt: Dict[str, Model] = {}
_rebuilt_lock = threading.Lock()


def _rebuild(spec: Dict[str, Any]) -> Model:
    # A worker unpickles the same model for many tasks: translated once per process.
    key = hashlib.sha256(repr(sorted(spec.items())).encode()).hexdigest()
    with _rebuilt_lock:
        m = _rebuilt.get(key)
    if m is None:
        m = _make(spec, check=False)
        with _rebuilt_lock:
            _rebuilt[key] = m
    return m


def _options(fortran, set, compile, compile_cache, max_steps, loop_budget) -> Dict[str, Any]:
    return dict(fortran=bool(fortran), set=_values(set), compile=bool(compile),
                compile_cache=str(compile_cache or ""),
                max_steps=_positive_limit("max_steps", max_steps),
                loop_budget=_whole_budget("loop_budget", loop_budget))


def load(path: Union[str, os.PathLike], *, set: Optional[Mapping[str, float]] = None,
         fortran: bool = False, compile: bool = False, compile_cache: str = "",
         max_steps: Optional[float] = None, loop_budget: Optional[int] = None,
         check: bool = True) -> Model:
    """Reads and translates a deck from the disk (its INCLUDEs too, relative to it).

    set: overrides for every run (`--set`); fortran: the deck's own FUNCTIONs even under
    *CSMP NATIVE; compile: run as native code (`--compile`); max_steps, loop_budget: the
    limits. Raises DeckError when the deck has errors (`check=False`: returns the model, whose
    `ok` is False), and DeckFileNotFoundError (a DeckError and a FileNotFoundError) when
    there is no file at `path`, whatever `check` says.

    The model keeps the texts read (the deck's and every INCLUDEd file's): it pickles as them,
    so deleting or editing the files afterwards changes nothing where it is unpickled."""
    path = os.fspath(path)
    options = _options(fortran, set, compile, compile_cache, max_steps, loop_budget)
    read = _csmp.read_deck(path, _csmp.included_cards)
    if read is None:  # no file (or unreadable): csmp's own load says why
        spec = dict(kind="load", path=path, **options)
        m = _make(spec, check=False)
    else:
        text, files = read
        spec = dict(kind="text", text=text, file=path, files=dict(files), read_disk=False,
                    **options)
        # Translated as Model::load would (an INCLUDE missing from `files` is looked for on
        # the disk and reported as the CLI reports it); the pickle holds the texts alone.
        m = _make(dict(spec, read_disk=True), check=False)
        m._spec = spec
    if not m.ok:
        # Asked only after csmp could not translate it: a missing file is told from a deck
        # with errors by the file system, not by the message's words.
        if read is None and not os.path.exists(path):
            raise DeckFileNotFoundError(m.messages, m.messages_text(False), path)
        if check:
            raise DeckError(m.messages, m.messages_text(False))
    return m


def translate(text: str, file: str = "deck.csmp", *, files: Optional[Mapping[str, str]] = None,
              read_disk: bool = False, set: Optional[Mapping[str, float]] = None,
              fortran: bool = False, compile: bool = False, compile_cache: str = "",
              max_steps: Optional[float] = None, loop_budget: Optional[int] = None,
              check: bool = True) -> Model:
    """Translates a deck's text. `file` names it in messages and is where INCLUDE paths start;
    `files` (path -> text) is what INCLUDE finds, and `read_disk=True` lets it read the disk
    for the rest. Raises DeckError when the deck has errors (`check=False`: does not)."""
    spec = dict(kind="text", text=text, file=file, files=dict(files or {}),
                read_disk=bool(read_disk),
                **_options(fortran, set, compile, compile_cache, max_steps, loop_budget))
    return _make(spec, check)


def load_native_module(path: str) -> None:
    """Loads a native-function module (.so, as `csmp --load`): its functions join the registry
    for every model translated after."""
    why = _csmp.load_native_module(path)
    if why:
        raise OSError(why)


# Sweeps ----------------------------------------------------------------------------------

def _axis_text(name: str, values: Any) -> str:
    if isinstance(values, str):  # "0.1:1:10", "1,2,5", "U(0,1)", "N(0.5,0.1)"
        v = values.strip()
        sep = "~" if v[:2].upper() in ("U(", "N(") else "="
        return f"{name}{sep}{v}"
    if np.isscalar(values):
        values = [values]
    return f"{name}=" + ",".join(repr(float(x)) for x in values)


def plan(grid: Optional[Mapping[str, Any]] = None,
         distributions: Optional[Mapping[str, str]] = None, samples: int = 0, seed: int = 1,
         max_cases: int = 1_000_000) -> Tuple[List[str], np.ndarray]:
    """The cases of a sweep, as `csmp sweep` plans them: (names, a (cases, names) array).

    grid: NAME -> values (a list, an array, or the CLI's text "FIRST:LAST:COUNT" / "1,2,5");
    every combination, the first name varying slowest. distributions: NAME -> "U(low,high)"
    or "N(mean,sd)", drawn `samples` times per grid point from `seed` (the same numbers as
    the CLI's --sample N --seed S)."""
    axes = [_axis_text(n.upper(), v) for n, v in (grid or {}).items()]
    for n, d in (distributions or {}).items():
        axes.append(f"{n.upper()}~{d.strip()}")
    names, cases = _csmp.plan(axes, _count("samples", samples, 0), _count("seed", seed, 0),
                              _count("max_cases", max_cases, 1))
    return list(names), cases


def _explicit(cases: Any) -> Tuple[List[str], np.ndarray]:
    if _pd is not None and isinstance(cases, _pd.DataFrame):
        return [str(c).upper() for c in cases.columns], cases.to_numpy(dtype=float)
    rows = list(cases)
    names = [str(k).upper() for k in rows[0]] if rows else []
    data = np.array([[float(r[k]) for k in r] for r in rows], dtype=float).reshape(len(rows), len(names))
    return names, data


def _chunk(model: Model, names: List[str], cases: np.ndarray, first: int, last: int,
           jobs: int, cancel: Optional[CancelToken] = None) -> Dict[str, Any]:
    return _csmp.sweep_table(model._m, names, cases, first, last, jobs, cancel)


class SweepResult:
    """A sweep without pandas: `columns` and `data` (the long table), `summary_columns`,
    `summary`, `status`, `finish`, `message` (one per summary row)."""

    def __init__(self, parts: Dict[str, Any]):
        self.__dict__.update(parts)


def _join(parts: List[Dict[str, Any]]) -> Dict[str, Any]:
    out = dict(parts[0])
    for key in ("data", "summary"):
        out[key] = np.vstack([p[key] for p in parts])
    for key in ("status", "finish", "message"):
        out[key] = [x for p in parts for x in p[key]]
    return out


def sweep(model: Model, grid: Optional[Mapping[str, Any]] = None, *,
          distributions: Optional[Mapping[str, str]] = None, samples: int = 0, seed: int = 1,
          cases: Any = None, jobs: int = 0, client: Any = None, chunks: Optional[int] = None,
          max_cases: int = 1_000_000, cancel: Optional[CancelToken] = None):
    """Runs `model` over a grid, a Monte Carlo sample (distributions + samples) or explicit
    `cases` (a DataFrame or a list of dicts, one column per name).

    Returns the long table as a pandas DataFrame, one row per print time of every run of every
    case: CASE, the swept names, RUN, TIME, the PRINT variables (the numbers `csmp sweep
    --csv` writes). `df.attrs["summary"]` is the summary: a row per case and run with STATUS
    ('ok', 'failed', 'cancelled'), FINISH, END_TIME, final values, RANGE extremes and the
    failure's MESSAGE. A failing case is in the summary and does not stop the others.

    jobs: threads of this process (0: one per core). client: a dask.distributed Client: the
    cases go to its workers in `chunks` pieces (default: 4 per worker thread), each worker
    translating the model once; the result is the same, row for row.

    cancel: a csmp.CancelToken (threads only); its cancel(), from any thread, stops the cases
    running at the end of their step and starts no other: the summary says 'cancelled' for
    the cases not run."""
    jobs = _count("jobs", jobs, 0)
    _token(cancel)
    if cancel is not None and client is not None:
        raise ValueError("cancel= stops a sweep on threads; a Dask sweep is stopped with "
                         "client.cancel(...)")
    if chunks is not None:
        chunks = _count("chunks", chunks, 1)
    if isinstance(samples, Mapping):
        raise TypeError("samples is the number of draws; give the distributions as "
                        "distributions={'K': 'U(0.1,1)'}")
    if cases is not None:
        names, matrix = _explicit(cases)
    else:
        names, matrix = plan(grid, distributions, samples, seed, max_cases)
    n = len(matrix)
    if client is None:
        parts = [_chunk(model, names, matrix, 0, n, jobs, cancel)]
    else:
        if chunks is None:
            threads = sum(client.nthreads().values()) or 1
            chunks = 4 * threads
        chunks = max(1, min(int(chunks), n))
        bounds = [(n * k // chunks, n * (k + 1) // chunks) for k in range(chunks)]
        futures = client.map(_chunk, [model] * chunks, [names] * chunks, [matrix] * chunks,
                             [a for a, _ in bounds], [b for _, b in bounds], [1] * chunks,
                             pure=False)
        parts = client.gather(futures)
    joined = _join(parts) if len(parts) > 1 else parts[0]
    if _pd is None:
        return SweepResult(joined)
    df = _frame(joined["data"], list(joined["columns"]))
    for c in ("CASE", "RUN"):
        if len(df):
            df[c] = df[c].astype("int64")
    summary = _frame(joined["summary"], list(joined["summary_columns"]))
    run_at = summary.columns.get_loc("RUN")
    summary.insert(run_at + 1, "STATUS", joined["status"])
    summary.insert(run_at + 2, "FINISH", joined["finish"])
    summary["MESSAGE"] = joined["message"]
    if len(summary):
        summary["CASE"] = summary["CASE"].astype("int64")
        summary["RUN"] = summary["RUN"].astype("Int64")  # <NA>: a case that never ran
    df.attrs["summary"] = summary
    return df

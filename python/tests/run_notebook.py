#!/usr/bin/env python3
"""Executes a Jupyter notebook top to bottom; exits 1 with the failing cell's error.

    python3 python/tests/run_notebook.py examples/notebooks/fa18_envelope_sweep.ipynb

CTest runs it for every examples/notebooks/*.ipynb (tests/CMakeLists.txt). The kernel is this
interpreter (sys.executable, with ipykernel), declared in a kernelspec of a temporary folder,
so that no installed kernelspec decides which Python runs the cells; it inherits the
environment (PYTHONPATH: the built csmp package). The cells run in the notebook's folder (its
relative paths, ../fa18/...), each within --timeout seconds. The executed notebook is written
nowhere unless --output names a file; Jupyter's and IPython's runtime files go to the
temporary folder too: nothing is written into the source tree or the home folder.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import sys
import tempfile
import time
from pathlib import Path

KERNEL = "csmp-run-notebook"


def _csmp_importable() -> bool:
    import importlib.util
    return importlib.util.find_spec("csmp") is not None


def _python_path() -> None:
    """Without PYTHONPATH (by hand): the package built beside CSMP_EXE, or in <repo>/build."""
    if _csmp_importable():
        return
    here = Path(__file__).resolve()
    candidates = []
    if os.environ.get("CSMP_EXE"):
        candidates.append(Path(os.environ["CSMP_EXE"]).resolve().parent / "python")
    candidates.append(here.parents[2] / "build" / "python")
    for c in candidates:
        if (c / "csmp" / "__init__.py").exists():
            os.environ["PYTHONPATH"] = os.pathsep.join(
                p for p in (str(c), os.environ.get("PYTHONPATH", "")) if p)
            sys.path.insert(0, str(c))
            return


def _kernelspec(folder: Path) -> None:
    spec = folder / "kernels" / KERNEL
    spec.mkdir(parents=True)
    argv = [sys.executable]
    if sys.version_info >= (3, 11):
        argv.append("-Xfrozen_modules=off")  # else the debugger warns on every start
    argv += ["-m", "ipykernel_launcher", "-f", "{connection_file}"]
    (spec / "kernel.json").write_text(json.dumps(
        {"argv": argv, "display_name": f"Python {sys.version.split()[0]} (run_notebook)",
         "language": "python"}, indent=1))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebook", help="the .ipynb to execute")
    ap.add_argument("--timeout", type=int, default=300, help="seconds per cell (default 300)")
    ap.add_argument("--output", help="also write the executed notebook to this file")
    args = ap.parse_args(argv)

    path = Path(args.notebook).resolve()
    if not path.is_file():
        print(f"run_notebook: no notebook {path}", file=sys.stderr)
        return 2

    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError, CellTimeoutError

    _python_path()
    nb = nbformat.read(path, as_version=4)
    with tempfile.TemporaryDirectory(prefix="csmp-notebook-") as tmp:
        tmp_path = Path(tmp)
        _kernelspec(tmp_path)
        os.environ["JUPYTER_PATH"] = os.pathsep.join(
            p for p in (tmp, os.environ.get("JUPYTER_PATH", "")) if p)
        os.environ["JUPYTER_RUNTIME_DIR"] = str(tmp_path / "runtime")
        os.environ["IPYTHONDIR"] = str(tmp_path / "ipython")
        os.environ.setdefault("MPLBACKEND", "Agg")
        os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")

        client = NotebookClient(nb, timeout=args.timeout, kernel_name=KERNEL,
                                resources={"metadata": {"path": str(path.parent)}})
        started = time.perf_counter()
        code_cells = sum(1 for c in nb.cells if c.cell_type == "code")
        try:
            client.execute()
        except (CellExecutionError, CellTimeoutError) as e:
            failed = next((i for i, c in enumerate(nb.cells) if c.cell_type == "code" and any(
                o.get("output_type") == "error" for o in c.get("outputs", []))), None)
            where = (f"cell {failed + 1} (of {len(nb.cells)}, markdown included)"
                     if failed is not None else "a cell")
            text = re.sub(r"\x1b\[[0-9;]*m", "", str(e))  # IPython's colours
            print(f"run_notebook: {path.name}: {where} failed:\n{text}", file=sys.stderr)
            return 1
        except Exception as e:  # the kernel did not start, died, ...
            print(f"run_notebook: {path.name}: {type(e).__name__}: {e}", file=sys.stderr)
            return 1
        finally:
            if args.output:
                nbformat.write(nb, args.output)
        print(f"run_notebook: {path.name}: {code_cells} code cells ran in "
              f"{time.perf_counter() - started:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

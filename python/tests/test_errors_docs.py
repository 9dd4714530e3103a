"""What a missing deck raises, what type Result.csv is, and that docs/python.md documents
every keyword the binding's Model.run takes (and the wrapper's run, load and translate).
Issue 23, part 4."""
from __future__ import annotations

import errno
import inspect
import re
from pathlib import Path
from typing import List

import pytest

import csmp

DECK = """TITLE FIRST-ORDER LAG
PARAMETER TAU=2.0
      Y = REALPL(0.0, TAU, STEP(0.0))
TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.05
PRINT Y
END
STOP
ENDJOB
"""


# A missing file ---------------------------------------------------------------------------

@pytest.mark.parametrize("check", [True, False])
def test_load_of_a_missing_file_raises_file_not_found(tmp_path, check):
    path = tmp_path / "no_such_deck.csmp"
    with pytest.raises(FileNotFoundError) as caught:
        csmp.load(path, check=check)
    e = caught.value
    assert isinstance(e, csmp.DeckError)  # code that catches DeckError still catches it
    assert isinstance(e, csmp.DeckFileNotFoundError)
    assert e.errno == errno.ENOENT
    assert e.filename == str(path)
    # str() is csmp's message (as for every DeckError), naming the path.
    assert "cannot read deck" in str(e) and str(path) in str(e), str(e)
    assert [m.severity for m in e.messages] == ["error"]


def test_a_deck_with_errors_is_a_deck_error_not_file_not_found(tmp_path):
    path = tmp_path / "bad.csmp"
    path.write_text("      Y = INTGRL(0.0, \nEND\nSTOP\n")
    with pytest.raises(csmp.DeckError) as caught:
        csmp.load(path)
    assert not isinstance(caught.value, FileNotFoundError)
    assert caught.value.file.endswith("bad.csmp")
    m = csmp.load(path, check=False)  # a file that is there: check=False returns the model
    assert not m.ok


def test_load_of_a_deck_that_is_there_works(tmp_path):
    path = tmp_path / "lag.csmp"
    path.write_text(DECK)
    assert csmp.load(path).ok


# Result.csv -------------------------------------------------------------------------------

def test_result_csv_is_the_clis_csv_as_str(tmp_path, cli):
    path = tmp_path / "lag.csmp"
    path.write_text(DECK)
    r = csmp.load(path).run()
    assert type(r.csv) is str
    assert type(r.listing) is str
    cli(["run", str(path), "--csv", str(tmp_path / "out.csv")])
    assert r.csv == (tmp_path / "out.csv").read_bytes().decode("utf-8")
    assert r.csv.splitlines()[0].split(",")[:3] == ["RUN", "TIME", "Y"]


# docs/python.md ---------------------------------------------------------------------------

def _split_top_level(text: str) -> List[str]:
    """Splits at commas outside brackets (a type such as Dict[str, float] has commas)."""
    parts, depth, start = [], 0, 0
    for i, c in enumerate(text):
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


def _binding_keywords(function) -> List[str]:
    """The keyword names of a pybind11 function, read from the signature that pybind11 puts
    on the first line of its docstring: run(self: ..., set: Dict[str, float] = {}, ...) -> ..."""
    first = function.__doc__.strip().splitlines()[0]
    inside = first[first.index("(") + 1: first.rindex(") ->")]
    names = [p.split(":")[0].split("=")[0].strip() for p in _split_top_level(inside)]
    return [n for n in names if n != "self"]


def _wrapper_keywords(function) -> List[str]:
    return [n for n in inspect.signature(function).parameters if n != "self"]


def _documented(repo: Path) -> str:
    return (repo / "docs" / "python.md").read_text()


def test_the_binding_signature_is_read():
    # Not an empty list that would document itself: the parser sees the binding's keywords.
    names = _binding_keywords(csmp._csmp.Model.run)
    assert "locate_finish" in names and "loop_budget" in names, names


@pytest.mark.parametrize("source,function", [
    ("binding", csmp._csmp.Model.run),
    ("wrapper", csmp.Model.run),
    ("wrapper", csmp.load),
    ("wrapper", csmp.translate),
])
def test_every_keyword_is_documented(repo, source, function):
    # A keyword counts as documented when docs/python.md writes it as `name=` (in its tables
    # of options or its examples); the parameters given by position (path, text, file) are
    # documented by the examples' calls.
    doc = _documented(repo)
    names = _binding_keywords(function) if source == "binding" else _wrapper_keywords(function)
    positional = {"path", "text", "file"}
    missing = [n for n in names
               if n not in positional and not re.search(r"\b" + re.escape(n) + "=", doc)]
    assert not missing, f"{function.__qualname__}: not in docs/python.md: {missing}"


def test_docs_say_result_csv_is_str(repo):
    doc = _documented(repo)
    assert "the bytes `csmp run --csv`" not in doc
    assert re.search(r"`Result\.csv` (is|are) `str`|`Result\.listing` and `Result\.csv` are `str`",
                     doc)

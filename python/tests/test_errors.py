"""Errors as exceptions: DeckError (translation), RunError (a run), ValueError (a sweep's
axes); each carrying what the CLI prints."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import csmp

CANNOT_RUN = "the deck was not run (PROBLEM CANNOT BE EXECUTED)"

# A computed subscript that leaves A's first dimension at TIME 0.5 (I = 1 + 4*TIME = 3).
SUBSCRIPT_DECK = """STORAGE A(2,3)
NOSORT
      I = 1.0 + TIME*4.0
      Y = A(I,1)
SORT
TIMER FINTIM=1.0, PRDEL=0.25, DELT=0.25
METHOD RECT
PRINT Y, I
END
STOP
"""


@pytest.fixture(scope="module")
def diag(decks_dir) -> Path:
    return decks_dir / "diagnostics"


# DeckError --------------------------------------------------------------------------------

def test_syntax_error(cli, diag):
    path = diag / "syntax_missing_operand.csmp"
    with pytest.raises(csmp.DeckError) as info:
        csmp.load(path)
    e = info.value
    assert (e.file, e.line, e.column) == (str(path), 5, 14)
    assert e.card == "      Z = (Y*)"
    assert len(e.messages) == 1
    m = e.messages[0]
    assert (m.severity, m.message) == ("error", "expected operand, found ')'")
    assert str(e) == m.formatted == (f"{path}:5:14: error: expected operand, found ')'\n"
                                     "      Z = (Y*)\n             ^\n")
    # What `csmp check` prints (then its count of errors).
    p = cli(["check", path], check=65)
    assert p.stderr == str(e) + f"csmp: 1 error; {CANNOT_RUN}\n"


def test_every_bad_card_is_a_message(cli, diag):
    path = diag / "many_errors.csmp"
    with pytest.raises(csmp.DeckError) as info:
        csmp.load(path)
    e = info.value
    assert [(m.line, m.column) for m in e.messages] == [
        (14, 23), (15, 1), (16, 29), (17, 11), (18, 11), (19, 7)]
    assert all(m.severity == "error" and m.file == str(path) for m in e.messages)
    assert (e.line, e.column) == (14, 23)  # the first
    assert "'PRIMT' is not a CSMP statement" in e.messages[1].message
    assert e.messages[3].message == "unknown function 'FOO'"
    assert e.messages[4].message == "LIMIT takes 3 arguments, 2 given"
    assert e.messages[5].card == "      X = 3.0*Y"
    assert str(e) == "".join(m.formatted for m in e.messages)
    p = cli(["check", path], check=65)
    assert p.stderr == str(e) + f"csmp: 6 errors; {CANNOT_RUN}\n"
    # The CLI's own expectation file says the same (it names the deck by its file name).
    expected = (diag / "many_errors.expected.err").read_text()
    assert str(e).replace(f"{path}:", "many_errors.csmp:") in expected


MAIN = """INCLUDE sub/part.csmp
TIMER FINTIM=1.0, PRDEL=0.5
PRINT Y
END
STOP
"""
BAD_PART = """* the included part
PARAMETER K=2.0
      Y = INTGRL(1.0, -K*Y
"""


def test_error_in_an_included_file_from_files():
    with pytest.raises(csmp.DeckError) as info:
        csmp.translate(MAIN, "dir/main.csmp", files={"dir/sub/part.csmp": BAD_PART})
    e = info.value
    assert (e.file, e.line, e.column) == ("dir/sub/part.csmp", 3, 27)
    assert e.card == "      Y = INTGRL(1.0, -K*Y"
    assert str(e).startswith("dir/sub/part.csmp:3:27: error: expected ')'")


def test_error_in_an_included_file_on_disk(cli, tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "main.csmp").write_text(MAIN)
    (tmp_path / "sub" / "part.csmp").write_text(BAD_PART)
    with pytest.raises(csmp.DeckError) as info:
        csmp.load(tmp_path / "main.csmp")
    e = info.value
    assert Path(e.file) == tmp_path / "sub" / "part.csmp"
    assert (e.line, e.column) == (3, 27)
    assert len(e.messages) == 1
    p = cli(["check", tmp_path / "main.csmp"], check=65)
    assert p.stderr == str(e) + f"csmp: 1 error; {CANNOT_RUN}\n"


def test_a_missing_include_and_a_missing_deck(tmp_path):
    with pytest.raises(csmp.DeckError) as info:
        csmp.translate(MAIN, "dir/main.csmp")
    assert info.value.line == 1 and "cannot read INCLUDE file 'dir/sub/part.csmp'" in str(info.value)
    with pytest.raises(csmp.DeckError) as info:
        csmp.load(tmp_path / "none.csmp")
    assert "cannot read deck" in str(info.value)
    assert info.value.file == str(tmp_path / "none.csmp")


def test_check_false_returns_the_model(diag):
    m = csmp.load(diag / "many_errors.csmp", check=False)
    assert not m.ok
    assert "errors" in repr(m)
    assert len([x for x in m.messages if x.severity == "error"]) == 6
    assert m.messages_text(False).count(": error: ") == 6
    t = csmp.translate("      Z = (Y*)\nEND\n", "t.csmp", check=False)
    assert not t.ok and t.messages[0].line == 1
    # Such a model does not run, and does not sweep.
    r = m.run(check=False)
    assert (r.status, r.exit_code, r.runs) == ("model_error", 65, [])
    with pytest.raises(csmp.DeckError) as info:  # with the translation's errors
        m.run()
    assert len(info.value.messages) == len(m.messages)
    with pytest.raises(ValueError, match="did not translate"):
        csmp.sweep(m, grid={"Y": [1.0]})


# RunError ---------------------------------------------------------------------------------

def test_runtime_failure_keeps_the_output_so_far(cli, exact, diag, tmp_path):
    path = str(diag / "runtime_failure.csmp")
    m = csmp.load(path)
    with pytest.raises(csmp.RunError) as info:
        m.run()
    e = info.value
    r = e.result
    assert (r.status, r.exit_code, r.ok) == ("failed", 70, False)
    assert e.message is r.failure or e.message.formatted == r.failure.formatted
    assert (e.message.line, e.message.column) == (8, 7)
    assert "at TIME=0.875, the derivative of Y is infinite" in e.message.message
    assert str(e) == e.message.formatted
    # The rows before the failure: as the CLI keeps them in its CSV (exit 70).
    out = tmp_path / "f.csv"
    p = cli(["run", path, "--csv", out], check=70)
    assert e.message.formatted in p.stderr
    assert r.csv == out.read_text()
    header, rows = exact.read_csv(out)
    df = r.to_dataframe()
    assert len(df) == 4 and list(df.TIME) == [0.0, 0.25, 0.5, 0.75]
    exact.assert_frame_matches_csv(df, header, rows, what="runtime_failure")
    assert r.listing == p.stdout
    # check=False: the same result, no exception.
    same = m.run(check=False)
    assert same.status == "failed" and same.csv == r.csv


def test_endless_loop_is_stopped_by_the_loop_budget(cli, small_decks):
    path = small_decks["loop"]
    m = csmp.load(path)
    assert m.run().ok  # N = 0: the loop runs once
    with pytest.raises(csmp.RunError) as info:
        m.run(set={"N": 1.0}, loop_budget=10000)
    e = info.value
    assert e.result.status == "failed" and e.result.exit_code == 70
    assert "ran past 10000 instructions in one pass; it looks endless" in e.message.message
    assert e.message.file == path and e.message.line == 2  # the NOSORT section
    assert e.result.to_dataframe().shape == (0, 3)
    p = cli(["run", path, "--set", "N=1", "--loop-budget", "10000"], check=70)
    assert e.message.formatted in p.stderr
    # The budget given at load time does the same.
    r = csmp.load(path, loop_budget=10000).run(set={"N": 1.0}, check=False)
    assert r.status == "failed" and r.failure.formatted == e.message.formatted


def test_subscript_out_of_range(tmp_path, cli):
    path = tmp_path / "subscript.csmp"
    path.write_text(SUBSCRIPT_DECK)
    with pytest.raises(csmp.RunError) as info:
        csmp.load(path).run()
    e = info.value
    assert "at TIME=0.5, subscript 3 is outside dimension 1 of A(1-2)" in e.message.message
    run = e.result.runs[0]
    np.testing.assert_array_equal(run.time[run.print_row], [0.0, 0.25])
    np.testing.assert_array_equal(run.column("I")[run.print_row], [1.0, 2.0])
    out = tmp_path / "s.csv"
    p = cli(["run", path, "--csv", out], check=70)
    assert e.message.formatted in p.stderr and e.result.csv == out.read_text()


def test_an_override_naming_nothing(cli, msd_deck):
    m = csmp.load(msd_deck)
    with pytest.raises(csmp.RunError) as info:
        m.run(set={"NOPE": 1.0})
    e = info.value
    assert e.result.status == "model_error" and e.result.exit_code == 65
    assert e.result.runs == []
    assert "--set NOPE: not a PARAMETER, CONSTANT, INCON, TABLE or TIMER name" in str(e)
    p = cli(["run", msd_deck, "--set", "NOPE=1"], check=65)
    assert "--set NOPE: not a PARAMETER" in p.stderr
    # Given at load time, the override is checked by the translation: a DeckError.
    with pytest.raises(csmp.DeckError, match="--set NOPE: not a PARAMETER"):
        csmp.load(msd_deck, set={"NOPE": 1.0})


def test_a_bad_timer_override(msd_deck):
    r = csmp.load(msd_deck).run(set={"DELT": 0.0}, check=False)
    assert (r.status, r.exit_code) == ("model_error", 65)
    assert [m.message for m in r.messages] == ["DELT must be positive (run 1)",
                                               "DELT must be positive (run 2)"]
    with pytest.raises(csmp.RunError, match="DELT must be positive"):
        csmp.load(msd_deck).run(set={"DELT": 0.0})


def test_evaluate_errors(msd_deck):
    m = csmp.load(msd_deck)
    with pytest.raises(ValueError, match="'NOPE' is not a FUNCTION of the deck"):
        m.evaluate("NOPE", 1.0)
    with pytest.raises(ValueError):
        m.evaluate("SQRT", 1.0, 2.0)  # one argument


# Sweeps: bad axes -------------------------------------------------------------------------

@pytest.mark.parametrize("grid,match", [
    ({"K": "1:2"}, "a range is FIRST:LAST:COUNT"),
    ({"K": "abc"}, "'abc' is not a finite number"),
    ({"K": "1:2:0"}, "count >= 1"),
    ({"K": "1,,2"}, ""),
    ({"K": "nan"}, ""),
])
def test_plan_refuses_a_bad_grid(grid, match, msd_deck):
    with pytest.raises(ValueError, match=match):
        csmp.plan(grid=grid)
    with pytest.raises(ValueError, match=match):
        csmp.sweep(csmp.load(msd_deck), grid=grid)


@pytest.mark.parametrize("dist,samples,match", [
    ("U(1)", 3, "U\\(low,high\\) wants two finite numbers"),
    ("N(1,2", 3, "a distribution is U\\(low,high\\) or N\\(mean,sd\\)"),
    ("X(1,2)", 3, "a distribution is"),
    ("U(1,2)", 0, "say how many draws"),
])
def test_plan_refuses_a_bad_distribution(dist, samples, match):
    with pytest.raises(ValueError, match=match):
        csmp.plan(distributions={"K": dist}, samples=samples)


def test_sweep_refuses_unknown_names_and_bad_cases(msd_deck):
    m = csmp.load(msd_deck)
    with pytest.raises(ValueError, match="--set NOPE: not a PARAMETER"):
        csmp.sweep(m, grid={"NOPE": [1.0, 2.0]})
    with pytest.raises(ValueError, match="more"):
        csmp.plan(grid={"K": "1:2:1000", "C": "1:2:1000"}, max_cases=1000)

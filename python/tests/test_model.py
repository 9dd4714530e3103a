"""csmp.load / csmp.translate / Model.run against the CLI: the same numbers, bit for bit, the
same CSV bytes, the same listing."""
from __future__ import annotations

import math
import pickle
from pathlib import Path

import numpy as np
import pytest

import csmp

# Decks of tests/decks that run and print (relative to tests/decks): several runs, a family
# of a multi-valued PARAMETER, array elements, a stiff method.
DECKS = [
    "analytic/family_param.csmp",
    "analytic/reruns_end.csmp",
    "analytic/array_chain_rksfx.csmp",
    "published/sten_ex6_chemostat.csmp",
    "stiff/robertson_decades.csmp",
]


def cli_csv(cli, deck, tmp_path, sets=(), name="cli.csv"):
    """`csmp run DECK --csv F [--set K=V]...`: (stdout, the CSV's text)."""
    out = tmp_path / name
    args = ["run", deck, "--csv", out]
    for k, v in sets:
        args += ["--set", f"{k}={v!r}"]
    p = cli(args)
    return p.stdout, out.read_bytes().decode()


def check_result_matches_csv(exact, result, csv_text, what):
    header, rows = exact.read_csv_text(csv_text)
    expected = exact.numbers(rows)
    # Result.table(): the columns and a float matrix.
    columns, data = result.table()
    assert columns == header, what
    exact.assert_bitwise(data, expected, f"{what}: table()")
    # Result.to_dataframe(): the same, RUN an integer column.
    df = result.to_dataframe()
    assert list(df.columns) == header, what
    assert str(df["RUN"].dtype) == "int64"
    exact.assert_bitwise(exact.frame_numbers(df), expected, f"{what}: to_dataframe()")
    # Result.csv: the bytes of the CLI's file.
    assert result.csv == csv_text, f"{what}: Result.csv differs from the CLI's file"


# Translation ------------------------------------------------------------------------------

def test_load_reports_the_model(msd_deck):
    m = csmp.load(msd_deck)
    assert m.ok
    assert m.file == msd_deck
    assert m.run_count == 2
    assert m.print_variables == ["F", "X", "XD", "XC", "ERR"]
    assert m.messages == []
    assert "ok, 2 run(s)" in repr(m)
    p = m.parameters
    assert list(p) == ["M", "C", "K", "F0"]
    k = p["K"]
    assert (k.kind, k.value, k.values) == ("PARAMETER", 8.0, [8.0])  # the first run's
    assert (Path(k.file).name, k.line) == ("mass_spring_damper.csmp", 5)
    assert k.column > 0


def test_parameters_say_where_each_value_is_written(fig4_01_deck):
    p = csmp.load(fig4_01_deck).parameters
    # PS and QC are set again by the figure deck after its INCLUDE: that card takes effect.
    assert (p["PS"].value, p["QC"].value) == (972.5, 267.9)
    assert (Path(p["QC"].file).name, p["QC"].line) == ("fig4_01.csmp", 41)
    # The listing's own constants stay where the INCLUDEd file writes them.
    assert (Path(p["PRBO"].file).name, p["PRBO"].line, p["PRBO"].value) == ("fa18.csmp", 183, 2.0)
    assert p["RATE80"].kind == "CONSTANT"
    assert p["YKPED"].value == 0.0  # fig4_01 switches the pedal off (the listing says 0.25)


def test_multi_valued_parameter(decks_dir):
    m = csmp.load(decks_dir / "analytic" / "family_param.csmp")
    assert m.run_count == 4
    assert m.parameters["K"].values == [1.0, 2.0, 2.5, 3.0]
    r = m.run()
    assert [x.family for x in r.runs] == ["K = 1.0000", "K = 2.0000", "K = 2.5000", "K = 3.0000"]


@pytest.mark.parametrize("deck", ["msd", "fig4_01"])
def test_sort_listing_equals_csmp_sort(cli, deck, msd_deck, fig4_01_deck):
    path = msd_deck if deck == "msd" else fig4_01_deck
    m = csmp.load(path)
    assert m.sort_listing.startswith("OUTPUT VARIABLE SEQUENCE\n")
    assert m.sort_listing == cli(["sort", path]).stdout


INCLUDED = """PARAMETER K=2.0
      Y = INTGRL(1.0, -K*Y)
"""
MAIN = """INCLUDE sub/part.csmp
TIMER FINTIM=1.0, PRDEL=0.5
PRINT Y
END
STOP
"""


def test_translate_with_include_from_files(tmp_path):
    # INCLUDE paths start at the including file's folder: dir/ + sub/part.csmp.
    m = csmp.translate(MAIN, "dir/main.csmp", files={"dir/sub/part.csmp": INCLUDED})
    assert m.ok and m.file == "dir/main.csmp"
    assert m.parameters["K"].file == "dir/sub/part.csmp"
    assert m.parameters["K"].line == 1
    r = m.run()
    y = r.runs[0].column("Y")
    assert y[0] == 1.0 and abs(y[-1] - math.exp(-2.0)) < 1e-3
    # The same deck from the disk gives the same bytes.
    (tmp_path / "dir" / "sub").mkdir(parents=True)
    (tmp_path / "dir" / "main.csmp").write_text(MAIN)
    (tmp_path / "dir" / "sub" / "part.csmp").write_text(INCLUDED)
    disk = csmp.load(tmp_path / "dir" / "main.csmp").run()
    assert disk.csv == r.csv


def test_translate_reads_the_disk_only_when_asked(fig4_01_deck):
    text = Path(fig4_01_deck).read_text()
    with pytest.raises(csmp.DeckError) as e:
        csmp.translate(text, fig4_01_deck)
    assert "cannot read INCLUDE file" in str(e.value)
    assert e.value.line == text.splitlines().index("INCLUDE ../../models/fa18/fa18.csmp") + 1
    m = csmp.translate(text, fig4_01_deck, read_disk=True)
    assert m.ok
    assert m.run().csv == csmp.load(fig4_01_deck).run().csv


def test_files_are_found_before_the_disk(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "part.csmp").write_text(INCLUDED.replace("K=2.0", "K=5.0"))
    main = str(tmp_path / "main.csmp")
    disk = csmp.translate(MAIN, main, read_disk=True)
    assert disk.parameters["K"].value == 5.0
    given = csmp.translate(MAIN, main, read_disk=True,
                           files={str(tmp_path / "sub" / "part.csmp"): INCLUDED})
    assert given.parameters["K"].value == 2.0


def test_messages_of_a_deck_that_runs(cli, decks_dir):
    d = decks_dir / "diagnostics"
    m = csmp.load(d / "past_column_72.csmp")
    assert m.ok
    [w] = m.messages
    assert (w.severity, w.line, w.column) == ("warning", 11, 73)
    assert "after column 72" in w.message
    assert w.card.startswith("      Y = INTGRL(1.0, -Y)")
    assert str(w) == w.formatted and w.formatted.startswith(f"{m.file}:11:73: warning: ")
    # As `csmp check` prints them (the deck named the same way: relative to the cwd).
    p = cli(["check", "past_column_72.csmp"], cwd=d)
    rel = csmp.translate((d / "past_column_72.csmp").read_text(), "past_column_72.csmp")
    # ... followed by check's own note of the output's size (the CLI's, not a model message).
    assert p.stderr.startswith(rel.messages_text())
    rest = p.stderr[len(rel.messages_text()):]
    assert rest.startswith("csmp: note: the output: 1 run of 3 rows") and rest.count("\n") == 1

    u = csmp.load(d / "undefined_name.csmp")  # a warning only: K is zero and Y stays 1
    assert u.ok and [x.severity for x in u.messages] == ["warning"]
    assert "never defined" in u.messages[0].message
    assert set(u.run().runs[0].column("Y")) == {1.0}


# Running ----------------------------------------------------------------------------------

def test_run_gives_every_run_with_arrays(msd_deck):
    r = csmp.load(msd_deck).run()
    assert r.ok and r.status == "ok" and r.exit_code == 0 and r.failure is None
    assert "2 run(s)" in repr(r)
    assert [x.number for x in r.runs] == [1, 2]
    second = r.runs[1]
    assert second.names[: second.printed] == ["F", "X", "XD", "XC", "ERR"]
    assert second.family == "K = 18.000"
    assert second.method == "RKSFX"
    assert second.finish_variable == "TIME" and second.end_time == 10.0
    assert second.steps == 1000
    assert second.time.dtype == np.float64 and second.values.shape == (21, 5)
    np.testing.assert_array_equal(second.column("X"), second.values[:, 1])
    np.testing.assert_array_equal(second.time[second.print_row], np.arange(21) * 0.5)
    with pytest.raises(KeyError):
        second.column("NOPE")
    # The two formulations of the deck agree.
    assert np.max(np.abs(second.column("ERR"))) < 1e-12


def test_listing_false_keeps_the_numbers(msd_deck):
    m = csmp.load(msd_deck)
    quiet = m.run(listing=False)
    assert quiet.listing == ""
    assert quiet.csv == m.run().csv


@pytest.mark.parametrize("sets", [(), (("K", 4.0),), (("K", 4.0), ("C", 0.25), ("FINTIM", 6.0))],
                         ids=["deck", "K", "K-C-FINTIM"])
def test_mass_spring_damper_equals_the_cli(cli, exact, msd_deck, tmp_path, sets):
    stdout, csv_text = cli_csv(cli, msd_deck, tmp_path, sets)
    r = csmp.load(msd_deck).run(set=dict(sets))
    check_result_matches_csv(exact, r, csv_text, f"mass_spring_damper {sets}")
    assert len(r.runs) == 2
    assert r.listing == stdout


@pytest.mark.parametrize("sets", [(), (("QC", 300.0),)], ids=["deck", "QC=300"])
def test_fig4_01_equals_the_cli(cli, exact, fig4_01_deck, tmp_path, sets):
    stdout, csv_text = cli_csv(cli, fig4_01_deck, tmp_path, sets)
    m = csmp.load(fig4_01_deck)
    r = m.run(set=dict(sets))
    check_result_matches_csv(exact, r, csv_text, f"fig4_01 {sets}")
    assert r.listing == stdout
    assert r.to_dataframe().shape == (321, 2 + len(m.print_variables))
    if sets:  # QC matters: the stabilator moves differently
        base = m.run().runs[0].column("RSTDEF")
        assert not np.array_equal(base, r.runs[0].column("RSTDEF"))


@pytest.mark.parametrize("deck", DECKS)
def test_test_decks_equal_the_cli(cli, exact, decks_dir, tmp_path, deck):
    path = str(decks_dir / deck)
    stdout, csv_text = cli_csv(cli, path, tmp_path)
    r = csmp.load(path).run()
    check_result_matches_csv(exact, r, csv_text, deck)
    assert r.listing == stdout


@pytest.mark.parametrize("deck,sets", [
    ("examples/mass_spring_damper.csmp", ()),
    ("examples/fa18/fig4_01.csmp", (("QC", 300.0), ("PRBO", 1.5))),
    ("tests/decks/analytic/family_param.csmp", ()),
    ("tests/decks/analytic/reruns_end.csmp", (("TAU", 0.75),)),
], ids=["msd", "fig4_01", "family", "reruns"])
def test_listing_equals_csmp_run_stdout(cli, repo, deck, sets):
    """Plain `csmp run DECK [--set ...]` (no result file): its stdout is Result.listing."""
    path = str(repo / deck)
    args = ["run", path]
    for k, v in sets:
        args += ["--set", f"{k}={v!r}"]
    stdout = cli(args).stdout
    listing = csmp.load(path).run(set=dict(sets)).listing
    assert "TIMER VARIABLES" in listing
    assert listing == stdout


def test_runs_printing_different_variables_leave_nan(cli, exact, small_decks, tmp_path):
    path = small_decks["two_prints"]
    _, csv_text = cli_csv(cli, path, tmp_path)
    assert "1,0,1,\n" in csv_text and "2,0,,2\n" in csv_text
    r = csmp.load(path).run()
    check_result_matches_csv(exact, r, csv_text, "two_prints")
    df = r.to_dataframe()
    assert df.loc[df.RUN == 1, "Z"].isna().all() and df.loc[df.RUN == 2, "Y"].isna().all()


def test_overrides_at_load_and_at_run_are_the_same(cli, msd_deck, tmp_path):
    _, csv_text = cli_csv(cli, msd_deck, tmp_path, (("K", 4.0),))
    assert csmp.load(msd_deck, set={"K": 4}).run().csv == csv_text
    assert csmp.load(msd_deck).run(set={"k": 4}).csv == csv_text  # names in any case


def test_a_model_is_not_changed_by_its_runs(msd_deck):
    m = csmp.load(msd_deck)
    first = m.run()
    other = m.run(set={"K": 3.0, "M": 1.0})
    assert other.csv != first.csv
    again = m.run()
    assert again.csv == first.csv and again.listing == first.listing
    assert m.parameters["K"].value == 8.0


def test_pickled_model_runs_the_same(fig4_01_deck):
    m = csmp.load(fig4_01_deck, set={"QC": 300.0})
    back = pickle.loads(pickle.dumps(m))
    assert back.ok and back.file == m.file
    assert back.run().csv == m.run().csv


# evaluate ---------------------------------------------------------------------------------

@pytest.mark.parametrize("name,args", [("F6", (20000.0, 972.5, 0.1)), ("F4", (267.9, 972.5)),
                                       ("F41", (10.0, 20000.0)), ("SQRT", (2.0,)),
                                       ("AMIN1", (3.0, -2.5))])
def test_evaluate_equals_csmp_fn(cli, fig4_01_deck, name, args):
    m = csmp.load(fig4_01_deck)
    value = m.evaluate(name, *args)
    text = cli(["fn", fig4_01_deck, name, *[repr(a) for a in args]]).stdout.strip()
    assert struct_bits(value) == struct_bits(float(text)), (name, args, value, text)


def struct_bits(x: float) -> int:
    return int(np.float64(x).view(np.uint64))


def test_evaluate_builtins_and_errors(msd_deck):
    m = csmp.load(msd_deck)
    assert m.evaluate("SQRT", 2.0) == math.sqrt(2.0)
    assert m.evaluate("AMIN1", 3, 2) == 2.0
    with pytest.raises(ValueError, match="NOPE"):
        m.evaluate("NOPE", 1.0)

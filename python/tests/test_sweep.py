"""csmp.sweep and csmp.plan against `csmp sweep`: the same cases in the same order, the long
table and the summary bit for bit, failures reported per case."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

import csmp

TEXT = ("STATUS", "FINISH", "MESSAGE")


def cli_sweep(cli, tmp_path, deck, axes, extra=(), check=0, name="sweep"):
    """`csmp sweep DECK --set AXIS... --csv --summary -q`: the two files, read."""
    csv_path, summary_path = tmp_path / f"{name}.csv", tmp_path / f"{name}.summary.csv"
    args = ["sweep", deck]
    for a in axes:
        args += ["--set", a]
    args += [*extra, "--csv", csv_path, "--summary", summary_path, "-q"]
    p = cli(args, check=check)
    return p, csv_path, summary_path


def assert_sweep_matches_cli(exact, df, csv_path, summary_path, what):
    header, rows = exact.read_csv(csv_path)
    exact.assert_frame_matches_csv(df, header, rows, what=f"{what}: long table")
    assert str(df["CASE"].dtype) == "int64" and str(df["RUN"].dtype) == "int64"
    sheader, srows = exact.read_csv(summary_path)
    exact.assert_frame_matches_csv(df.attrs["summary"], sheader, srows, TEXT,
                                   what=f"{what}: summary")
    return header, rows, sheader, srows


@pytest.fixture(scope="module")
def msd(msd_deck):
    return csmp.load(msd_deck)


# Grids ------------------------------------------------------------------------------------

def test_grid_equals_csmp_sweep(cli, exact, tmp_path, msd, msd_deck):
    _, c, s = cli_sweep(cli, tmp_path, msd_deck, ["K=4:16:4", "C=0.5,1.2,2"])
    df = csmp.sweep(msd, grid={"K": "4:16:4", "C": [0.5, 1.2, 2.0]}, jobs=2)
    header, rows, sheader, srows = assert_sweep_matches_cli(exact, df, c, s, "msd grid")
    assert header == ["CASE", "K", "C", "RUN", "TIME", "F", "X", "XD", "XC", "ERR"]
    assert sheader == ["CASE", "K", "C", "RUN", "STATUS", "FINISH", "END_TIME", "F", "X", "XD",
                       "XC", "ERR", "MESSAGE"]
    summary = df.attrs["summary"]
    assert len(summary) == 12 * 2  # a row per case and run
    assert set(summary.STATUS) == {"ok"} and set(summary.FINISH) == {"TIME"}
    assert set(summary.MESSAGE) == {""}
    # jobs=1, jobs=2, the default: the same frame.
    for jobs in (1, 0):
        other = csmp.sweep(msd, grid={"K": "4:16:4", "C": "0.5,1.2,2"}, jobs=jobs)
        assert other.equals(df)
        assert other.attrs["summary"].equals(summary)


def test_each_case_is_the_run_with_its_values(exact, msd):
    df = csmp.sweep(msd, grid={"K": [4.0, 9.5], "C": [0.25, 1.5]}, jobs=2)
    for case, (k, c) in enumerate([(4.0, 0.25), (4.0, 1.5), (9.5, 0.25), (9.5, 1.5)], start=1):
        rows = df[df.CASE == case]
        assert set(rows.K) == {k} and set(rows.C) == {c}
        columns, data = msd.run(set={"K": k, "C": c}).table()
        exact.assert_bitwise(exact.frame_numbers(rows, columns), data, f"case {case}")


def test_fa18_grid_equals_csmp_sweep(cli, exact, tmp_path, fig4_01_deck):
    _, c, s = cli_sweep(cli, tmp_path, fig4_01_deck, ["QC=200:400:3", "PS=900,1000"])
    m = csmp.load(fig4_01_deck)
    df = csmp.sweep(m, grid={"QC": "200:400:3", "PS": [900, 1000]}, jobs=2)
    assert_sweep_matches_cli(exact, df, c, s, "fig4_01 grid")
    assert df.shape == (6 * 321, 5 + len(m.print_variables))
    # The deck's zeros include negative ones (QNTZR of -0, -X at X = 0): the run writes every
    # one as 0, in the frame as in the CSV (docs/semantics.md, "Sampled data"), so no cell is -0.0
    # and the bitwise comparison above holds them to it.
    values = df.select_dtypes("number").to_numpy(float)
    assert (values == 0).any() and not (np.signbit(values) & (values == 0)).any()


def test_range_extremes_in_the_summary(cli, exact, tmp_path, small_decks):
    deck = small_decks["decay"]
    _, c, s = cli_sweep(cli, tmp_path, deck, ["K=0.5:2:4", "X0=1,3"])
    df = csmp.sweep(csmp.load(deck), grid={"K": "0.5:2:4", "X0": [1, 3]}, jobs=2)
    _, _, sheader, _ = assert_sweep_matches_cli(exact, df, c, s, "decay grid")
    assert sheader[-3:] == ["X_MIN", "X_MAX", "MESSAGE"]
    summary = df.attrs["summary"]
    assert (summary.X_MAX == summary.X0).all()  # X decays from X0
    assert (summary.X_MIN < summary.X_MAX).all()


# Monte Carlo ------------------------------------------------------------------------------

def test_monte_carlo_equals_csmp_sweep(cli, exact, tmp_path, msd, msd_deck):
    _, c, s = cli_sweep(cli, tmp_path, msd_deck, ["K~U(4,16)", "C~N(1.2,0.2)"],
                        ["--sample", "6", "--seed", "7"])
    dists = {"K": "U(4,16)", "C": "N(1.2,0.2)"}
    df = csmp.sweep(msd, distributions=dists, samples=6, seed=7, jobs=1)
    assert_sweep_matches_cli(exact, df, c, s, "monte carlo")
    assert df.equals(csmp.sweep(msd, distributions=dists, samples=6, seed=7, jobs=2))
    # The drawn cases are csmp.plan's, K within its bounds; another seed draws others.
    names, cases = csmp.plan(distributions=dists, samples=6, seed=7)
    assert names == ["K", "C"] and cases.shape == (6, 2)
    summary = df.attrs["summary"]
    exact.assert_bitwise(exact.frame_numbers(summary[summary.RUN == 1], ["K", "C"]), cases, "plan")
    assert ((cases[:, 0] >= 4) & (cases[:, 0] <= 16)).all()
    _, other = csmp.plan(distributions=dists, samples=6, seed=8)
    assert not np.array_equal(other, cases)
    _, again = csmp.plan(distributions=dists, samples=6, seed=7)
    exact.assert_bitwise(again, cases, "the same seed")


def test_grid_crossed_with_draws_equals_csmp_sweep(cli, exact, tmp_path, msd, msd_deck):
    _, c, s = cli_sweep(cli, tmp_path, msd_deck, ["M=1,2", "K~U(4,16)"],
                        ["--sample", "3", "--seed", "11", "--jobs", "2"])
    df = csmp.sweep(msd, grid={"M": [1, 2]}, distributions={"K": "U(4,16)"}, samples=3,
                    seed=11, jobs=2)
    assert_sweep_matches_cli(exact, df, c, s, "grid x draws")
    names, cases = csmp.plan(grid={"M": [1, 2]}, distributions={"K": "U(4,16)"}, samples=3,
                             seed=11)
    assert names == ["M", "K"] and list(cases[:, 0]) == [1, 1, 1, 2, 2, 2]


# Failures ---------------------------------------------------------------------------------

def test_a_refused_case_is_reported_and_the_others_run(cli, exact, tmp_path, msd, msd_deck):
    # DELT=0 is refused by the run (DELT must be positive): nothing of the case runs.
    p, c, s = cli_sweep(cli, tmp_path, msd_deck, ["DELT=0,0.01"], check=70)
    assert "case 1 (DELT=0) failed" in p.stderr
    df = csmp.sweep(msd, grid={"DELT": [0.0, 0.01]}, jobs=2)
    assert_sweep_matches_cli(exact, df, c, s, "DELT=0,0.01")
    summary = df.attrs["summary"]
    first = summary.iloc[0]
    assert (first.CASE, first.STATUS, first.FINISH) == (1, "failed", "")
    assert pd.isna(first.RUN) and np.isnan(first.END_TIME)
    assert first.MESSAGE.endswith("error: DELT must be positive (run 1)")
    assert list(summary.STATUS[1:]) == ["ok", "ok"]
    assert set(df.CASE) == {2}  # the long table: only the case that ran


def test_a_case_failing_at_run_time(cli, exact, tmp_path, msd, msd_deck):
    # K = -1: ZETA = C/(2*SQRT(K*M)) is NaN, and so is CMPXPL's derivative at TIME 0.
    p, c, s = cli_sweep(cli, tmp_path, msd_deck, ["K=-1,8", "FINTIM=1"], check=70)
    df = csmp.sweep(msd, grid={"K": [-1, 8], "FINTIM": [1]}, jobs=2)
    assert_sweep_matches_cli(exact, df, c, s, "K=-1,8")
    summary = df.attrs["summary"]
    bad = summary[summary.CASE == 1]
    assert list(bad.STATUS) == ["failed"] and list(bad.RUN) == [1]
    assert "the derivative of XC#1 is NaN" in bad.MESSAGE.iloc[0]
    assert list(summary[summary.CASE == 2].STATUS) == ["ok", "ok"]


def test_endless_loops_fail_their_cases_only(cli, exact, tmp_path, small_decks):
    deck = small_decks["loop"]
    p, c, s = cli_sweep(cli, tmp_path, deck, ["N=0,1,2,0"], ["--loop-budget", "10000"],
                        check=70)
    assert "2 cases ran, 2 failed" in p.stderr
    m = csmp.load(deck, loop_budget=10000)
    df = csmp.sweep(m, grid={"N": [0, 1, 2, 0]}, jobs=2)
    assert_sweep_matches_cli(exact, df, c, s, "loop")
    summary = df.attrs["summary"]
    assert list(summary.STATUS) == ["ok", "failed", "failed", "ok"]
    assert "looks endless" in summary.MESSAGE[1] and summary.MESSAGE[0] == ""


# Explicit cases and the plan ---------------------------------------------------------------

def test_explicit_cases_as_a_frame_and_as_dicts(exact, msd):
    grid = {"K": [4.0, 8.0, 12.0], "C": [0.5, 1.2]}
    by_grid = csmp.sweep(msd, grid=grid, jobs=2)
    names, cases = csmp.plan(grid=grid)
    frame = pd.DataFrame(cases, columns=["k", "c"])  # names in any case
    by_frame = csmp.sweep(msd, cases=frame, jobs=2)
    dicts = [{"K": k, "C": c} for k, c in cases]
    by_dicts = csmp.sweep(msd, cases=dicts, jobs=1)
    for df in (by_frame, by_dicts):
        assert df.equals(by_grid)
        assert df.attrs["summary"].equals(by_grid.attrs["summary"])
    # Cases in any order and repeated: numbered as given.
    picked = csmp.sweep(msd, cases=[{"C": 1.2, "K": 12.0}, {"C": 0.5, "K": 4.0},
                                    {"C": 1.2, "K": 12.0}], jobs=2)
    assert list(picked.columns[:3]) == ["CASE", "C", "K"]
    a, b = picked[picked.CASE == 1], picked[picked.CASE == 3]
    exact.assert_bitwise(exact.frame_numbers(a)[:, 1:], exact.frame_numbers(b)[:, 1:], "repeat")
    last = by_grid[by_grid.CASE == 6].drop(columns="CASE").reset_index(drop=True)
    first = a.drop(columns="CASE")[["K", "C", *a.columns[3:]]].reset_index(drop=True)
    exact.assert_bitwise(exact.frame_numbers(first), exact.frame_numbers(last), "K=12, C=1.2")


def test_plan_is_the_grid_first_axis_slowest(cli, exact, tmp_path, msd_deck):
    names, cases = csmp.plan(grid={"K": [1, 2, 3], "C": [10, 20], "M": "0.5:1.5:3"})
    assert names == ["K", "C", "M"]
    expected = [[k, c, m] for k in (1, 2, 3) for c in (10, 20) for m in (0.5, 1.0, 1.5)]
    np.testing.assert_array_equal(cases, expected)
    # The CLI's cases, in its order, are these numbers.
    _, _, s = cli_sweep(cli, tmp_path, msd_deck, ["K=4:16:7", "C=0.1:0.9:3", "FINTIM=0.5"])
    names, cases = csmp.plan(grid={"K": "4:16:7", "C": "0.1:0.9:3", "FINTIM": 0.5})
    header, rows = exact.read_csv(s)
    run1 = [r for r in rows if r[header.index("RUN")] == "1"]
    cli_cases = exact.numbers(run1, [header.index(n) for n in names])
    exact.assert_bitwise(cases, cli_cases, "plan vs csmp sweep")
    assert [int(r[0]) for r in run1] == list(range(1, 22))
    # Scalars, arrays and text say the same.
    _, a = csmp.plan(grid={"K": np.linspace(4, 16, 7)})
    _, b = csmp.plan(grid={"K": "4:16:7"})
    np.testing.assert_array_equal(a, b)
    assert csmp.plan(grid={"K": 3})[1].tolist() == [[3.0]]


def test_a_sweep_of_no_cases(msd):
    df = csmp.sweep(msd, cases=pd.DataFrame({"K": []}), jobs=1)
    assert len(df) == 0 and len(df.attrs["summary"]) == 0
    assert list(df.columns) == ["CASE", "K", "RUN", "TIME", "F", "X", "XD", "XC", "ERR"]


def test_samples_is_a_count_not_the_distributions(msd_deck):
    m = csmp.load(msd_deck)
    with pytest.raises(TypeError, match="distributions="):
        csmp.sweep(m, samples={"K": "U(1,2)"})

"""`mpirun -n 2 csmp sweep`: the ranks share the cases, rank 0 writes the files, and the bytes
are those of the threaded sweep (and of the shards merged, and of csmp.sweep's numbers)."""
from __future__ import annotations

import random
import shutil
import subprocess

import pytest

import csmp

MPIRUN = shutil.which("mpirun")
pytestmark = pytest.mark.skipif(MPIRUN is None, reason="mpirun is not on PATH")


@pytest.fixture(scope="module")
def mpi(exe, cli):
    """mpi(args, check=0, n=2, env=None): `mpirun -n N csmp ARGS`."""
    if not (exe.parent / "libcsmp_mpi.so").exists():
        pytest.skip(f"no {exe.parent / 'libcsmp_mpi.so'}: csmp was built without MPI")
    version = subprocess.run([MPIRUN, "--version"], capture_output=True, text=True).stdout
    # Open MPI counts cores as slots; two ranks on a one-core machine need this.
    extra = ["--oversubscribe"] if "Open MPI" in version else []

    def run(args, check=0, n=2, env=None):
        return cli(args, check=check, env=env, prefix=[MPIRUN, *extra, "-n", str(n)])

    return run


def sweep_args(deck, axes, csv, summary, extra=()):
    args = ["sweep", deck]
    for a in axes:
        args += ["--set", a]
    return [*args, *extra, "--csv", csv, "--summary", summary, "-q"]


CASES = {
    "fig4_01": ("fig4_01_deck", ["QC=200:400:6"]),  # 6 cases of the F/A-18 lateral law
    "msd": ("msd_deck", ["K=4:16:4", "C=0.5,1.2"]),  # 8 cases, 2 runs each
}


@pytest.fixture(params=sorted(CASES))
def sweep_case(request):
    fixture, axes = CASES[request.param]
    return request.param, request.getfixturevalue(fixture), axes


def test_mpirun_gives_the_bytes_of_the_threads(mpi, cli, tmp_path, sweep_case):
    name, deck, axes = sweep_case
    a, s = tmp_path / "mpi.csv", tmp_path / "mpi.summary.csv"
    b, t = tmp_path / "threads.csv", tmp_path / "threads.summary.csv"
    p = mpi(sweep_args(deck, axes, a, s))
    assert p.stdout == ""
    cli(sweep_args(deck, axes, b, t, ["--jobs", "2"]))
    assert a.read_bytes() == b.read_bytes(), name
    assert s.read_bytes() == t.read_bytes(), name
    # Three ranks, and one: the same again.
    for n in (3, 1):
        c, u = tmp_path / f"mpi{n}.csv", tmp_path / f"mpi{n}.summary.csv"
        mpi(sweep_args(deck, axes, c, u), n=n)
        assert c.read_bytes() == b.read_bytes() and u.read_bytes() == t.read_bytes(), (name, n)


def test_shards_merged_are_the_whole(mpi, cli, tmp_path, sweep_case):
    name, deck, axes = sweep_case
    whole, whole_s = tmp_path / "whole.csv", tmp_path / "whole.summary.csv"
    cli(sweep_args(deck, axes, whole, whole_s, ["--jobs", "2"]))
    shards, summaries = [], []
    for k in (1, 2, 3):
        c, s = tmp_path / f"shard{k}.csv", tmp_path / f"shard{k}.summary.csv"
        # Shard 2 under MPI: a shard's cases shared by ranks are the shard's still.
        run = mpi if k == 2 else cli
        run(sweep_args(deck, axes, c, s, ["--shard", f"{k}/3"]))
        shards.append(c)
        summaries.append(s)
    # Every case is in one shard only.
    assert sum(len(c.read_text().splitlines()) - 1 for c in shards) == \
        len(whole.read_text().splitlines()) - 1
    order = random.Random(7).sample(range(3), 3)  # merge sorts by CASE, in any file order
    merged, merged_s = tmp_path / "m.csv", tmp_path / "m.summary.csv"
    cli(["merge", "-o", merged, *[shards[i] for i in order]])
    cli(["merge", "-o", merged_s, *[summaries[i] for i in reversed(order)]])
    assert merged.read_bytes() == whole.read_bytes(), name
    assert merged_s.read_bytes() == whole_s.read_bytes(), name
    # A missing shard is an error, not a short file: the summaries have a row for every
    # case (the long table need not: a refused case has no rows).
    p = cli(["merge", "-o", tmp_path / "gap.csv", summaries[0], summaries[2]], check=None)
    assert p.returncode != 0 and "in none of the files" in p.stderr
    assert not (tmp_path / "gap.csv").exists()


def test_a_failing_case_under_mpi(mpi, cli, tmp_path, msd_deck):
    a, s = tmp_path / "mpi.csv", tmp_path / "mpi.summary.csv"
    b, t = tmp_path / "threads.csv", tmp_path / "threads.summary.csv"
    p = mpi(sweep_args(msd_deck, ["DELT=0,0.005,0.01"], a, s), check=70)
    assert "case 1 (DELT=0) failed" in p.stderr
    cli(sweep_args(msd_deck, ["DELT=0,0.005,0.01"], b, t, ["--jobs", "2"]), check=70)
    assert a.read_bytes() == b.read_bytes() and s.read_bytes() == t.read_bytes()


def test_the_mpi_files_hold_csmp_sweeps_numbers(mpi, exact, tmp_path, fig4_01_deck):
    a, s = tmp_path / "mpi.csv", tmp_path / "mpi.summary.csv"
    mpi(sweep_args(fig4_01_deck, ["QC=200:400:6"], a, s))
    df = csmp.sweep(csmp.load(fig4_01_deck), grid={"QC": "200:400:6"}, jobs=2)
    header, rows = exact.read_csv(a)
    exact.assert_frame_matches_csv(df, header, rows, what="long table")
    sheader, srows = exact.read_csv(s)
    exact.assert_frame_matches_csv(df.attrs["summary"], sheader, srows,
                                   ("STATUS", "FINISH", "MESSAGE"), what="summary")


def test_under_mpirun_a_module_that_does_not_load_is_an_error(mpi, tmp_path, msd_deck):
    # Under a launcher csmp must attach to MPI (or say why): never every rank running the
    # whole sweep on its own. CSMP_MPI_MODULE names the module to try first.
    bogus = tmp_path / "libcsmp_mpi.so"
    bogus.write_text("not a shared library\n")
    c, s = tmp_path / "x.csv", tmp_path / "x.summary.csv"
    p = mpi(sweep_args(msd_deck, ["K=1,2"], c, s), check=None,
            env={"CSMP_MPI_MODULE": str(bogus)})
    assert p.returncode != 0
    assert f"started under MPI, but its module '{bogus}' does not load" in p.stderr
    assert not c.exists()


def test_mpirun_prints_the_table_and_writes_the_mat_file_of_the_threads(mpi, cli, tmp_path,
                                                                          msd_deck):
    # The other ranks render their table lines and send the numbers only for --mat.
    args = ["sweep", msd_deck, "--set", "K=4:16:3", "--set", "C=1,2"]
    p = mpi([*args, "--mat", tmp_path / "mpi.mat"])
    q = cli([*args, "--mat", tmp_path / "threads.mat", "--jobs", "2"])
    assert p.stdout == q.stdout and p.stdout.count("\n") == 1 + 6 * 2
    # (the first 128 bytes are the MAT header: the same text, no time stamp)
    assert (tmp_path / "mpi.mat").read_bytes() == (tmp_path / "threads.mat").read_bytes()

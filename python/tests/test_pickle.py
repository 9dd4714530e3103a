"""A model from csmp.load pickles as the texts it was translated from (the deck's and its
INCLUDEd files'), not as its path: deleted or edited files change nothing where it is
unpickled. The comparisons are exact: the CSV bytes and the arrays to the bit."""
from __future__ import annotations

import os
import pickle
import shutil
import subprocess
import sys
from pathlib import Path

import csmp

# A deck whose model is in an INCLUDEd file one folder down, which INCLUDEs another.
MAIN = """* the plant is in parts/plant.csmp
INCLUDE parts/plant.csmp
PARAMETER K=2.0
TIMER FINTIM=2.0, PRDEL=0.25, DELT=0.03125
METHOD RKSFX
PRINT X, Y
END
STOP
"""
PLANT = """INCLUDE gain.csmp
      X = INTGRL(1.0, -K*X)
END
"""
GAIN = """      Y = G*X
PARAMETER G=3.0
"""


def write_decks(folder: Path) -> Path:
    (folder / "parts").mkdir(parents=True)
    (folder / "main.csmp").write_text(MAIN)
    (folder / "parts" / "plant.csmp").write_text(PLANT)
    (folder / "parts" / "gain.csmp").write_text(GAIN)
    return folder / "main.csmp"


def fresh_unpickle(data: bytes) -> csmp.Model:
    csmp._rebuilt.clear()  # else this process's copy, translated at the first unpickling
    return pickle.loads(data)


def assert_same_runs(exact, a: csmp.Result, b: csmp.Result) -> None:
    assert a.csv == b.csv and a.listing == b.listing
    assert len(a.runs) == len(b.runs)
    for x, y in zip(a.runs, b.runs):
        assert x.names == y.names
        exact.assert_bitwise(x.time, y.time, "TIME")
        exact.assert_bitwise(x.values, y.values, "values")


def test_deleted_deck_and_includes(exact, tmp_path):
    deck = write_decks(tmp_path / "decks")
    m = csmp.load(deck)
    want = m.run()
    # The INCLUDEs did reach the model (Y = G*X with G from gain.csmp): Y is 3 X.
    x, y = want.runs[0].column("X"), want.runs[0].column("Y")
    assert (y == 3.0 * x).all() and x[0] == 1.0
    data = pickle.dumps(m)
    shutil.rmtree(tmp_path / "decks")
    back = fresh_unpickle(data)
    assert back.ok, back.messages_text()
    assert back.file == m.file == str(deck)
    assert_same_runs(exact, back.run(), want)


def test_edited_files_do_not_change_the_unpickled_model(exact, tmp_path):
    deck = write_decks(tmp_path / "decks")
    m = csmp.load(deck, set={"K": 1.5})
    want = m.run()
    data = pickle.dumps(m)
    (tmp_path / "decks" / "parts" / "gain.csmp").write_text(GAIN.replace("G=3.0", "G=7.0"))
    deck.write_text(MAIN.replace("K=2.0", "K=9.0"))
    edited = csmp.load(deck, set={"K": 1.5}).run()
    assert edited.csv != want.csv  # a new load does see the edits
    assert_same_runs(exact, fresh_unpickle(data).run(), want)


def test_unpickled_in_another_process_and_folder(tmp_path, fig4_01_deck, repo):
    # The F/A-18 deck (INCLUDE ../../models/fa18/fa18.csmp) copied, loaded by a relative path,
    # the copies deleted: another process, in another folder, runs it to the same bytes.
    copy = tmp_path / "copy"
    shutil.copytree(repo / "examples" / "fa18", copy / "examples" / "fa18")
    shutil.copytree(repo / "models" / "fa18", copy / "models" / "fa18")
    cwd = os.getcwd()
    os.chdir(copy)
    try:
        m = csmp.load("examples/fa18/fig4_01.csmp", set={"QC": 300.0})
    finally:
        os.chdir(cwd)
    want = m.run(listing=False).csv
    assert want == csmp.load(fig4_01_deck, set={"QC": 300.0}).run(listing=False).csv
    pickled = tmp_path / "model.pickle"
    pickled.write_bytes(pickle.dumps(m))
    shutil.rmtree(copy)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    code = ("import pickle, sys; m = pickle.loads(open(sys.argv[1], 'rb').read()); "
            "sys.stdout.write(m.run(listing=False).csv)")
    p = subprocess.run([sys.executable, "-c", code, str(pickled)], cwd=elsewhere,
                       capture_output=True, text=True, timeout=300, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert p.stdout == want


def test_a_missing_include_is_reported_as_before(tmp_path):
    deck = write_decks(tmp_path / "decks")
    os.remove(tmp_path / "decks" / "parts" / "gain.csmp")
    m = csmp.load(deck, check=False)
    assert not m.ok
    gain = os.path.normpath(tmp_path / "decks" / "parts" / "gain.csmp")
    assert f"cannot read INCLUDE file '{gain}': No such file or directory" in m.messages_text()

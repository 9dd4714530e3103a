"""Issue 24 part I through the Python module: the decks that aborted csmp (two array-integrator
cards for one target, one malformed) raise DeckError at the malformed card, and a deck asking
for more output rows than the limit (1e7 over all runs) raises DeckError before anything runs."""
from __future__ import annotations

import pytest

import csmp

GOOD = "C = INTGRL(IC, X, 5)\n"
BAD = "C = INTGRL(IC, Y, 0)\n"
TAIL = "TIMER FINTIM=1\nPRINT C\nEND\n"


@pytest.mark.parametrize("deck, line", [(GOOD + BAD + TAIL, 2), (BAD + GOOD + TAIL, 1)])
def test_a_malformed_array_integrator_is_a_deck_error(deck, line):
    with pytest.raises(csmp.DeckError) as info:
        csmp.translate(deck)
    errors = [m for m in info.value.messages if m.severity == "error"]
    assert len(errors) == 1
    assert "the array integrator reads Y=INTGRL(IC,X,N)" in errors[0].message
    assert errors[0].line == line
    assert "internal error" not in str(info.value)


def test_too_many_output_rows_is_a_deck_error():
    # FINTIM/PRDEL + 1 = 1e4/1e-4 + 1 rows: past the 1e7 limit, within the 1e9 steps budget.
    deck = "Y = INTGRL(0.0, 1.0)\nTIMER FINTIM=1e4, PRDEL=1e-4\nPRINT Y\nEND\n"
    with pytest.raises(csmp.DeckError) as info:
        csmp.translate(deck)
    errors = [m for m in info.value.messages if m.severity == "error"]
    assert len(errors) == 1
    assert "100000001 output rows in all" in errors[0].message
    assert errors[0].line == 2  # the TIMER card
